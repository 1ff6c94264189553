// The renderer: GPU buffers for the static scene, a shadow pass, the colour pass, read-back.
#include "mobmanip/render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "mobmanip/render/detail/gl_api.hpp"
#include "mobmanip/render/heightfield_mesh.hpp"

namespace mobmanip::render {
namespace {

// ---- shaders (GLSL 3.30 core) -----------------------------------------------------------------------

constexpr const char* kSceneVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_view_proj;
out vec3 v_world;
out vec3 v_normal;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;
  gl_Position = u_view_proj * world;
}
)";

constexpr const char* kSceneFragment = R"(#version 330 core
in vec3 v_world;
in vec3 v_normal;
uniform vec4 u_albedo;          // linear colour (display colour squared)
uniform int u_grid;             // 1: draw the 1 m / 10 m grid
uniform int u_normal_map;       // 1: shading normal from u_normals (terrain), else the vertex normal
uniform sampler2D u_normals;    // terrain normals, n * 0.5 + 0.5, one texel per sample
uniform vec4 u_normals_uv;      // uv = world.xy * u_normals_uv.xy + u_normals_uv.zw
uniform float u_relief;         // slope exaggeration of the terrain normals (1 = true slopes)
uniform vec3 u_to_light;        // unit, towards the sun
uniform vec3 u_sun;             // linear radiance
uniform vec3 u_sky_ambient;
uniform vec3 u_ground_ambient;
uniform vec3 u_eye;
uniform vec3 u_haze;            // linear
uniform float u_haze_distance;
uniform int u_shadows;
uniform sampler2DShadow u_shadow_map;
uniform mat4 u_light_view_proj;
uniform float u_shadow_texel;   // uv units
uniform float u_normal_offset;  // m
out vec4 frag_colour;

float grid_line(vec2 p, float spacing, float width_px) {
  vec2 q = p / spacing;
  vec2 d = abs(fract(q - 0.5) - 0.5) / max(fwidth(q), vec2(1e-6));
  return 1.0 - clamp(min(d.x, d.y) / width_px, 0.0, 1.0);
}

float sun_visibility(vec3 p, vec3 n) {
  vec4 s = u_light_view_proj * vec4(p + n * u_normal_offset, 1.0);
  vec3 c = s.xyz * 0.5 + 0.5;
  if (c.x <= 0.0 || c.y <= 0.0 || c.x >= 1.0 || c.y >= 1.0 || c.z >= 1.0) return 1.0;
  // four bilinear comparisons half a texel apart: a 3 x 3 texel tent filter
  float h = 0.5 * u_shadow_texel;
  float sum = texture(u_shadow_map, vec3(c.x - h, c.y - h, c.z)) + texture(u_shadow_map, vec3(c.x + h, c.y - h, c.z)) +
              texture(u_shadow_map, vec3(c.x - h, c.y + h, c.z)) + texture(u_shadow_map, vec3(c.x + h, c.y + h, c.z));
  vec2 edge = min(c.xy, 1.0 - c.xy);
  return mix(1.0, 0.25 * sum, clamp(min(edge.x, edge.y) * 12.0, 0.0, 1.0));
}

void main() {
  vec3 n;
  if (u_normal_map != 0) {
    n = texture(u_normals, v_world.xy * u_normals_uv.xy + u_normals_uv.zw).xyz * 2.0 - 1.0;
    n = normalize(vec3(n.xy * u_relief, n.z));  // slopes exaggerated for shading only, so relief reads
  } else {
    n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
  }
  vec3 albedo = u_albedo.rgb;
  if (u_grid != 0) {
    // fades with distance, and away on steep faces (the grid is a plan-view xy grid)
    float fade = clamp(1.0 - length(v_world - u_eye) / 80.0, 0.0, 1.0) * smoothstep(0.5, 0.8, n.z);
    float g = max(0.30 * grid_line(v_world.xy, 1.0, 1.0), 0.55 * grid_line(v_world.xy, 10.0, 1.6));
    albedo *= 1.0 - g * fade;
  }
  float lambert = max(dot(n, u_to_light), 0.0);
  float visible = (u_shadows != 0 && lambert > 0.0) ? sun_visibility(v_world, n) : 1.0;
  vec3 ambient = mix(u_ground_ambient, u_sky_ambient, 0.5 + 0.5 * n.z);
  vec3 colour = albedo * (ambient + u_sun * (lambert * visible));
  vec3 to_eye = v_world - u_eye;
  float d2 = dot(to_eye, to_eye);
  float haze = d2 / (d2 + u_haze_distance * u_haze_distance);  // clear nearby, 1/2 at the haze distance
  colour = mix(colour, u_haze, haze);
  frag_colour = vec4(sqrt(colour), 1.0);  // gamma 2
}
)";

