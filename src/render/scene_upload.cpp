// The renderer's static scene: meshes into one vertex and one index buffer, heightfields into tiled
// levels of detail with a normal texture; validation first, so that a bad scene uploads nothing.
#include <algorithm>
#include <cmath>
#include <string>

#include "renderer_impl.hpp"

namespace mobmanip::render {

using detail::GpuTerrain;
using detail::MeshRange;
using detail::Vertex;

void Renderer::Impl::release_scene() {
  for (auto& t : terrains) {
    gl.DeleteVertexArrays(1, &t.vao);
    gl.DeleteTextures(1, &t.normal_texture);
    const GLuint bufs[] = {t.vbo, t.ibo};
    gl.DeleteBuffers(2, bufs);
  }
  terrains.clear();
  if (mesh_vao != 0) {
    gl.DeleteVertexArrays(1, &mesh_vao);
    const GLuint bufs[] = {mesh_vbo, mesh_ibo};
    gl.DeleteBuffers(2, bufs);
    mesh_vao = mesh_vbo = mesh_ibo = 0;
  }
}

GLuint Renderer::Impl::make_vertex_array(GLuint* vbo, const void* data, std::size_t bytes, bool with_normals) {
  GLuint vao = 0;
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, *vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data, with_normals ? GL_STATIC_DRAW : GL_STREAM_DRAW);
  const GLsizei stride = with_normals ? static_cast<GLsizei>(sizeof(Vertex)) : static_cast<GLsizei>(3 * sizeof(float));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  if (with_normals) {
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  }
  gl.BindVertexArray(0);
  return vao;
}

GLuint Renderer::Impl::make_indexed(GLuint* vbo, GLuint* ibo, const std::vector<Vertex>& vertices,
                                    const std::vector<std::uint32_t>& indices) {
  const GLuint vao = make_vertex_array(vbo, vertices.data(), vertices.size() * sizeof(Vertex), true);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, ibo);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, *ibo);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                indices.data(), GL_STATIC_DRAW);
  gl.BindVertexArray(0);
  return vao;
}

RenderStatus Renderer::Impl::upload(const sim::SceneDescription& scene) {
  if (!context.make_current()) {
    message = "GL: could not make the context current";
    return RenderStatus::kContextFailed;
  }
  if (!valid_scene(scene)) return RenderStatus::kBadInput;
  release_scene();
  upload_meshes(scene);
  for (const auto& hf : scene.heightfields) terrains.push_back(upload_terrain(hf));
  ground_plane = scene.ground_plane;
  const Eigen::Vector3f travel = scene.sun_direction.cast<float>();
  to_light = travel.norm() > 0.0f ? Eigen::Vector3f(-travel.normalized()) : Eigen::Vector3f::UnitZ();
  return RenderStatus::kOk;
}

bool Renderer::Impl::valid_scene(const sim::SceneDescription& scene) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const int m = scene.objects[i].mesh;
    if (m < 0 || static_cast<std::size_t>(m) >= scene.meshes.size()) {
      message = "render: object " + std::to_string(i) + " names mesh " + std::to_string(m) + " of " +
                std::to_string(scene.meshes.size());
      return false;
    }
  }
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const auto& mesh = scene.meshes[i];
    const bool normals_ok = mesh.normals.size() == mesh.vertices.size();
    const bool indices_ok = std::all_of(mesh.indices.begin(), mesh.indices.end(),
                                        [&](std::uint32_t k) { return k < mesh.vertices.size(); });
    if (!normals_ok || !indices_ok || mesh.indices.size() % 3 != 0) {
      message = "render: mesh " + std::to_string(i) + " has " + std::to_string(mesh.vertices.size()) + " vertices, " +
                std::to_string(mesh.normals.size()) + " normals and " + std::to_string(mesh.indices.size()) +
                " indices (some out of range or not triangles)";
      return false;
    }
  }
  for (std::size_t i = 0; i < scene.heightfields.size(); ++i) {
    const auto& hf = scene.heightfields[i];
    if (hf.samples_x < 2 || hf.samples_y < 2 || hf.size_x <= 0.0 || hf.size_y <= 0.0 ||
        hf.heights.size() != static_cast<std::size_t>(hf.samples_x) * static_cast<std::size_t>(hf.samples_y)) {
      message = "render: heightfield " + std::to_string(i) + " needs >= 2 x 2 samples, positive size and " +
                "samples_x * samples_y heights";
      return false;
    }
  }
  return true;
}

void Renderer::Impl::upload_meshes(const sim::SceneDescription& scene) {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;
  meshes.clear();
  for (const auto& mesh : scene.meshes) {
    MeshRange range;
    range.base_vertex = static_cast<GLint>(vertices.size());
    range.first_index = indices.size();
    range.index_count = static_cast<GLsizei>(mesh.indices.size());
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
    for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
      const auto& p = mesh.vertices[k];
      const auto& n = mesh.normals[k];
      vertices.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}});
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    if (!mesh.vertices.empty()) {
      range.centre = 0.5f * (lo + hi);
      for (const auto& p : mesh.vertices) range.radius = std::max(range.radius, (p - range.centre).norm());
    }
    indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    meshes.push_back(range);
  }
  if (!vertices.empty()) mesh_vao = make_indexed(&mesh_vbo, &mesh_ibo, vertices, indices);
  objects = scene.objects;
  object_world.assign(objects.size(), Eigen::Matrix4f::Identity());
  object_valid.assign(objects.size(), 0);
}

GpuTerrain Renderer::Impl::upload_terrain(const sim::SceneHeightfield& hf) {
  GpuTerrain t;
  t.mesh = build_terrain_mesh(hf, options.terrain_tile_cells, options.terrain_lod ? 5 : 1);
  std::vector<Vertex> tv(t.mesh.positions.size());
  for (std::size_t k = 0; k < tv.size(); ++k) {
    const auto& p = t.mesh.positions[k];
    const auto& n = t.mesh.normals[k];
    tv[k] = {{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}};
  }
  t.vao = make_indexed(&t.vbo, &t.ibo, tv, t.mesh.indices);
  // full-resolution normals as a texture, so coarse levels of detail keep the fine shading
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(hf.samples_x * hf.samples_y) * 4u);
  for (std::size_t k = 0; k * 4 < texels.size(); ++k) {
    const Eigen::Vector3f& n = t.mesh.normals[k];
    for (int c = 0; c < 3; ++c) {
      texels[4 * k + static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(127.5f * (n[c] + 1.0f)));
    }
    texels[4 * k + 3] = 255;
  }
  gl.GenTextures(1, &t.normal_texture);
  gl.BindTexture(GL_TEXTURE_2D, t.normal_texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, hf.samples_x, hf.samples_y, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const double dx = hf.size_x / (hf.samples_x - 1), dy = hf.size_y / (hf.samples_y - 1);
  const double x_min = hf.centre.x() - 0.5 * hf.size_x, y_min = hf.centre.y() - 0.5 * hf.size_y;
  t.normals_uv = Eigen::Vector4d(1.0 / (dx * hf.samples_x), 1.0 / (dy * hf.samples_y),
                                 (0.5 - x_min / dx) / hf.samples_x, (0.5 - y_min / dy) / hf.samples_y)
                     .cast<float>();
  t.mesh.positions = {};
  t.mesh.normals = {};
  t.mesh.indices = {};
  t.rgba = hf.rgba;
  t.level.assign(t.mesh.tiles.size(), 0);
  t.order.resize(t.mesh.tiles.size());
  return t;
}

}  // namespace mobmanip::render
