#pragma once
// Internal to the renderer: Renderer::Impl, the GL objects it owns and the steps of a frame. Its member
// functions are defined by stage: renderer.cpp (programs, framebuffers, the public API), scene_upload.cpp
// (the static scene into GPU buffers), draw_passes.cpp (the shadow pass, the colour pass, read-back) and
// overlays.cpp (overlay ribbons).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gl_api.hpp"
#include "mobmanip/render/heightfield_mesh.hpp"
#include "mobmanip/render/renderer.hpp"
#include "render_math.hpp"

namespace mobmanip::render {
namespace detail {

struct Vertex {
  float position[3];
  float normal[3];
};

// A mesh inside the shared vertex / index buffers.
struct MeshRange {
  GLint base_vertex = 0;
  GLsizei index_count = 0;
  std::size_t first_index = 0;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // bounding sphere in the mesh frame
  float radius = 0.0f;
};

struct GpuTerrain {
  TerrainMesh mesh;  // CPU copy of the tiles (the arrays themselves are cleared after upload)
  GLuint vao = 0, vbo = 0, ibo = 0;
  GLuint normal_texture = 0;
  Eigen::Vector4f normals_uv = Eigen::Vector4f::Zero();  // world xy -> texel-centred uv
  Eigen::Vector4f rgba;
  std::vector<int> level;                    // per tile, this frame
  std::vector<std::pair<float, int>> order;  // (distance from the eye, tile), nearest first, this frame
};

}  // namespace detail

struct Renderer::Impl {
  GlContext& context;
  RenderOptions options;
  detail::GlApi gl;
  RenderStats stats;
  std::string message;

  // programs and their uniforms
  GLuint scene_program = 0, shadow_program = 0, sky_program = 0, overlay_program = 0, edge_program = 0;
  struct {
    GLint model, view_proj, albedo, grid, normal_map, normals, normals_uv, relief, to_light, sun, sky_ambient,
        ground_ambient, eye, haze, haze_distance, shadow_map, light_view_proj, shadow_texel, normal_offset;
  } su{};
  struct {
    GLint model, light_view_proj;
  } shu{};
  struct {
    GLint inverse_view_proj, eye, zenith, horizon, to_light;
  } sky{};
  struct {
    GLint view_proj, colour;
  } ou{};
  struct {
    GLint image, texel;
  } eu{};

  // framebuffers
  // draw_fbo: multisampled renderbuffers, or a colour texture (for the edge filter) and a depth buffer
  GLuint draw_fbo = 0, draw_colour = 0, draw_depth = 0, draw_texture = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0;  // single-sampled, read back
  GLuint shadow_fbo = 0, shadow_texture = 0;

  // static geometry
  GLuint empty_vao = 0;
  GLuint mesh_vao = 0, mesh_vbo = 0, mesh_ibo = 0;
  GLuint ground_vao = 0, ground_vbo = 0;
  GLuint overlay_vao = 0, overlay_vbo = 0;
  std::size_t overlay_capacity = 0;  // vertices
  std::vector<Eigen::Vector3f> overlay_vertices;
  std::vector<std::size_t> overlay_ends;  // per overlay line: one past its last vertex in overlay_vertices
  std::vector<detail::MeshRange> meshes;
  std::vector<sim::SceneObject> objects;
  std::vector<detail::GpuTerrain> terrains;
  bool ground_plane = true;
  Eigen::Vector3f to_light = Eigen::Vector3f(0.4f, 0.3f, 1.0f).normalized();

  // this frame
  Eigen::Matrix4f light_view_proj = Eigen::Matrix4f::Identity();
  std::vector<Eigen::Matrix4f> object_world;  // per object, this frame
  std::vector<unsigned char> object_valid;