constexpr const char* kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform mat4 u_light_view_proj;
void main() { gl_Position = u_light_view_proj * (u_model * vec4(a_position, 1.0)); }
)";

constexpr const char* kShadowFragment = R"(#version 330 core
void main() {}
)";

// A full-screen triangle from gl_VertexID on the far plane (sky and post-processing).
constexpr const char* kFullScreenVertex = R"(#version 330 core
out vec2 v_ndc;
void main() {
  v_ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(v_ndc, 1.0, 1.0);
}
)";

// Edge anti-aliasing on the finished image: where the local luma contrast (centre and its four
// neighbours, fetched unfiltered) is high, blend along the edge direction (perpendicular to the luma
// gradient) with bilinear taps, keeping the result inside the neighbourhood's luma range so that texture
// detail is not smeared. Most pixels leave after the five cheap fetches.
constexpr const char* kEdgeFilterFragment = R"(#version 330 core
in vec2 v_ndc;
uniform sampler2D u_image;
uniform vec2 u_texel;  // 1 / size
out vec4 frag_colour;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_image, 0) - 1;
  vec3 centre = texelFetch(u_image, p, 0).rgb;
  float lc = luma(centre);
  float n = luma(texelFetch(u_image, min(p + ivec2(0, 1), last), 0).rgb);
  float s = luma(texelFetch(u_image, max(p - ivec2(0, 1), ivec2(0)), 0).rgb);
  float e = luma(texelFetch(u_image, min(p + ivec2(1, 0), last), 0).rgb);
  float w = luma(texelFetch(u_image, max(p - ivec2(1, 0), ivec2(0)), 0).rgb);
  float lo = min(lc, min(min(n, s), min(e, w)));
  float hi = max(lc, max(max(n, s), max(e, w)));
  if (hi - lo < max(0.05, 0.15 * hi)) {
    frag_colour = vec4(centre, 1.0);
    return;
  }
  vec2 uv = (vec2(p) + 0.5) * u_texel;
  vec2 along = vec2(s - n, e - w);  // perpendicular to the gradient (e - w, n - s)
  float shortest = min(abs(along.x), abs(along.y)) + max(0.03 * (n + s + e + w), 0.01);
  along = clamp(along / shortest, vec2(-6.0), vec2(6.0)) * u_texel;
  vec3 inner = 0.5 * (texture(u_image, uv - along / 6.0).rgb + texture(u_image, uv + along / 6.0).rgb);
  vec3 outer = 0.5 * inner + 0.25 * (texture(u_image, uv - along * 0.5).rgb + texture(u_image, uv + along * 0.5).rgb);
  float l_outer = luma(outer);
  frag_colour = vec4((l_outer < lo || l_outer > hi) ? inner : outer, 1.0);
}
)";

constexpr const char* kSkyFragment = R"(#version 330 core
in vec2 v_ndc;
uniform mat4 u_inverse_view_proj;
uniform vec3 u_eye;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform vec3 u_to_light;
out vec4 frag_colour;
void main() {
  vec4 far_point = u_inverse_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far_point.xyz / far_point.w - u_eye);
  float up = clamp(dir.z, 0.0, 1.0);
  vec3 colour = mix(u_horizon, u_zenith, sqrt(up));
  if (dir.z < 0.0) colour = u_horizon * (1.0 + 0.4 * dir.z);
  float sun = max(dot(dir, u_to_light), 0.0);
  // sun glow and disc by repeated squaring (sun^32 + sun^512), cheaper than pow on llvmpipe
  float s2 = sun * sun, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8, s32 = s16 * s16;
  float s512 = s32 * s32;
  s512 *= s512;
  s512 *= s512;
  s512 *= s512;
  colour += vec3(1.0, 0.95, 0.8) * (0.25 * s32 + 0.6 * s512);
  frag_colour = vec4(min(colour, vec3(1.0)), 1.0);
}
)";

constexpr const char* kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_position, 1.0); }
)";

constexpr const char* kOverlayFragment = R"(#version 330 core
uniform vec3 u_colour;
out vec4 frag_colour;
void main() { frag_colour = vec4(u_colour, 1.0); }
)";

// ---- small helpers -----------------------------------------------------------------------------------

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

// Six planes (a, b, c, d) with inside a x + b y + c z + d >= 0, from a view-projection matrix.
using Frustum = std::array<Eigen::Vector4f, 6>;

Frustum frustum_planes(const Eigen::Matrix4f& m) {
  Frustum f;
  for (int i = 0; i < 3; ++i) {
    f[static_cast<std::size_t>(2 * i)] = (m.row(3) + m.row(i)).transpose();
    f[static_cast<std::size_t>(2 * i + 1)] = (m.row(3) - m.row(i)).transpose();
  }
  for (auto& p : f) p /= p.head<3>().norm();
  return f;
}

