#pragma once
// A glTF 2.0 document being assembled: accessors over one binary buffer, materials, meshes, nodes and one
// animation, serialised as a .glb (glTF 2.0 specification, "GLB File Format Specification").

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mobmanip::render::gltf {

/// The shortest decimal text that reads back as the same double (locale-free; finite values only).
std::string number(double x);
/// A JSON string literal of `text` (quotes, backslashes and control characters escaped).
std::string quoted(const std::string& text);

/// bufferView targets.
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963, kNoTarget = 0;

/// One node: a name, an optional mesh, its transform in the parent node and its children.
struct Node {
  std::string name;
  int mesh = -1;
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Vector4f rotation{0.0f, 0.0f, 0.0f, 1.0f};  ///< unit quaternion x y z w
  std::vector<int> children;
};

class Document {
 public:
  /// \brief Appends `count` elements of `components` floats (1, 3 or 4: SCALAR, VEC3, VEC4) as an accessor in
  /// its own bufferView; with `bounds` the accessor carries min and max. \return the accessor index.
  int add_floats(const float* data, std::size_t count, int components, int target, bool bounds);
  /// Appends triangle indices (uint32) as an accessor. \return the accessor index.
  int add_indices(const std::uint32_t* data, std::size_t count);
  /// The material of a colour (one per distinct rgba, in order of first use). \return its index.
  int material(const Eigen::Vector4f& rgba);
  /// A mesh of one triangle primitive; `normal` -1 = none. \return the mesh index.
  int add_mesh(int position, int normal, int indices, int material);
  /// \return the node index.
  int add_node(Node node);
  Node& node(int index) { return nodes_[static_cast<std::size_t>(index)]; }
  int node_count() const { return static_cast<int>(nodes_.size()); }
  /// A LINEAR sampler (keyframe times `input`, values `output`) driving `path` of `node` in the animation.
  void animate(int node, const char* path, int input, int output);

  /// The .glb: 12-byte header, the JSON chunk (padded with spaces), the BIN chunk (padded with zeros).
  std::string glb(const std::string& scene_name, const std::string& animation_name) const;

 private:
  int add_view(const std::string& bytes, int target);
  std::string json(const std::string& scene_name, const std::string& animation_name) const;

  std::string bin_;
  std::vector<std::string> accessors_, views_, meshes_, materials_, samplers_, channels_;
  std::vector<Eigen::Vector4f> colours_;
  std::vector<Node> nodes_;
};

}  // namespace mobmanip::render::gltf
