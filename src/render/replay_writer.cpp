// A run as one glTF 2.0 binary: the scene's meshes, materials and nodes, the bodies' poses as one animation.

#include "mobmanip/render/replay_writer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <utility>

#include "gltf_document.hpp"
#include "mobmanip/render/heightfield_mesh.hpp"
#include "mobmanip/render/renderer.hpp"

namespace mobmanip::render {
namespace {

constexpr float kGroundMargin = 25.0f;  // m, the ground quad reaches this far beyond everything in the run

Eigen::Vector4f quaternion_xyzw(const Eigen::Matrix3d& rotation) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(rotation).normalized();
  return Eigen::Vector4f(static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()),
                         static_cast<float>(q.w()));
}

gltf::Node placed(std::string name, const Frame& frame) {
  gltf::Node n;
  n.name = std::move(name);
  n.translation = frame.translation.cast<float>();
  n.rotation = quaternion_xyzw(frame.rotation);
  return n;
}

bool drawable(const sim::SceneMesh& m) {
  if (m.vertices.empty() || m.indices.empty() || m.indices.size() % 3 != 0) return false;
  return *std::max_element(m.indices.begin(), m.indices.end()) < m.vertices.size();
}

// POSITION, NORMAL (unit length; none when the mesh has no normal per vertex) and the indices
struct MeshAccessors {
  int position = -1, normal = -1, indices = -1;
};

MeshAccessors add_mesh_data(gltf::Document& doc, const std::vector<Eigen::Vector3f>& vertices,
                            const std::vector<Eigen::Vector3f>& normals, const std::vector<std::uint32_t>& indices) {
  MeshAccessors a;
  a.position = doc.add_floats(vertices.data()->data(), vertices.size(), 3, gltf::kArrayBuffer, true);
  if (normals.size() == vertices.size()) {
    std::vector<Eigen::Vector3f> unit(normals.size());
    for (std::size_t i = 0; i < normals.size(); ++i) {
      const float len = normals[i].norm();
      unit[i] = std::isfinite(len) && len > 0.0f ? Eigen::Vector3f(normals[i] / len) : Eigen::Vector3f::UnitZ();
    }
    a.normal = doc.add_floats(unit.data()->data(), unit.size(), 3, gltf::kArrayBuffer, false);
  }
  a.indices = doc.add_indices(indices.data(), indices.size());
  return a;
}

// The scene's objects as nodes: under their body's node, or static under the root. A scene mesh's data is
// written once; each (mesh, colour) pair it is drawn with is one glTF mesh over that data.
void add_objects(gltf::Document& doc, const sim::SceneDescription& scene, const std::vector<int>& body_nodes,
                 int root) {
  std::vector<MeshAccessors> data(scene.meshes.size());
  std::map<std::pair<int, int>, int> meshes;  // (scene mesh, material) -> glTF mesh
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const sim::SceneObject& o = scene.objects[i];
    if (o.mesh < 0 || o.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const sim::SceneMesh& m = scene.meshes[static_cast<std::size_t>(o.mesh)];
    if (!drawable(m)) continue;
    const bool on_body = o.body >= 0 && o.body < static_cast<int>(body_nodes.size());
    MeshAccessors& a = data[static_cast<std::size_t>(o.mesh)];
    if (a.position < 0) a = add_mesh_data(doc, m.vertices, m.normals, m.indices);
    const int material = doc.material(o.rgba);
    auto [it, added] = meshes.try_emplace({o.mesh, material}, -1);
    if (added) it->second = doc.add_mesh(a.position, a.normal, a.indices, material);
    gltf::Node node = placed("object " + std::to_string(i), o.local);
    node.mesh = it->second;
    const int parent = on_body ? body_nodes[static_cast<std::size_t>(o.body)] : root;
    const int index = doc.add_node(std::move(node));
    doc.node(parent).children.push_back(index);
  }
}

