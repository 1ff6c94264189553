// The parameter schema's uses besides the world file reader: `--set KEY=VALUE` checked against its row and
// applied, `--set help` as text and `--set help --json` (the rows: world_parameters.cpp).

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/world.hpp"
#include "text.hpp"
#include "world_schema.hpp"

namespace mobmanip::sim {
namespace {

using detail::format_number;
using detail::quote;
using detail::SchemaRow;

std::string range_text(const ParameterInfo& p) {
  return "[" + format_number(p.min) + ", " + format_number(p.max) + "]";
}

// the values of `text` for parameter p, checked against its type and range
std::vector<double> parse_value(const ParameterInfo& p, const std::string& text) {
  const std::string shown = text.size() > 60 ? text.substr(0, 60) + "..." : text;
  const std::string what = "option --set: " + p.key + "=" + shown;
  std::vector<std::string> parts;
  if (p.type == ParameterType::List) {
    std::string tok;
    std::istringstream in(text);
    while (std::getline(in, tok, ',')) parts.push_back(tok);
    if (!text.empty() && text.back() == ',') parts.emplace_back();
    if (static_cast<int>(parts.size()) != p.count)
      throw InputError(what + ": expected " + std::to_string(p.count) + " comma-separated numbers (" + p.unit + ")");
  } else {
    parts.push_back(text);
  }
  std::vector<double> out;
  for (const auto& part : parts) {
    double v = 0.0;
    if (!detail::parse_finite(part, v)) throw InputError(what + ": bad number " + quote(part));
    if (p.type != ParameterType::Number && p.type != ParameterType::List && v != std::floor(v))
      throw InputError(what + " is not an integer");
    if (v < p.min || v > p.max) throw InputError(what + " is out of range " + range_text(p));
    out.push_back(v);
  }
  return out;
}

// an attribute row's value into every element that has it; every element's own limit holds before any
// changes (a rejected value changes nothing)
void set_everywhere(const SchemaRow& row, WorldDescription& world, double v) {
  const std::size_t n = row.count(world);
  for (std::size_t i = 0; i < n && row.element_max; ++i) {
    std::string what;
    const double limit = row.element_max(world, i, &what);
    if (v > limit)
      throw InputError("option --set: " + row.info.key + "=" + format_number(v) + ": " + what + " takes at most " +
                       format_number(limit));
  }
  for (std::size_t i = 0; i < n; ++i) row.set(world, i, v);
}

std::string default_text(const ParameterInfo& p) {
  if (!p.has_default) return "URDF";
  std::string t = format_number(p.default_value);
  if (p.type == ParameterType::List)
    for (int i = 1; i < p.count; ++i) t += "," + format_number(p.default_value);
  return t;
}

// the infos of the rows that pass `keep`, in table order
std::vector<ParameterInfo> infos_where(bool (*keep)(const SchemaRow&)) {
  std::vector<ParameterInfo> out;
  for (const auto& r : detail::schema_rows())
    if (keep(r)) out.push_back(r.info);
  return out;
}

}  // namespace

const char* to_string(ParameterType type) {
  switch (type) {
    case ParameterType::Number: return "number";
    case ParameterType::Integer: return "integer";
    case ParameterType::Boolean: return "boolean";
    case ParameterType::List: return "list";
  }
  return "number";
}

const std::vector<ParameterInfo>& world_parameters() {
  static const std::vector<ParameterInfo> infos = infos_where([](const SchemaRow& r) { return !r.info.key.empty(); });
  return infos;
}

const std::vector<ParameterInfo>& world_file_parameters() {
  static const std::vector<ParameterInfo> infos =
      infos_where([](const SchemaRow& r) { return !r.info.element.empty(); });
  return infos;
}

void apply_world_override(WorldDescription& world, const std::string& key, const std::string& value) {
  for (const auto& row : detail::schema_rows()) {
    if (row.info.key.empty() || key != row.info.key) continue;
    const std::vector<double> v = parse_value(row.info, value);
    if (row.count && row.count(world) == 0)
      throw InputError("option --set: " + key + ": the world has no <" + row.info.applies_to + "> (" + world.path +
                       ")");
    if (row.apply)
      row.apply(world, v);
    else
      set_everywhere(row, world, v[0]);
    return;
  }
  std::string list;
  for (const auto& p : world_parameters()) list += (list.empty() ? "" : ", ") + p.key;
  throw InputError("option --set: unknown key " + quote(key) + " (known: " + list + "; see --set help)");
}

std::string world_parameters_text() {
  std::ostringstream o;
  char line[512];
  std::snprintf(line, sizeof line, "  %-22s %-8s %-8s %-12s %-22s %s\n", "KEY", "TYPE", "UNIT", "DEFAULT", "RANGE",
                "HELP");
  o << line;
  for (const auto& p : world_parameters()) {
    std::string help = p.help;
    if (!p.applies_to.empty()) help += " (needs <" + p.applies_to + ">)";
    std::snprintf(line, sizeof line, "  %-22s %-8s %-8s %-12s %-22s %s\n", p.key.c_str(), to_string(p.type),
                  p.unit.empty() ? "-" : p.unit.c_str(), default_text(p).c_str(), range_text(p).c_str(), help.c_str());
    o << line;
  }
  return o.str();
}

std::string world_parameters_json() {
  std::ostringstream o;
  o << "{\"parameters\": [";
  bool first = true;
  for (const auto& p : world_parameters()) {
    o << (first ? "\n" : ",\n") << "  {\"key\": " << detail::json_string(p.key) << ", \"type\": \"" << to_string(p.type)
      << "\", \"unit\": " << detail::json_string(p.unit)
      << ", \"default\": " << (p.has_default ? detail::json_number(p.default_value) : "null")
      << ", \"min\": " << detail::json_number(p.min) << ", \"max\": " << detail::json_number(p.max);
    if (p.type == ParameterType::List) o << ", \"count\": " << p.count;
    o << ", \"applies_to\": " << detail::json_string(p.applies_to)
      << ", \"element\": " << detail::json_string(p.element) << ", \"attribute\": " << detail::json_string(p.attribute)
      << ", \"help\": " << detail::json_string(p.help) << "}";
    first = false;
  }
  o << "\n]}\n";
  return o.str();
}

}  // namespace mobmanip::sim
