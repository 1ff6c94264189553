#pragma once
// Internal to the world file reader (world_loader.cpp, sensors_reader.cpp, soil_reader.cpp): one XML element
// being read, strictly (only known attributes, every number finite and in range, every file present), with
// errors "FILE:LINE: message"; and the attributes an element takes from the parameter schema.

#include <tinyxml2.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/world.hpp"
#include "text.hpp"
#include "world_schema.hpp"

namespace mobmanip::sim::detail {

// One element being read: checks that only known attributes are present and parses them.
class Element {
 public:
  Element(const tinyxml2::XMLElement* e, const std::string& file, std::set<std::string> allowed) : e_(e), file_(file) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      if (!allowed.count(a->Name())) {
        std::string list;
        for (const auto& n : allowed) list += (list.empty() ? "" : ", ") + n;
        fail("unknown attribute '" + std::string(a->Name()) + "' of <" + e->Name() +
             "> (allowed: " + (list.empty() ? "none" : list) + ")");
      }
    }
  }

  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(file_ + ":" + std::to_string(e_->GetLineNum()) + ": " + msg);
  }
  int line() const { return e_->GetLineNum(); }
  bool has(const char* name) const { return e_->Attribute(name) != nullptr; }

  std::string text(const char* name, const std::string& fallback = "") const {
    const char* v = e_->Attribute(name);
    return v ? std::string(v) : fallback;
  }

  // a list of finite numbers, each within +-bound; exactly `n` of them when n > 0
  std::vector<double> numbers(const char* name, int n, double bound = HUGE_VAL) const {
    const char* v = e_->Attribute(name);
    std::vector<double> out;
    std::istringstream in(v ? v : "");
    std::string tok;
    while (in >> tok) {
      double x = 0.0;
      if (!detail::parse_finite(tok, x)) fail(attr(name) + ": bad number " + quote(tok));
      if (std::fabs(x) > bound)
        fail(attr(name) + ": " + format_number(x) + " is beyond the limit of +-" + format_number(bound) +
             " (docs/world-format.md, limits)");
      out.push_back(x);
      if (out.size() > 64) fail(attr(name) + ": too many numbers");
    }
    if (n > 0 && static_cast<int>(out.size()) != n)
      fail(attr(name) + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(out.size()) + " (" +
           quote(v ? v : "") + ")");
    return out;
  }
  // "attribute 'size' of <box>", the start of a message about an attribute
  std::string attr(const char* name) const { return "attribute '" + std::string(name) + "' of <" + e_->Name() + ">"; }
  void number(const char* name, double& out, double lo = -HUGE_VAL, double hi = HUGE_VAL) const {
    if (!has(name)) return;
    const double x = numbers(name, 1)[0];
    if (x < lo || x > hi)
      fail(attr(name) + ": " + format_number(x) + " is out of range [" + format_number(lo) + ", " + format_number(hi) +
           "]");
    out = x;
  }
  void angle(const char* name, double& out_rad, double lo_deg = -HUGE_VAL, double hi_deg = HUGE_VAL) const {
    double d = out_rad / kDegToRad;
    number(name, d, lo_deg, hi_deg);
    out_rad = d * kDegToRad;
  }
  // one number in [lo, hi], an integer when `whole`; `out` is unchanged when the attribute is absent
  void scalar(const char* name, double& out, double lo, double hi, bool whole) const {
    if (!has(name)) return;
    const double x = numbers(name, 1)[0];
    if (whole && x != std::floor(x)) fail(attr(name) + ": " + quote(text(name)) + " is not an integer");
    number(name, out, lo, hi);
  }
  // three numbers; a position (the default bound) lies within +-kMaxCoordinate of the origin
  void vec3(const char* name, Eigen::Vector3d& out, double bound = kMaxCoordinate) const {
    if (!has(name)) return;
    const auto v = numbers(name, 3, bound);
    out = Eigen::Vector3d(v[0], v[1], v[2]);
  }
  void angles3(const char* name, Eigen::Vector3d& out_rad) const {
    if (!has(name)) return;
    const auto v = numbers(name, 3, 360.0);
    out_rad = Eigen::Vector3d(v[0], v[1], v[2]) * kDegToRad;
  }
  void rgba(const char* name, Eigen::Vector4f& out) const {
    if (!has(name)) return;
    const auto v = numbers(name, 4);
    for (int i = 0; i < 4; ++i) {
      if (v[static_cast<std::size_t>(i)] < 0.0 || v[static_cast<std::size_t>(i)] > 1.0)
        fail(attr(name) + ": colour components are in [0, 1]");
      out[i] = static_cast<float>(v[static_cast<std::size_t>(i)]);
    }
  }
  void boolean(const char* name, bool& out) const {
    if (!has(name)) return;
    const std::string v = text(name);
    if (v == "true" || v == "1")
      out = true;
    else if (v == "false" || v == "0")
      out = false;
    else
      fail(attr(name) + ": expected true or false, got " + quote(v));
  }
  // one of the words `options` lists, stored as the value it stands for
  template <class T>
  void choice(const char* name, T& out, std::initializer_list<std::pair<const char*, T>> options) const {
    if (!has(name)) return;
    const std::string v = text(name);
    std::string list;
    for (const auto& [word, value] : options) {
      if (v == word) {
        out = value;
        return;
      }
      list += (list.empty() ? "" : "|") + std::string(word);
    }
    fail(attr(name) + ": " + quote(v) + " is not one of " + list);
  }
  // a file: a path relative to the world file, an absolute one, or package://mobmanip/... (the project's
  // data folder: urdf/, meshes/, worlds/; see package_path.hpp); it must exist
  void path(const char* name, std::string& out, const std::string& world_dir) const {
    if (!has(name)) return;
    const std::string v = text(name);
    if (v.empty()) fail(attr(name) + " is empty");
    std::filesystem::path p;
    if (is_package_uri(v)) {
      std::string searched;
      p = resolve_package_uri(v, &searched);
      if (p.empty()) fail("file not found: " + quote(v) + " (looked in " + searched + ")");
    } else {
      if (has_uri_scheme(v)) fail(attr(name) + ": " + quote(v) + ": only package://mobmanip/ paths are known");
      p = std::filesystem::path(v);
      if (p.is_relative()) p = std::filesystem::path(world_dir) / p;
    }
    p = p.lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec)) fail("file not found: " + quote(v) + " (" + p.string() + ")");
    out = p.string();
  }
  void require(const char* name) const {
    if (!has(name)) fail("<" + std::string(e_->Name()) + "> needs the attribute '" + name + "'");
  }

 private:
  const tinyxml2::XMLElement* e_;
  const std::string& file_;
};

