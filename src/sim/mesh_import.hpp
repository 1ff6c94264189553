#pragma once
// Internal to the model loader: a URDF <mesh> filename to a file, and the file (assimp) to a Mesh.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "mobmanip/sim/rover_model.hpp"
#include "urdf_source.hpp"

namespace mobmanip::sim::urdf_detail {

/// \brief The file a URDF mesh filename names, per load_rover_model()'s rules: `package://mobmanip/`
/// below the folder above `urdf_dir`, `file://` stripped, a relative path from `urdf_dir`.
/// \throws InputError at `line`, `owner` naming the link: another package, an empty filename.
std::filesystem::path resolve_mesh_path(const std::string& filename, const std::filesystem::path& urdf_dir,
                                        const Source& src, int line, const std::string& owner);

/// \brief Reads a mesh file with assimp (triangulated, smooth normals generated where it has none,
/// identical vertices joined), every node's transform applied, then `scale` (per axis).
/// \throws InputError at `line`, `owner` naming the link: a missing or unreadable file, a face with a
///         vertex index out of range, a vertex beyond kMaxModelSize once scaled, no triangles, a
///         degenerate triangle.
Mesh load_mesh(const std::filesystem::path& path, const Eigen::Vector3d& scale, const Source& src, int line,
               const std::string& owner);

}  // namespace mobmanip::sim::urdf_detail
