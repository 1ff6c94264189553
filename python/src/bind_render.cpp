// mobmanip.Renderer: off-screen frames of a Simulator as numpy arrays (OSMesa, or EGL where OSMesa is gone).

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>

#include <cstdint>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "mobmanip/render/camera.hpp"
#include "mobmanip/render/gl_context.hpp"
#include "mobmanip/render/renderer.hpp"
#include "simulator.hpp"

namespace mobmanip::python {

namespace {

using Image = nb::ndarray<nb::numpy, std::uint8_t, nb::shape<-1, -1, 3>>;
using Depth = nb::ndarray<nb::numpy, float, nb::shape<-1, -1>>;

class Renderer {
 public:
  Renderer(int width, int height, const std::string& camera, bool shadows, int msaa) {
    if (width < 16 || height < 16 || width > 8192 || height > 8192)
      throw nb::value_error(
          ("width, height: must be within 16..8192 pixels, not " + std::to_string(width) + "x" + std::to_string(height))
              .c_str());
    if (msaa != 1 && msaa != 4) throw nb::value_error(("msaa: 1 or 4, not " + std::to_string(msaa)).c_str());
    mode_ = parse_mode(camera);
    render::GlContextOptions co;
    co.width = width;
    co.height = height;
    std::string why;
    context_ = render::create_offscreen_context(co, &why);
    if (!context_) throw std::runtime_error("renderer: no off-screen GL context: " + why);
    options_.width = width;
    options_.height = height;
    options_.shadows = shadows;
    options_.msaa_samples = msaa;
    renderer_ = render::Renderer::create(*context_, options_, &why);
    if (!renderer_) throw std::runtime_error("renderer: " + why);
  }

  Image render(Simulator& sim, const std::optional<std::string>& camera, nb::handle eye, nb::handle target,
               double fov_deg) {
    draw(sim, camera, eye, target, fov_deg);
    return read_rgb();
  }

  std::pair<Image, Depth> render_rgbd(Simulator& sim, const std::optional<std::string>& camera, nb::handle eye,
                                      nb::handle target, double fov_deg) {
    draw(sim, camera, eye, target, fov_deg);
    Image rgb = read_rgb();
    const std::size_t w = static_cast<std::size_t>(options_.width), h = static_cast<std::size_t>(options_.height);
    auto* depth = new float[w * h];
    nb::capsule owner(depth, [](void* p) noexcept { delete[] static_cast<float*>(p); });
    if (renderer_->read_depth(depth) != render::RenderStatus::kOk)
      throw nb::value_error(("render_rgbd: " + renderer_->message()).c_str());
    return {rgb, Depth(depth, {h, w}, owner)};
  }

  int width() const { return options_.width; }
  int height() const { return options_.height; }
  std::string description() const { return context_->description(); }

 private:
  void draw(Simulator& sim, const std::optional<std::string>& camera, nb::handle eye, nb::handle target,
            double fov_deg) {
    require_finite(fov_deg, "fov_deg");
    if (fov_deg <= 1.0 || fov_deg >= 179.0) throw nb::value_error("fov_deg: must be within (1, 179)");
    if (sim.generation() != generation_) {  // another simulator, or the same one reset
      if (renderer_->upload(sim.simulation().scene()) != render::RenderStatus::kOk)
        throw std::runtime_error("renderer: " + renderer_->message());
      generation_ = sim.generation();
      rigs_reset();
    }
    sim.simulation().scene_poses(poses_);
    render::CameraView view;
    if (!eye.is_none() || !target.is_none()) {
      if (eye.is_none() || target.is_none()) throw nb::value_error("eye, target: give both for a fixed camera");
      view.eye = array_arg<Eigen::Vector3d>(eye, "eye");
      view.target = array_arg<Eigen::Vector3d>(target, "target");
      if ((view.eye - view.target).norm() < 1e-9) throw nb::value_error("eye, target: must differ");
      view.fov_y = fov_deg * kDegToRad;
    } else {
      const render::CameraMode mode = camera ? parse_mode(*camera) : mode_;
      view = rig(mode).update(poses_);
    }
    renderer_->render(poses_, view);
  }

  Image read_rgb() {
    const std::size_t w = static_cast<std::size_t>(options_.width), h = static_cast<std::size_t>(options_.height);
    auto* rgb = new std::uint8_t[w * h * 3];
    nb::capsule owner(rgb, [](void* p) noexcept { delete[] static_cast<std::uint8_t*>(p); });
    renderer_->read_rgb(rgb);
    return Image(rgb, {h, w, 3}, owner);
  }

  static render::CameraMode parse_mode(const std::string& name) {
    render::CameraMode mode = render::CameraMode::kChase;
    if (!render::parse_camera_mode(name, &mode) || mode == render::CameraMode::kFixed)
      throw nb::value_error(
          ("camera: '" + name + "' is not chase, side or top (give eye and target for a fixed one)").c_str());
    return mode;
  }
  render::CameraRig& rig(render::CameraMode mode) {
    auto& slot = rigs_[static_cast<int>(mode)];
    if (!slot) {
      render::CameraOptions o;
      o.mode = mode;
      slot = std::make_unique<render::CameraRig>(o);
    }
    return *slot;
  }
  void rigs_reset() {
    for (auto& r : rigs_)
      if (r) r->reset();
  }

  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  render::RenderOptions options_;
  render::CameraMode mode_ = render::CameraMode::kChase;
  std::unique_ptr<render::CameraRig> rigs_[3];  // chase, side, top: each smoothed in simulated time
  long generation_ = -1;
  sim::ScenePoses poses_;
};

}  // namespace

void bind_render(nb::module_& m) {
  nb::class_<Renderer>(m, "Renderer",
                       "Off-screen frames of a Simulator as (height, width, 3) uint8 RGB arrays, top row first, drawn "
                       "by the project's renderer (shadows, terrain, the rover's meshes). One GL context per "
                       "Renderer; use it from the thread that made it.")
      .def(nb::init<int, int, const std::string&, bool, int>(), nb::arg("width") = 640, nb::arg("height") = 480,
           nb::arg("camera") = "chase", nb::arg("shadows") = true, nb::arg("msaa") = 1,
           "width, height: pixels; camera: the default view (chase, side or top, following the rover); msaa: 1 "
           "(edge filter) or 4 samples.")
      .def("render", &Renderer::render, nb::arg("sim"), nb::arg("camera").none() = nb::none(),
           nb::arg("eye").none() = nb::none(), nb::arg("target").none() = nb::none(), nb::arg("fov_deg") = 50.0,
           "The frame of `sim` now: from `camera` (chase, side, top; default the Renderer's), or from a fixed "
           "`eye` looking at `target` (m, world) with a vertical field of view of fov_deg.")
      .def("render_rgbd", &Renderer::render_rgbd, nb::arg("sim"), nb::arg("camera").none() = nb::none(),
           nb::arg("eye").none() = nb::none(), nb::arg("target").none() = nb::none(), nb::arg("fov_deg") = 50.0,
           "As render(), and the depth: (rgb, depth) with depth (height, width) float32, each pixel's distance "
           "from the eye along the viewing direction (m), inf where nothing was drawn (the sky). Needs msaa=1.")
      .def_prop_ro("width", &Renderer::width)
      .def_prop_ro("height", &Renderer::height)
      .def_prop_ro("description", &Renderer::description, "The GL backend, version and renderer.");
}

}  // namespace mobmanip::python