inline void check_no_children(const tinyxml2::XMLElement* e, const std::string& file) {
  if (const tinyxml2::XMLElement* c = e->FirstChildElement())
    throw InputError(file + ":" + std::to_string(c->GetLineNum()) + ": unknown element <" + c->Name() + "> inside <" +
                     e->Name() + "> (it takes no child elements)");
}

// names of one kind must differ (a second "w" in the summary's goals could not be told apart)
inline void unique_name(const std::string& file, int line, const std::string& kind, const std::string& name,
                        std::map<std::string, int>& seen) {
  const std::string where = file + ":" + std::to_string(line) + ": ";
  if (name.empty()) throw InputError(where + "attribute 'name' of <" + kind + "> is empty");
  const auto [it, fresh] = seen.emplace(name, line);
  if (!fresh)
    throw InputError(where + "<" + kind + "> name " + quote(name) + " is already used on line " +
                     std::to_string(it->second));
}

// The attributes <element> takes: the schema's (world_parameters.cpp) and `others`.
inline std::set<std::string> attributes(const std::string& element, std::initializer_list<const char*> others) {
  std::set<std::string> out(others.begin(), others.end());
  for (const auto& row : schema_rows())
    if (row.info.element == element) out.insert(row.info.attribute);
  return out;
}

// Every schema attribute of <element> that `e` has, range-checked as its row says, into element `index`
// of its kind in the world (0 for a one-off element).
inline void read_schema_attributes(const Element& e, const std::string& element, WorldDescription& w,
                                   std::size_t index = 0) {
  for (const auto& row : schema_rows()) {
    if (row.info.element != element) continue;
    double value = row.get(w, index);
    const double hi = row.element_max ? std::min(row.info.max, row.element_max(w, index, nullptr)) : row.info.max;
    e.scalar(row.info.attribute.c_str(), value, row.info.min, hi, row.info.type == ParameterType::Integer);
    row.set(w, index, value);
  }
}

// The schema rows' defaults of <element> into element `index` of its kind (a task takes its kind's).
inline void set_schema_defaults(const std::string& element, WorldDescription& w, std::size_t index) {
  for (const auto& row : schema_rows())
    if (row.info.element == element) row.set(w, index, row.info.default_value);
}

}  // namespace mobmanip::sim::detail
