// The project's data folders and package://mobmanip/ paths.

#include "mobmanip/sim/package_path.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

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

}  // namespace

std::vector<std::string> data_directories() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("MOBMANIP_DATA_DIR"); env && *env) candidates.emplace_back(env);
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

}  // namespace mobmanip::sim