bool sphere_visible(const Frustum& f, const Eigen::Vector3f& c, float r) {
  for (const auto& p : f) {
    if (p.head<3>().dot(c) + p.w() < -r) return false;
  }
  return true;
}

bool box_visible(const Frustum& f, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  for (const auto& p : f) {
    const Eigen::Vector3f corner((p.x() >= 0.0f) ? hi.x() : lo.x(), (p.y() >= 0.0f) ? hi.y() : lo.y(),
                                 (p.z() >= 0.0f) ? hi.z() : lo.z());
    if (p.head<3>().dot(corner) + p.w() < 0.0f) return false;
  }
  return true;
}

Eigen::Matrix4f orthographic(float left, float right, float bottom, float top, float near_plane, float far_plane) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / (right - left);
  m(1, 1) = 2.0f / (top - bottom);
  m(2, 2) = -2.0f / (far_plane - near_plane);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
  return m;
}

Eigen::Matrix4f to_matrix(const Frame& f) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = f.rotation.cast<float>();
  m.topRightCorner<3, 1>() = f.translation.cast<float>();
  return m;
}

// Display colour to the shader's linear space (gamma 2, undone by a sqrt in the shader).
Eigen::Vector3f to_linear(const Eigen::Vector3f& c) {
  return c.cwiseProduct(c);
}

}  // namespace

