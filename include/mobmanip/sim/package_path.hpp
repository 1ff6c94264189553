#pragma once
/// \file
/// \brief Where the project's data lives (`urdf/`, `meshes/`, `worlds/`) and what `package://mobmanip/...`
/// names, in a source tree and in an installed tree alike.

#include <string>
#include <vector>

namespace mobmanip::sim {

/// \brief The folders that may hold the project's data, in the order they are searched:
/// 1. `$MOBMANIP_DATA_DIR`, when set;
/// 2. `<prefix>/share/mobmanip` beside the running executable (`<prefix>/bin/...`: a relocated install);
/// 3. the source tree this library was built from (when it still exists);
/// 4. the configured install prefix's `share/mobmanip`.
/// Only folders that exist are listed.
std::vector<std::string> data_directories();

/// True when `text` starts with `package://mobmanip/`.
bool is_package_uri(const std::string& text);

/// True when `text` starts with a URI scheme (`name://`).
bool has_uri_scheme(const std::string& text);

/// \brief The file `package://mobmanip/REL` names: REL in the first of data_directories() that has it.
/// \param searched When not null, receives the folders looked in (for a message).
/// \return The path, or an empty string when no data folder has it.
std::string resolve_package_uri(const std::string& uri, std::string* searched = nullptr);

}  // namespace mobmanip::sim