  Impl(GlContext& c, const RenderOptions& o) : context(c), options(o) {}
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // ---- programs and framebuffers (renderer.cpp) ----
  bool fail(const std::string& why);
  // True when a shader's compile status or a program's link status is set; otherwise the log goes to message.
  template <typename GetIv, typename GetLog>
  bool built(GLuint object, GLenum pname, GetIv get_iv, GetLog get_log, const std::string& what) {
    GLint ok = 0;
    get_iv(object, pname, &ok);
    if (ok != GL_FALSE) return true;
    char log[2048] = {};
    get_log(object, sizeof log, nullptr, log);
    message = "GL: " + what + ": " + log;
    return false;
  }
  GLuint compile(GLenum type, const char* source, const char* name);
  GLuint link(const char* vertex, const char* fragment, const char* name, const std::string& defines = {});
  bool init();
  bool link_programs();
  bool create_colour_framebuffers();
  bool create_shadow_map();
  void create_fixed_buffers();

  // ---- the static scene (scene_upload.cpp) ----
  void release_scene();
  // A VAO over one buffer: Vertex layout (position + normal) or bare positions.
  GLuint make_vertex_array(GLuint* vbo, const void* data, std::size_t bytes, bool with_normals);
  GLuint make_indexed(GLuint* vbo, GLuint* ibo, const std::vector<detail::Vertex>& vertices,
                      const std::vector<std::uint32_t>& indices);
  RenderStatus upload(const sim::SceneDescription& scene);
  // every index in range, every mesh triangles with a normal per vertex, every heightfield whole; else
  // `message` says what is wrong
  bool valid_scene(const sim::SceneDescription& scene);
  // meshes: one vertex and one index buffer for all
  void upload_meshes(const sim::SceneDescription& scene);
  // a heightfield as tiled levels of detail, with its full-resolution normals as a texture
  detail::GpuTerrain upload_terrain(const sim::SceneHeightfield& hf);

  // ---- per frame (draw_passes.cpp) ----
  void render(const sim::ScenePoses& poses, const CameraView& view);
  void place_objects(const sim::ScenePoses& poses);
  // Level of detail per terrain tile from the projected cell size at the tile's nearest point; full
  // resolution (what ODE collides with) near the focus whatever the distance to the eye.
  void choose_terrain_levels(const CameraView& view, const Eigen::Vector3d& focus_point);
  void draw_mesh(std::size_t object_index, GLint model_location);
  bool object_in(const detail::Frustum& f, std::size_t i) const;
  // Tiles in front-to-back order; colour_pass: set the albedo and count culled / drawn tiles.
  long long draw_terrain(const detail::Frustum& f, GLint model_location, bool colour_pass);
  void shadow_pass(const sim::ScenePoses& poses, const CameraView& view);
  void set_albedo(const Eigen::Vector4f& rgba);
  // the lit-geometry program and its per-frame uniforms
  void set_scene_uniforms(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye);
  // lit geometry, roughly front to back so that the early depth test skips hidden fragments
  void draw_objects_and_terrain(const detail::Frustum& f);
  void draw_ground_plane(const CameraView& view);
  // sky last: a full-screen triangle on the far plane, shaded only where the depth is still clear
  void draw_sky(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye);
  // into the read-back buffer: resolve the samples, or edge-filter, or copy
  void resolve_frame();
  /// True when the frame is resolved into resolve_fbo (multisampled, or edge-filtered); else read in place.
  bool resolves() const { return options.msaa_samples > 1 || options.edge_antialiasing; }
  void read_rgb(std::uint8_t* rgb);
  RenderStatus read_depth(float* metres);
  CameraView last_view;              // the view of the last frame (its clip planes turn depth into metres)
  std::vector<float> depth_scratch;  // window depth 0..1, bottom row first

  // ---- overlays (overlays.cpp) ----
  // Camera-facing ribbons, width in pixels, one quad per segment (a little longer to close the joints).
  void build_overlay(const sim::ScenePoses& poses, const CameraView& view);
  // overlays on top of the geometry they lie on
  void draw_overlays(const sim::ScenePoses& poses, const CameraView& view, const Eigen::Matrix4f& view_proj);
};

}  // namespace mobmanip::render
