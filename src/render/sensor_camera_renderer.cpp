// The simulator's cameras through the off-screen renderer: one context, a renderer per image size.

#include "mobmanip/render/sensor_camera_renderer.hpp"

#include <algorithm>
#include <stdexcept>

#include "mobmanip/sim/error.hpp"

namespace mobmanip::render {

RenderOptions sensor_camera_options() {
  RenderOptions o;
  o.ground_grid = false;
  o.edge_antialiasing = false;  // each RGB pixel the surface at its centre, as its depth pixel is
  o.shadow_map_size = 512;      // 4 cm texels over the 20 m shadowed square: finer than a 320 x 240 camera sees
  return o;
}

CameraView sensor_camera_view(const sim::CameraSensorSpec& spec, const Frame& pose) {
  CameraView v;
  v.eye = pose.translation;
  v.target = pose.translation + pose.rotation.col(0);
  v.up = pose.rotation.col(2);
  v.fov_y = spec.fov_y;
  v.near_clip = spec.near_clip;
  v.far_clip = spec.far_clip;
  return v;
}

SensorCameraRenderer::SensorCameraRenderer(RenderOptions options) : options_(options) {}

SensorCameraRenderer::~SensorCameraRenderer() {
  renderers_.clear();  // before their context
}

void SensorCameraRenderer::begin(const sim::SceneDescription& scene, const std::vector<sim::CameraSensorSpec>& cameras,
                                 const std::string& world_path) {
  renderers_.clear();
  renderer_of_.clear();
  cameras_ = cameras;
  if (cameras.empty()) return;
  const auto fail = [&](const sim::CameraSensorSpec& c, const std::string& why) {
    throw sim::InputError(sim::sensor_where(c.file, c.line, world_path) + "<camera> '" + c.name +
                          "': the renderer cannot draw it: " + why);
  };
  std::string error;
  if (!context_) {
    GlContextOptions co;
    co.width = cameras.front().width;
    co.height = cameras.front().height;
    context_ = create_offscreen_context(co, &error);
    if (!context_) fail(cameras.front(), error);
  }
  std::vector<const sim::CameraSensorSpec*> sizes;  // the first camera of each size
  for (const sim::CameraSensorSpec& c : cameras) {
    const auto same = [&](const sim::CameraSensorSpec* s) { return s->width == c.width && s->height == c.height; };
    const auto found = std::find_if(sizes.begin(), sizes.end(), same);
    renderer_of_.push_back(static_cast<std::size_t>(found - sizes.begin()));
    if (found != sizes.end()) continue;
    sizes.push_back(&c);
    RenderOptions o = options_;
    o.width = c.width;
    o.height = c.height;
    o.msaa_samples = 1;  // read_depth needs a single-sampled depth buffer
    std::unique_ptr<Renderer> r = Renderer::create(*context_, o, &error);
    if (!r) fail(c, error);
    if (r->upload(scene) != RenderStatus::kOk) fail(c, r->message());
    renderers_.push_back(std::move(r));
  }
}

void SensorCameraRenderer::render(std::size_t k, const sim::ScenePoses& poses, sim::CameraImage& image) {
  const sim::CameraSensorSpec& c = cameras_[k];
  Renderer& r = *renderers_[renderer_of_[k]];
  r.render(poses, sensor_camera_view(c, image.pose));
  r.read_rgb(image.rgb.data());
  if (c.depth && r.read_depth(image.depth.data()) != RenderStatus::kOk)
    throw std::runtime_error("camera '" + c.name + "': " + r.message());
}

std::string SensorCameraRenderer::description() const {
  return context_ ? context_->description() : std::string();
}

}  // namespace mobmanip::render
