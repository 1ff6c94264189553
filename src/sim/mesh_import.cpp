// Mesh files for the model loader: URDF filenames resolved, files read with assimp.
#include "mesh_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "mobmanip/sim/model_loader.hpp"

namespace mobmanip::sim::urdf_detail {

namespace fs = std::filesystem;

namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

fs::path resolve_mesh_path(const std::string& filename, const fs::path& urdf_dir, const Source& src, int line,
                           const std::string& owner) {
  const std::string package_prefix = "package://mobmanip/";
  if (starts_with(filename, package_prefix))
    return (urdf_dir.parent_path() / filename.substr(package_prefix.size())).lexically_normal();
  if (starts_with(filename, "package://"))
    src.fail(line, owner + ": mesh " + in_quotes(filename) + ": only package://mobmanip/ is known (no ROS here)");
  const std::string path = starts_with(filename, "file://") ? filename.substr(7) : filename;
  if (path.empty()) src.fail(line, owner + ": <mesh> has an empty filename");
  const fs::path p(path);
  return (p.is_absolute() ? p : urdf_dir / p).lexically_normal();
}

namespace {

/// What append_node() saw that the loader rejects.
struct MeshFaults {
  double reach = 0.0;      ///< m, the largest |x|, |y| or |z| of a scaled vertex (infinite for a non-finite one)
  bool bad_index = false;  ///< a face names a vertex its mesh does not have
};

void append_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, const Eigen::Vector3d& scale,
                 Mesh& out, MeshFaults& faults) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  Eigen::Matrix3d linear;
  Eigen::Vector3d offset;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) linear(r, c) = scale[r] * transform[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
    offset[r] = scale[r] * transform[static_cast<unsigned>(r)][3];
  }
  const Eigen::Matrix3d normal_map = linear.inverse().transpose();
  const bool mirrored = linear.determinant() < 0.0;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d q = linear * Eigen::Vector3d(p.x, p.y, p.z) + offset;
      const double reach = q.allFinite() ? q.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
      faults.reach = std::max(faults.reach, reach);
      // beyond the limit the mesh is rejected; no float conversion of a value a float cannot hold
      out.vertices.push_back(reach <= kMaxModelSize ? Eigen::Vector3f(q.cast<float>()) : Eigen::Vector3f::Zero());
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      if (mesh->HasNormals())
        n = normal_map * Eigen::Vector3d(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
      const double length = n.norm();
      out.normals.push_back(length > 1e-12 && std::isfinite(length) ? Eigen::Vector3f((n / length).cast<float>())
                                                                    : Eigen::Vector3f::Zero());
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines are not surfaces
      if (face.mIndices[0] >= mesh->mNumVertices || face.mIndices[1] >= mesh->mNumVertices ||
          face.mIndices[2] >= mesh->mNumVertices) {
        faults.bad_index = true;
        continue;
      }
      out.indices.push_back(base + face.mIndices[0]);
      out.indices.push_back(base + face.mIndices[mirrored ? 2 : 1]);
      out.indices.push_back(base + face.mIndices[mirrored ? 1 : 2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    append_node(scene, node->mChildren[c], transform, scale, out, faults);
}

}  // namespace

Mesh load_mesh(const fs::path& path, const Eigen::Vector3d& scale, const Source& src, int line,
               const std::string& owner) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) src.fail(line, owner + ": mesh file " + in_quotes(path.string()) + " not found");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                                              aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    src.fail(line, owner + ": cannot read mesh " + in_quotes(path.string()) + ": " + importer.GetErrorString());
  Mesh mesh;
  mesh.path = path.string();
  MeshFaults faults;
  append_node(scene, scene->mRootNode, aiMatrix4x4(), scale, mesh, faults);
  if (faults.bad_index)
    src.fail(line, owner + ": mesh " + in_quotes(path.string()) + " has a face with a vertex index out of range");
  if (!(faults.reach <= kMaxModelSize)) {
    std::ostringstream what;
    what << owner << ": mesh " << in_quotes(path.string()) << " scaled by " << format_vector(scale) << " reaches "
         << faults.reach << " m from the link frame; the limit is " << kMaxModelSize << " m";
    src.fail(line, what.str());
  }
  if (mesh.indices.empty()) src.fail(line, owner + ": mesh " + in_quotes(path.string()) + " has no triangles");
  for (std::uint32_t i : mesh.indices) {
    if (mesh.normals[i].squaredNorm() == 0.0f)
      src.fail(line, owner + ": mesh " + in_quotes(path.string()) + " has a degenerate triangle (no normal)");
  }
  return mesh;
}

}  // namespace mobmanip::sim::urdf_detail
