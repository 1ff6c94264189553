// The project's data folders and package://mobmanip/ paths.

#include "mobmanip/sim/package_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>

#include "mobmanip/sim/error.hpp"

#ifndef MOBMANIP_SOURCE_DATA_DIR
#define MOBMANIP_SOURCE_DATA_DIR ""
#endif
#ifndef MOBMANIP_INSTALL_DATA_DIR
#define MOBMANIP_INSTALL_DATA_DIR ""
#endif

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;
constexpr const char* kPackagePrefix = "package://mobmanip/";

std::vector<std::string>& added_directories() {
  static std::vector<std::string> folders;
  return folders;
}

}  // namespace

void add_data_directory(const std::string& folder) {
  added_directories().push_back(folder);
}

std::vector<std::string> data_directories() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("MOBMANIP_DATA_DIR"); env && *env) candidates.emplace_back(env);
  for (const auto& folder : added_directories()) candidates.push_back(folder);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back((exe.parent_path().parent_path() / "share" / "mobmanip").string());
  candidates.emplace_back(MOBMANIP_SOURCE_DATA_DIR);
  candidates.emplace_back(MOBMANIP_INSTALL_DATA_DIR);
  std::vector<std::string> out;
  for (const auto& c : candidates) {
    if (c.empty() || !fs::is_directory(c, ec)) continue;
    const std::string norm = fs::path(c).lexically_normal().string();
    bool seen = false;
    for (const auto& o : out) seen = seen || o == norm;
    if (!seen) out.push_back(norm);
  }
  return out;
}

bool is_package_uri(const std::string& text) {
  return text.rfind(kPackagePrefix, 0) == 0;
}

bool has_uri_scheme(const std::string& text) {
  const auto colon = text.find("://");
  if (colon == std::string::npos || colon == 0) return false;
  for (std::size_t i = 0; i < colon; ++i) {
    const char c = text[i];
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (i > 0 && c >= '0' && c <= '9'))) return false;
  }
  return true;
}

std::string resolve_package_uri(const std::string& uri, std::string* searched) {
  if (!is_package_uri(uri)) return {};
  const fs::path rel = fs::path(uri.substr(std::char_traits<char>::length(kPackagePrefix))).lexically_normal();
  if (searched) searched->clear();
  if (rel.empty() || rel.is_absolute() || *rel.begin() == "..") return {};
  std::error_code ec;
  for (const auto& dir : data_directories()) {
    if (searched) *searched += (searched->empty() ? "" : ", ") + dir;
    const fs::path p = fs::path(dir) / rel;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  if (searched && searched->empty()) *searched = "no data folder: set MOBMANIP_DATA_DIR";
  return {};
}

bool is_rover_preset_name(const std::string& spec) {
  if (spec.empty()) return false;
  for (const char c : spec)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

std::string resolve_rover_preset(const std::string& name, std::string* searched) {
  if (!is_rover_preset_name(name)) return {};
  return resolve_package_uri(std::string(kPackagePrefix) + "urdf/" + (name == "paper" ? "rover" : name) + ".urdf",
                             searched);
}

std::vector<std::string> rover_presets() {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& dir : data_directories()) {
    for (fs::directory_iterator it(fs::path(dir) / "urdf", ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() != ".urdf") continue;
      const std::string stem = it->path().stem().string();
      names.insert(stem == "rover" ? "paper" : stem);
    }
  }
  return {names.begin(), names.end()};
}

std::string find_rover_urdf(const std::string& spec, const std::string& what) {
  std::error_code ec;
  if (spec.empty()) throw InputError(what + ": empty (a URDF path or a preset name)");
  if (!is_rover_preset_name(spec) || fs::is_regular_file(spec, ec)) {
    if (!fs::is_regular_file(spec, ec)) throw InputError(what + ": no such file: " + spec);
    return fs::path(spec).lexically_normal().string();
  }
  std::string searched;
  const std::string path = resolve_rover_preset(spec, &searched);
  if (path.empty()) {
    std::string known;
    for (const auto& n : rover_presets()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(what + ": unknown rover preset '" + spec + "' (presets: " + (known.empty() ? "none" : known) +
                     "; looked in " + searched + ")");
  }
  return path;
}

}  // namespace mobmanip::sim