// A heightfield in world coordinates: its samples, their normals as the renderer shades them, ODE's cells
void add_heightfield(gltf::Document& doc, const sim::SceneHeightfield& hf, int index, int root) {
  if (hf.samples_x < 2 || hf.samples_y < 2 ||
      hf.heights.size() != static_cast<std::size_t>(hf.samples_x) * static_cast<std::size_t>(hf.samples_y))
    return;
  TerrainMesh full = build_terrain_mesh(hf, std::max(hf.samples_x, hf.samples_y), 1);
  const std::size_t n = hf.heights.size();  // the samples; the rest are the renderer's skirts
  full.positions.resize(n);
  full.normals.resize(n);
  std::vector<std::uint32_t> indices;
  triangulate_heightfield(hf, &indices);
  const MeshAccessors a = add_mesh_data(doc, full.positions, full.normals, indices);
  gltf::Node node;
  node.name = "heightfield " + std::to_string(index);
  node.mesh = doc.add_mesh(a.position, a.normal, a.indices, doc.material(hf.rgba));
  const int added = doc.add_node(std::move(node));  // first: adding a node may move the others
  doc.node(root).children.push_back(added);
}

// The ground plane z = 0 as a quad over everything the run touched (bodies over all frames, static
// objects, heightfields), kGroundMargin beyond it
void add_ground(gltf::Document& doc, const sim::SceneDescription& scene,
                const std::vector<std::vector<float>>& translations, int root) {
  Eigen::Vector2f lo = Eigen::Vector2f::Zero(), hi = Eigen::Vector2f::Zero();
  auto extend = [&](float x, float y) {
    lo = lo.cwiseMin(Eigen::Vector2f(x, y));
    hi = hi.cwiseMax(Eigen::Vector2f(x, y));
  };
  for (const auto& body : translations)
    for (std::size_t k = 0; k + 2 < body.size(); k += 3) extend(body[k], body[k + 1]);
  for (const sim::SceneObject& o : scene.objects)
    if (o.body < 0) extend(static_cast<float>(o.local.translation.x()), static_cast<float>(o.local.translation.y()));
  for (const sim::SceneHeightfield& hf : scene.heightfields)
    for (const double s : {-0.5, 0.5})
      extend(static_cast<float>(hf.centre.x() + s * hf.size_x), static_cast<float>(hf.centre.y() + s * hf.size_y));
  lo.array() -= kGroundMargin;
  hi.array() += kGroundMargin;
  const std::vector<Eigen::Vector3f> corners = {
      {lo.x(), lo.y(), 0.0f}, {hi.x(), lo.y(), 0.0f}, {hi.x(), hi.y(), 0.0f}, {lo.x(), hi.y(), 0.0f}};
  const MeshAccessors a =
      add_mesh_data(doc, corners, std::vector<Eigen::Vector3f>(4, Eigen::Vector3f::UnitZ()), {0, 1, 2, 0, 2, 3});
  const Eigen::Vector3f rgb = RenderOptions().ground_rgb;
  gltf::Node node;
  node.name = "ground";
  node.mesh =
      doc.add_mesh(a.position, a.normal, a.indices, doc.material(Eigen::Vector4f(rgb.x(), rgb.y(), rgb.z(), 1)));
  const int added = doc.add_node(std::move(node));  // first: adding a node may move the others
  doc.node(root).children.push_back(added);
}

}  // namespace

ReplayWriter::ReplayWriter(Write write) : write_(std::move(write)) {}

void ReplayWriter::begin(const sim::SceneDescription& scene) {
  scene_ = scene;
  begun_ = true;
  written_ = false;
  times_.clear();
  translations_.assign(scene.body_names.size(), {});
  rotations_.assign(scene.body_names.size(), {});
}

