// The renderer: its programs and framebuffers, and the public API. The static scene's upload is in
// scene_upload.cpp, the passes of a frame in draw_passes.cpp, the overlays in overlays.cpp.
#include "mobmanip/render/renderer.hpp"

#include <algorithm>
#include <string>

#include "renderer_impl.hpp"
#include "shaders.hpp"

namespace mobmanip::render {

using detail::Vertex;

Renderer::Impl::~Impl() {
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

bool Renderer::Impl::fail(const std::string& why) {
  message = why;
  return false;
}

GLuint Renderer::Impl::compile(GLenum type, const char* source, const char* name) {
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

GLuint Renderer::Impl::link(const char* vertex, const char* fragment, const char* name, const std::string& defines) {
  // the definitions go right after the fragment source's first line (its #version)
  std::string source = fragment;
  source.insert(source.find('\n') + 1, defines);
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, name);
  const GLuint fs = vs != 0 ? compile(GL_FRAGMENT_SHADER, source.c_str(), name) : 0;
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

bool Renderer::Impl::init() {
  if (options.width <= 0 || options.height <= 0) return fail("render: width and height must be positive");
  if (options.shadow_taps != 1 && options.shadow_taps != 4)
    return fail("render: shadow_taps must be 1 or 4, not " + std::to_string(options.shadow_taps));
  if (!context.make_current()) return fail("GL: could not make the context current");
  std::string missing;
  if (!gl.load(context, &missing)) return fail("GL: entry point " + missing + " not found");
  if (!link_programs() || !create_colour_framebuffers() || !create_shadow_map()) return false;
  create_fixed_buffers();
  return true;
}

// the five programs and their uniform locations
bool Renderer::Impl::link_programs() {
  const std::string scene_defines = "#define SHADOWS " + std::to_string(options.shadows ? 1 : 0) +
                                    "\n#define SHADOW_TAPS " + std::to_string(options.shadow_taps) + "\n";
  scene_program = link(detail::kSceneVertex, detail::kSceneFragment, "scene", scene_defines);
  shadow_program = scene_program ? link(detail::kShadowVertex, detail::kShadowFragment, "shadow") : 0;
  sky_program = shadow_program ? link(detail::kFullScreenVertex, detail::kSkyFragment, "sky") : 0;
  overlay_program = sky_program ? link(detail::kOverlayVertex, detail::kOverlayFragment, "overlay") : 0;
  edge_program = overlay_program ? link(detail::kFullScreenVertex, detail::kEdgeFilterFragment, "edge filter") : 0;
  if (edge_program == 0) return false;
  auto u = [&](GLuint p, const char* n) { return gl.GetUniformLocation(p, n); };
  su = {u(scene_program, "u_model"),
        u(scene_program, "u_view_proj"),
        u(scene_program, "u_albedo"),
        u(scene_program, "u_grid"),
        u(scene_program, "u_normal_map"),
        u(scene_program, "u_normals"),
        u(scene_program, "u_normals_uv"),
        u(scene_program, "u_relief"),
        u(scene_program, "u_to_light"),
        u(scene_program, "u_sun"),
        u(scene_program, "u_sky_ambient"),
        u(scene_program, "u_ground_ambient"),
        u(scene_program, "u_eye"),
        u(scene_program, "u_haze"),
        u(scene_program, "u_haze_distance"),
        u(scene_program, "u_shadow_map"),
        u(scene_program, "u_light_view_proj"),
        u(scene_program, "u_shadow_texel"),
        u(scene_program, "u_normal_offset")};
  shu = {u(shadow_program, "u_model"), u(shadow_program, "u_light_view_proj")};
  sky = {u(sky_program, "u_inverse_view_proj"), u(sky_program, "u_eye"), u(sky_program, "u_zenith"),
         u(sky_program, "u_horizon"), u(sky_program, "u_to_light")};
  ou = {u(overlay_program, "u_view_proj"), u(overlay_program, "u_colour")};
  eu = {u(edge_program, "u_image"), u(edge_program, "u_texel")};
  return true;
}

bool Renderer::Impl::create_colour_framebuffers() {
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
  return true;
}

bool Renderer::Impl::create_shadow_map() {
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
  return true;
}

void Renderer::Impl::create_fixed_buffers() {
  // fixed helpers: an empty VAO (sky), the ground quad, the overlay stream
  gl.GenVertexArrays(1, &empty_vao);
  const float s = 1.0f;
  const Vertex quad[4] = {
      {{-s, -s, 0}, {0, 0, 1}}, {{s, -s, 0}, {0, 0, 1}}, {{-s, s, 0}, {0, 0, 1}}, {{s, s, 0}, {0, 0, 1}}};
  ground_vao = make_vertex_array(&ground_vbo, quad, sizeof quad, true);
  overlay_vao = make_vertex_array(&overlay_vbo, nullptr, 0, false);
}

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
RenderStatus Renderer::read_depth(float* metres) {
  return impl_->read_depth(metres);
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
