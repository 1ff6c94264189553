#pragma once
/// \file
/// \brief Where the project's data lives (`urdf/`, `meshes/`, `worlds/`) and what `package://mobmanip/...`
/// names, in a source tree and in an installed tree alike.

#include <string>
#include <vector>

namespace mobmanip::sim {

/// \brief The folders that may hold the project's data, in the order they are searched:
/// 1. `$MOBMANIP_DATA_DIR`, when set;
/// 2. the folders added with add_data_directory(), in the order they were added;
/// 3. `<prefix>/share/mobmanip` beside the running executable (`<prefix>/bin/...`: a relocated install);
/// 4. the source tree this library was built from (when it still exists);
/// 5. the configured install prefix's `share/mobmanip`.
/// Only folders that exist are listed.
std::vector<std::string> data_directories();

/// \brief Adds a data folder for this process, searched after `$MOBMANIP_DATA_DIR` (e.g. the Python
/// package's own copy of the data, which is not beside the interpreter). Not thread-safe against a
/// concurrent data_directories(); call it once at start-up.
void add_data_directory(const std::string& folder);

/// True when `text` starts with `package://mobmanip/`.
bool is_package_uri(const std::string& text);

/// True when `text` starts with a URI scheme (`name://`).
bool has_uri_scheme(const std::string& text);

/// \brief The file `package://mobmanip/REL` names: REL in the first of data_directories() that has it.
/// \param searched When not null, receives the folders looked in (for a message).
/// \return The path, or an empty string when no data folder has it.
std::string resolve_package_uri(const std::string& uri, std::string* searched = nullptr);

/// True when `spec` reads as a rover preset name rather than a path: one or more letters, digits, '_' or
/// '-' (no '/', no '.').
bool is_rover_preset_name(const std::string& spec);

/// \brief The URDF of rover preset `name` (docs/robot.md "Presets"): `urdf/rover.urdf` for `paper`, else
/// `urdf/NAME.urdf`, in the first of data_directories() that has it.
/// \param searched When not null, receives the folders looked in (for a message).
/// \return The path, or an empty string when no data folder has it.
std::string resolve_rover_preset(const std::string& name, std::string* searched = nullptr);

/// The presets the data folders hold (each `urdf/*.urdf`, `rover.urdf` as `paper`), sorted, for messages.
std::vector<std::string> rover_presets();

/// \brief The URDF `--rover` or `<rover preset>` names: an existing file for a path, the preset's URDF for a
/// preset name.
/// \throws InputError "WHAT: ..." naming the value and, for an unknown preset, the ones there are.
std::string find_rover_urdf(const std::string& spec, const std::string& what);

}  // namespace mobmanip::sim