void ReplayWriter::frame(const sim::ScenePoses& poses) {
  if (!begun_) return;
  const auto t = static_cast<float>(poses.time);
  if (!std::isfinite(t) || (!times_.empty() && !(t > times_.back()))) return;
  times_.resize(times_.size() + 1, t);  // (push_back(t): a false dangling-pointer warning in GCC 12)
  for (std::size_t b = 0; b < translations_.size(); ++b) {
    std::vector<float>& tr = translations_[b];
    std::vector<float>& rot = rotations_[b];
    const bool fresh =
        b < poses.bodies.size() && poses.bodies[b].translation.allFinite() && poses.bodies[b].rotation.allFinite();
    if (!fresh) {  // the previous pose again, or the identity
      const std::size_t nt = tr.size(), nr = rot.size();
      if (nt == 0) {
        tr.insert(tr.end(), {0.0f, 0.0f, 0.0f});
        rot.insert(rot.end(), {0.0f, 0.0f, 0.0f, 1.0f});
      } else {
        tr.insert(tr.end(), {tr[nt - 3], tr[nt - 2], tr[nt - 1]});
        rot.insert(rot.end(), {rot[nr - 4], rot[nr - 3], rot[nr - 2], rot[nr - 1]});
      }
      continue;
    }
    const Eigen::Vector3f p = poses.bodies[b].translation.cast<float>();
    Eigen::Vector4f q = quaternion_xyzw(poses.bodies[b].rotation);
    // q and -q are the same rotation: keep the one nearest the previous key, so interpolation takes the short way
    if (!rot.empty() && q.dot(Eigen::Map<const Eigen::Vector4f>(&rot[rot.size() - 4])) < 0.0f) q = -q;
    tr.insert(tr.end(), {p.x(), p.y(), p.z()});
    rot.insert(rot.end(), {q.x(), q.y(), q.z(), q.w()});
  }
}

int ReplayWriter::end() {
  if (begun_ && !written_) {
    written_ = true;
    write_(glb());
  }
  return frames();
}

std::string ReplayWriter::glb() const {
  gltf::Document doc;
  gltf::Node root_node;
  root_node.name = "mobmanip z-up to y-up";
  root_node.rotation = Eigen::Vector4f(-std::sqrt(0.5f), 0.0f, 0.0f, std::sqrt(0.5f));  // -90 deg about x
  const int root = doc.add_node(root_node);
  std::vector<int> body_nodes;
  for (std::size_t b = 0; b < scene_.body_names.size(); ++b) {
    gltf::Node n;
    n.name = scene_.body_names[b];
    if (!times_.empty()) {  // the first pose, for viewers showing the scene without playing it
      n.translation = Eigen::Map<const Eigen::Vector3f>(translations_[b].data());
      n.rotation = Eigen::Map<const Eigen::Vector4f>(rotations_[b].data());
    }
    body_nodes.push_back(doc.add_node(std::move(n)));
    doc.node(root).children.push_back(body_nodes.back());
  }
  add_objects(doc, scene_, body_nodes, root);
  for (std::size_t i = 0; i < scene_.heightfields.size(); ++i)
    add_heightfield(doc, scene_.heightfields[i], static_cast<int>(i), root);
  if (scene_.ground_plane) add_ground(doc, scene_, translations_, root);
  if (!times_.empty()) {
    const int input = doc.add_floats(times_.data(), times_.size(), 1, gltf::kNoTarget, true);
    for (std::size_t b = 0; b < body_nodes.size(); ++b) {
      doc.animate(body_nodes[b], "translation", input,
                  doc.add_floats(translations_[b].data(), times_.size(), 3, gltf::kNoTarget, false));
      doc.animate(body_nodes[b], "rotation", input,
                  doc.add_floats(rotations_[b].data(), times_.size(), 4, gltf::kNoTarget, false));
    }
  }
  return doc.glb("mobmanip replay", "run");
}

void FanOutFrameSink::add(sim::FrameSink* sink, bool counted) {
  if (sink) sinks_.emplace_back(sink, counted);
}

void FanOutFrameSink::begin(const sim::SceneDescription& scene) {
  for (auto& [sink, counted] : sinks_) sink->begin(scene);
}

void FanOutFrameSink::frame(const sim::ScenePoses& poses) {
  for (auto& [sink, counted] : sinks_) sink->frame(poses);
}

int FanOutFrameSink::end() {
  int frames = 0;
  std::exception_ptr first;
  for (auto& [sink, counted] : sinks_) {
    try {
      const int n = sink->end();
      if (counted) frames += n;
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
  return frames;
}

}  // namespace mobmanip::render