// ---- the implementation --------------------------------------------------------------------------------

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
        ground_ambient, eye, haze, haze_distance, shadows, shadow_map, light_view_proj, shadow_texel, normal_offset;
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
  std::vector<MeshRange> meshes;
  std::vector<sim::SceneObject> objects;
  std::vector<GpuTerrain> terrains;
  bool ground_plane = true;
  Eigen::Vector3f to_light = Eigen::Vector3f(0.4f, 0.3f, 1.0f).normalized();

  // this frame
  Eigen::Matrix4f light_view_proj = Eigen::Matrix4f::Identity();
  std::vector<Eigen::Matrix4f> object_world;  // per object, this frame
  std::vector<unsigned char> object_valid;

  Impl(GlContext& c, const RenderOptions& o) : context(c), options(o) {}

  ~Impl() {
    if (!context.make_current() || gl.DeleteBuffers == nullptr) return;
    release_scene();
    for (GLuint p : {scene_program, shadow_program, sky_program, overlay_program, edge_program}) gl.DeleteProgram(p);
    const GLuint fbos[] = {draw_fbo, resolve_fbo, shadow_fbo};
    gl.DeleteFramebuffers(3, fbos);
    const GLuint rbs[] = {draw_colour, draw_depth, resolve_colour};
    gl.DeleteRenderbuffers(3, rbs);
    const GLuint textures[] = {shadow_texture, draw_texture};
    gl.DeleteTextures(2, textures);
    const GLuint vaos[] = {empty_vao, ground_vao, overlay_vao};
    gl.DeleteVertexArrays(3, vaos);
    const GLuint bufs[] = {ground_vbo, overlay_vbo};
    gl.DeleteBuffers(2, bufs);
  }

  void release_scene() {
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

  bool fail(const std::string& why) {
    message = why;
    return false;
  }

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

  GLuint compile(GLenum type, const char* source, const char* name) {
    const GLuint shader = gl.CreateShader(type);
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    if (!built(shader, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog,
               std::string("shader ") + name + " did not compile")) {
      gl.DeleteShader(shader);
      return 0;
    }
    return shader;
  }

  GLuint link(const char* vertex, const char* fragment, const char* name) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
    const GLuint fs = vs != 0 ? compile(GL_FRAGMENT_SHADER, fragment, name) : 0;
    GLuint program = 0;
    if (fs != 0) {
      program = gl.CreateProgram();
      gl.AttachShader(program, vs);
      gl.AttachShader(program, fs);
      gl.LinkProgram(program);
      if (!built(program, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog,
                 std::string("program ") + name + " did not link")) {
        gl.DeleteProgram(program);
        program = 0;
      }
    }
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    return program;
  }

  bool init() {
    if (options.width <= 0 || options.height <= 0) return fail("render: width and height must be positive");
    if (!context.make_current()) return fail("GL: could not make the context current");
    std::string missing;
    if (!gl.load(context, &missing)) return fail("GL: entry point " + missing + " not found");

    scene_program = link(kSceneVertex, kSceneFragment, "scene");
    shadow_program = scene_program ? link(kShadowVertex, kShadowFragment, "shadow") : 0;
    sky_program = shadow_program ? link(kFullScreenVertex, kSkyFragment, "sky") : 0;
    overlay_program = sky_program ? link(kOverlayVertex, kOverlayFragment, "overlay") : 0;
    edge_program = overlay_program ? link(kFullScreenVertex, kEdgeFilterFragment, "edge filter") : 0;
    if (edge_program == 0) return false;
    auto u = [&](GLuint p, const char* n) { return gl.GetUniformLocation(p, n); };
    su = {u(scene_program, "u_model"),        u(scene_program, "u_view_proj"),    u(scene_program, "u_albedo"),
          u(scene_program, "u_grid"),         u(scene_program, "u_normal_map"),   u(scene_program, "u_normals"),
          u(scene_program, "u_normals_uv"),   u(scene_program, "u_relief"),       u(scene_program, "u_to_light"),
          u(scene_program, "u_sun"),          u(scene_program, "u_sky_ambient"),  u(scene_program, "u_ground_ambient"),
          u(scene_program, "u_eye"),          u(scene_program, "u_haze"),         u(scene_program, "u_haze_distance"),
          u(scene_program, "u_shadows"),      u(scene_program, "u_shadow_map"),   u(scene_program, "u_light_view_proj"),
          u(scene_program, "u_shadow_texel"), u(scene_program, "u_normal_offset")};
    shu = {u(shadow_program, "u_model"), u(shadow_program, "u_light_view_proj")};
    sky = {u(sky_program, "u_inverse_view_proj"), u(sky_program, "u_eye"), u(sky_program, "u_zenith"),
           u(sky_program, "u_horizon"), u(sky_program, "u_to_light")};
    ou = {u(overlay_program, "u_view_proj"), u(overlay_program, "u_colour")};
    eu = {u(edge_program, "u_image"), u(edge_program, "u_texel")};

    // colour: drawn multisampled (resolved by a blit) or single-sampled into a texture (edge-filtered)
    GLint max_samples = 1;
    gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
    const int samples = std::clamp(options.msaa_samples, 1, std::max(1, static_cast<int>(max_samples)));
    options.msaa_samples = samples;
    gl.GenFramebuffers(1, &draw_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
    if (samples > 1) {
      gl.GenRenderbuffers(1, &draw_colour);
      gl.BindRenderbuffer(GL_RENDERBUFFER, draw_colour);
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, options.width, options.height);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_colour);
    } else {
      gl.GenTextures(1, &draw_texture);
      gl.BindTexture(GL_TEXTURE_2D, draw_texture);
      gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, options.width, options.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, draw_texture, 0);
    }
    gl.GenRenderbuffers(1, &draw_depth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, draw_depth);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT24, options.width,
                                      options.height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draw_depth);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return fail("GL: the colour framebuffer is incomplete");
    }
    gl.GenRenderbuffers(1, &resolve_colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, resolve_colour);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, 0, GL_RGBA8, options.width, options.height);
    gl.GenFramebuffers(1, &resolve_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return fail("GL: the resolve framebuffer is incomplete");
    }

    // shadow map: a depth texture compared in hardware (bilinear PCF per tap)
    gl.GenTextures(1, &shadow_texture);
    gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, options.shadow_map_size, options.shadow_map_size, 0,
                  GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    gl.GenFramebuffers(1, &shadow_fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
    gl.DrawBuffer(GL_NONE);
    gl.ReadBuffer(GL_NONE);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return fail("GL: the shadow framebuffer is incomplete");
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);

    // fixed helpers: an empty VAO (sky), the ground quad, the overlay stream
    gl.GenVertexArrays(1, &empty_vao);
    const float s = 1.0f;
    const Vertex quad[4] = {
        {{-s, -s, 0}, {0, 0, 1}}, {{s, -s, 0}, {0, 0, 1}}, {{-s, s, 0}, {0, 0, 1}}, {{s, s, 0}, {0, 0, 1}}};
    ground_vao = make_vertex_array(&ground_vbo, quad, sizeof quad, true);
    overlay_vao = make_vertex_array(&overlay_vbo, nullptr, 0, false);
    return true;
  }

  // A VAO over one buffer: Vertex layout (position + normal) or bare positions.
  GLuint make_vertex_array(GLuint* vbo, const void* data, std::size_t bytes, bool with_normals) {
    GLuint vao = 0;
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.GenBuffers(1, vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, *vbo);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), data,
                  with_normals ? GL_STATIC_DRAW : GL_STREAM_DRAW);
    const GLsizei stride =
        with_normals ? static_cast<GLsizei>(sizeof(Vertex)) : static_cast<GLsizei>(3 * sizeof(float));
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    if (with_normals) {
      gl.EnableVertexAttribArray(1);
      gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
    }
    gl.BindVertexArray(0);
    return vao;
  }

  GLuint make_indexed(GLuint* vbo, GLuint* ibo, const std::vector<Vertex>& vertices,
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

  RenderStatus upload(const sim::SceneDescription& scene) {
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

  // every index in range, every mesh triangles with a normal per vertex, every heightfield whole; else
  // `message` says what is wrong
  bool valid_scene(const sim::SceneDescription& scene) {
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

  // meshes: one vertex and one index buffer for all
  void upload_meshes(const sim::SceneDescription& scene) {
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

  // a heightfield as tiled levels of detail, with its full-resolution normals as a texture
  GpuTerrain upload_terrain(const sim::SceneHeightfield& hf) {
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

  // ---- per frame ----

  void place_objects(const sim::ScenePoses& poses) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const auto& o = objects[i];
      if (o.body < 0) {
        object_world[i] = to_matrix(o.local);
        object_valid[i] = 1;
      } else if (static_cast<std::size_t>(o.body) < poses.bodies.size()) {
        object_world[i] = to_matrix(poses.bodies[static_cast<std::size_t>(o.body)] * o.local);
        object_valid[i] = 1;
      } else {
        object_valid[i] = 0;
      }
    }
  }

  // Level of detail per terrain tile from the projected cell size at the tile's nearest point; full
  // resolution (what ODE collides with) near the focus whatever the distance to the eye.
  void choose_terrain_levels(const CameraView& view, const Eigen::Vector3d& focus_point) {
    const Eigen::Vector2f focus = focus_point.head<2>().cast<float>();
    const float exact = static_cast<float>(options.terrain_exact_radius);
    const float pixels_per_radian = static_cast<float>(options.height / (2.0 * std::tan(0.5 * view.fov_y)));
    const Eigen::Vector3f eye = view.eye.cast<float>();
    for (auto& t : terrains) {
      for (std::size_t k = 0; k < t.mesh.tiles.size(); ++k) {
        const auto& tile = t.mesh.tiles[k];
        const Eigen::Vector3f nearest = eye.cwiseMax(tile.box_min).cwiseMin(tile.box_max);
        const float distance = std::max((nearest - eye).norm(), 1e-3f);
        const float cell_pixels = t.mesh.cell_size * pixels_per_radian / distance;
        const Eigen::Vector2f near_focus = focus.cwiseMax(tile.box_min.head<2>()).cwiseMin(tile.box_max.head<2>());
        int level = 0;
        while ((near_focus - focus).norm() > exact && level + 1 < t.mesh.levels &&
               cell_pixels * static_cast<float>(1 << (level + 1)) <= static_cast<float>(options.terrain_lod_pixels)) {
          ++level;
        }
        t.level[k] = level;
        t.order[k] = {distance, static_cast<int>(k)};
      }
      std::sort(t.order.begin(), t.order.end());
    }
  }

  void draw_mesh(std::size_t object_index, GLint model_location) {
    const MeshRange& r = meshes[static_cast<std::size_t>(objects[object_index].mesh)];
    gl.UniformMatrix4fv(model_location, 1, GL_FALSE, object_world[object_index].data());
    gl.DrawElementsBaseVertex(GL_TRIANGLES, r.index_count, GL_UNSIGNED_INT,
                              reinterpret_cast<const void*>(r.first_index * sizeof(std::uint32_t)), r.base_vertex);
  }

  bool object_in(const Frustum& f, std::size_t i) const {
    const MeshRange& r = meshes[static_cast<std::size_t>(objects[i].mesh)];
    const Eigen::Matrix4f& m = object_world[i];
    const Eigen::Vector3f c = m.topLeftCorner<3, 3>() * r.centre + m.topRightCorner<3, 1>();
    return sphere_visible(f, c, r.radius);
  }

  // Tiles in front-to-back order; colour_pass: set the albedo and count culled / drawn tiles.
  long long draw_terrain(const Frustum& f, GLint model_location, bool colour_pass) {
    long long triangles = 0;
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    for (auto& t : terrains) {
      gl.BindVertexArray(t.vao);
      if (colour_pass) {
        set_albedo(t.rgba);
        gl.Uniform1i(su.normal_map, 1);
        gl.Uniform4f(su.normals_uv, t.normals_uv.x(), t.normals_uv.y(), t.normals_uv.z(), t.normals_uv.w());
        gl.ActiveTexture(GL_TEXTURE1);
        gl.BindTexture(GL_TEXTURE_2D, t.normal_texture);
      }
      gl.UniformMatrix4fv(model_location, 1, GL_FALSE, identity.data());
      for (const auto& entry : t.order) {
        const auto k = static_cast<std::size_t>(entry.second);
        const auto& tile = t.mesh.tiles[k];
        if (!box_visible(f, tile.box_min, tile.box_max)) {
          if (colour_pass) ++stats.terrain_tiles_culled;
          continue;
        }
        const auto level = static_cast<std::size_t>(t.level[k]);
        gl.DrawElements(
            GL_TRIANGLES, static_cast<GLsizei>(tile.count[level]), GL_UNSIGNED_INT,
            reinterpret_cast<const void*>(static_cast<std::size_t>(tile.first[level]) * sizeof(std::uint32_t)));
        triangles += tile.count[level] / 3;
        if (colour_pass) ++stats.terrain_tiles_drawn;
      }
    }
    if (colour_pass) gl.Uniform1i(su.normal_map, 0);
    return triangles;
  }

  void shadow_pass(const sim::ScenePoses& poses, const CameraView& view) {
    // light space: a rotation looking along the sun, the square snapped to whole texels around the focus,
    // shifted a little along the view so more of what the camera sees in front of the focus is covered
    CameraView light;
    light.eye = Eigen::Vector3d::Zero();
    light.target = -to_light.cast<double>();
    light.up = std::abs(to_light.z()) > 0.99f ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    const Eigen::Matrix4f light_view = view_matrix(light);
    const float radius = static_cast<float>(options.shadow_radius);
    const float texel = 2.0f * radius / static_cast<float>(options.shadow_map_size);
    Eigen::Vector3d ahead = view.target - view.eye;
    ahead.z() = 0.0;
    const double ahead_norm = ahead.norm();
    const Eigen::Vector3d middle =
        ahead_norm > 1e-6 ? Eigen::Vector3d(poses.focus + (0.4 * options.shadow_radius / ahead_norm) * ahead)
                          : poses.focus;
    Eigen::Vector4f centre =
        light_view * Eigen::Vector4f(static_cast<float>(middle.x()), static_cast<float>(middle.y()),
                                     static_cast<float>(middle.z()), 1.0f);
    centre.x() = std::round(centre.x() / texel) * texel;
    centre.y() = std::round(centre.y() / texel) * texel;
    const float depth = 60.0f;  // m towards and away from the sun
    light_view_proj = orthographic(centre.x() - radius, centre.x() + radius, centre.y() - radius, centre.y() + radius,
                                   -centre.z() - depth, -centre.z() + depth) *
                      light_view;
    const Frustum f = frustum_planes(light_view_proj);

    gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    gl.Viewport(0, 0, options.shadow_map_size, options.shadow_map_size);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.Disable(GL_CULL_FACE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.5f, 2.0f);
    gl.UseProgram(shadow_program);
    gl.UniformMatrix4fv(shu.light_view_proj, 1, GL_FALSE, light_view_proj.data());
    stats.shadow_triangles = options.terrain_casts_shadows ? draw_terrain(f, shu.model, false) : 0;
    if (mesh_vao != 0) {
      gl.BindVertexArray(mesh_vao);
      for (std::size_t i = 0; i < objects.size(); ++i) {
        if (!object_valid[i] || !objects[i].cast_shadow || !object_in(f, i)) continue;
        draw_mesh(i, shu.model);
        stats.shadow_triangles += meshes[static_cast<std::size_t>(objects[i].mesh)].index_count / 3;
      }
    }
    gl.Disable(GL_POLYGON_OFFSET_FILL);
  }

  // Camera-facing ribbons, width in pixels, one quad per segment (a little longer to close the joints).
  void build_overlay(const sim::ScenePoses& poses, const CameraView& view) {
    overlay_vertices.clear();
    overlay_ends.clear();
    const float world_per_pixel_at_1m = static_cast<float>(2.0 * std::tan(0.5 * view.fov_y) / options.height);
    const Eigen::Vector3f eye = view.eye.cast<float>();
    const Eigen::Vector3f lift(0.0f, 0.0f, 0.01f);
    for (const auto& line : poses.overlay_lines) {
      for (std::size_t k = 0; k + 1 < line.size(); ++k) {
        const Eigen::Vector3f a = line[k].cast<float>() + lift, b = line[k + 1].cast<float>() + lift;
        const Eigen::Vector3f along = b - a;
        if (along.norm() < 1e-6f) continue;
        const Eigen::Vector3f mid = 0.5f * (a + b);
        const Eigen::Vector3f side_dir = along.cross(mid - eye);
        if (side_dir.norm() < 1e-9f) continue;
        const float half = 0.5f * static_cast<float>(options.overlay_width_px) * world_per_pixel_at_1m;
        const Eigen::Vector3f sa = side_dir.normalized() * half * (a - eye).norm();
        const Eigen::Vector3f sb = side_dir.normalized() * half * (b - eye).norm();
        const Eigen::Vector3f ea = -along.normalized() * sa.norm(), eb = along.normalized() * sb.norm();
        const Eigen::Vector3f p0 = a + ea - sa, p1 = a + ea + sa, p2 = b + eb - sb, p3 = b + eb + sb;
        overlay_vertices.insert(overlay_vertices.end(), {p0, p2, p1, p1, p2, p3});
      }
      overlay_ends.push_back(overlay_vertices.size());
    }
  }

  void set_albedo(const Eigen::Vector4f& rgba) {
    const Eigen::Vector3f c = to_linear(rgba.head<3>());
    gl.Uniform4f(su.albedo, c.x(), c.y(), c.z(), rgba.w());
  }

  void render(const sim::ScenePoses& poses, const CameraView& view) {
    stats = RenderStats{};
    if (!context.make_current()) return;
    place_objects(poses);
    choose_terrain_levels(view, poses.focus);
    if (options.shadows) shadow_pass(poses, view);

    const double aspect = static_cast<double>(options.width) / options.height;
    const Eigen::Matrix4f view_proj = projection_matrix(view, aspect) * view_matrix(view);
    const Eigen::Vector3f eye = view.eye.cast<float>();

    gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
    gl.Viewport(0, 0, options.width, options.height);
    gl.ClearColor(options.sky_horizon.x(), options.sky_horizon.y(), options.sky_horizon.z(), 1.0f);
    gl.ClearDepth(1.0);
    gl.DepthMask(GL_TRUE);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);

    set_scene_uniforms(view_proj, eye);
    draw_objects_and_terrain(frustum_planes(view_proj));
    if (ground_plane) draw_ground_plane(view);
    draw_overlays(poses, view, view_proj);
    draw_sky(view_proj, eye);
    resolve_frame();
  }

  // the lit-geometry program and its per-frame uniforms
  void set_scene_uniforms(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye) {
    const Eigen::Vector3f horizon = options.sky_horizon;
    gl.UseProgram(scene_program);
    gl.UniformMatrix4fv(su.view_proj, 1, GL_FALSE, view_proj.data());
    gl.UniformMatrix4fv(su.light_view_proj, 1, GL_FALSE, light_view_proj.data());
    gl.Uniform3f(su.to_light, to_light.x(), to_light.y(), to_light.z());
    gl.Uniform3f(su.sun, 1.25f, 1.2f, 1.1f);
    gl.Uniform3f(su.sky_ambient, 0.20f, 0.24f, 0.32f);
    gl.Uniform3f(su.ground_ambient, 0.10f, 0.09f, 0.08f);
    gl.Uniform3f(su.eye, eye.x(), eye.y(), eye.z());
    const Eigen::Vector3f haze = to_linear(horizon);
    gl.Uniform3f(su.haze, haze.x(), haze.y(), haze.z());
    gl.Uniform1f(su.haze_distance, static_cast<float>(options.haze_distance));
    gl.Uniform1i(su.shadows, options.shadows ? 1 : 0);
    gl.Uniform1i(su.shadow_map, 0);
    gl.Uniform1i(su.normals, 1);
    gl.Uniform1f(su.relief, static_cast<float>(options.terrain_relief));
    gl.Uniform1i(su.normal_map, 0);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
    gl.Uniform1f(su.shadow_texel, 1.0f / static_cast<float>(options.shadow_map_size));
    gl.Uniform1f(su.normal_offset,
                 3.0f * static_cast<float>(options.shadow_radius) / static_cast<float>(options.shadow_map_size));
  }

  // lit geometry, roughly front to back so that the early depth test skips hidden fragments
  void draw_objects_and_terrain(const Frustum& f) {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(GL_BACK);
    if (mesh_vao != 0) {
      gl.BindVertexArray(mesh_vao);
      for (std::size_t i = 0; i < objects.size(); ++i) {
        if (!object_valid[i]) continue;
        if (!object_in(f, i)) {
          ++stats.objects_culled;
          continue;
        }
        set_albedo(objects[i].rgba);
        gl.Uniform1i(su.grid, objects[i].grid_lines && options.ground_grid ? 1 : 0);
        draw_mesh(i, su.model);
        ++stats.objects_drawn;
        stats.triangles += meshes[static_cast<std::size_t>(objects[i].mesh)].index_count / 3;
      }
    }
    gl.Uniform1i(su.grid, options.ground_grid ? 1 : 0);
    stats.triangles += draw_terrain(f, su.model, true);
    gl.Disable(GL_CULL_FACE);
  }

  void draw_ground_plane(const CameraView& view) {
    // a large quad under the camera target, pushed back so coincident terrain wins the depth test
    const float extent = static_cast<float>(std::max(200.0, 0.8 * view.far_clip));
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
    model(0, 0) = model(1, 1) = extent;
    model(0, 3) = std::round(static_cast<float>(view.target.x()));
    model(1, 3) = std::round(static_cast<float>(view.target.y()));
    gl.UniformMatrix4fv(su.model, 1, GL_FALSE, model.data());
    set_albedo(Eigen::Vector4f(options.ground_rgb.x(), options.ground_rgb.y(), options.ground_rgb.z(), 1.0f));
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 4.0f);
    gl.BindVertexArray(ground_vao);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    stats.triangles += 2;
  }

  // overlays on top of the geometry they lie on
  void draw_overlays(const sim::ScenePoses& poses, const CameraView& view, const Eigen::Matrix4f& view_proj) {
    build_overlay(poses, view);
    if (!overlay_vertices.empty()) {
      gl.BindVertexArray(overlay_vao);
      gl.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
      if (overlay_vertices.size() > overlay_capacity) {
        overlay_capacity = overlay_vertices.size() * 2;
        gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(overlay_capacity * sizeof(Eigen::Vector3f)), nullptr,
                      GL_STREAM_DRAW);
      }
      gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(overlay_vertices.size() * sizeof(Eigen::Vector3f)),
                       overlay_vertices.data());
      gl.UseProgram(overlay_program);
      gl.UniformMatrix4fv(ou.view_proj, 1, GL_FALSE, view_proj.data());
      gl.DepthFunc(GL_LEQUAL);
      std::size_t begin = 0;
      for (std::size_t line = 0; line < overlay_ends.size(); ++line) {
        const Eigen::Vector3f& c = line < poses.overlay_rgb.size() ? poses.overlay_rgb[line] : options.overlay_rgb;
        gl.Uniform3f(ou.colour, c.x(), c.y(), c.z());
        gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(begin), static_cast<GLsizei>(overlay_ends[line] - begin));
        begin = overlay_ends[line];
      }
    }
  }

  // sky last: a full-screen triangle on the far plane, shaded only where the depth is still clear
  void draw_sky(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye) {
    const Eigen::Vector3f zenith = options.sky_zenith, horizon = options.sky_horizon;
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(sky_program);
    const Eigen::Matrix4f inverse_view_proj = view_proj.inverse();
    gl.UniformMatrix4fv(sky.inverse_view_proj, 1, GL_FALSE, inverse_view_proj.data());
    gl.Uniform3f(sky.eye, eye.x(), eye.y(), eye.z());
    gl.Uniform3f(sky.zenith, zenith.x(), zenith.y(), zenith.z());
    gl.Uniform3f(sky.horizon, horizon.x(), horizon.y(), horizon.z());
    gl.Uniform3f(sky.to_light, to_light.x(), to_light.y(), to_light.z());
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
    gl.BindVertexArray(0);
  }

  // into the read-back buffer: resolve the samples, or edge-filter, or copy
  void resolve_frame() {
    if (options.msaa_samples <= 1 && options.edge_antialiasing) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
      gl.Disable(GL_DEPTH_TEST);
      gl.UseProgram(edge_program);
      gl.ActiveTexture(GL_TEXTURE0);
      gl.BindTexture(GL_TEXTURE_2D, draw_texture);
      gl.Uniform1i(eu.image, 0);
      gl.Uniform2f(eu.texel, 1.0f / static_cast<float>(options.width), 1.0f / static_cast<float>(options.height));
      gl.BindVertexArray(empty_vao);
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
      gl.BindVertexArray(0);
      gl.Enable(GL_DEPTH_TEST);
    } else {
      gl.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo);
      gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
      gl.BlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height, GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
    }
  }

  void read_rgb(std::uint8_t* rgb) {
    if (!context.make_current()) return;
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    context.read_framebuffer(options.width, options.height, rgb);
  }
};

std::unique_ptr<Renderer> Renderer::create(GlContext& context, const RenderOptions& options, std::string* error) {
  auto impl = std::make_unique<Impl>(context, options);
  if (!impl->init()) {
    if (error != nullptr) *error = impl->message;
    return nullptr;
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

RenderStatus Renderer::upload(const sim::SceneDescription& scene) {
  return impl_->upload(scene);
}
void Renderer::render(const sim::ScenePoses& poses, const CameraView& view) {
  impl_->render(poses, view);
}
void Renderer::read_rgb(std::uint8_t* rgb) {
  impl_->read_rgb(rgb);
}
const RenderOptions& Renderer::options() const {
  return impl_->options;
}
const RenderStats& Renderer::stats() const {
  return impl_->stats;
}
const std::string& Renderer::message() const {
  return impl_->message;
}

}  // namespace mobmanip::render
