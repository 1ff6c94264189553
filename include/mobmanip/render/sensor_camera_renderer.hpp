#pragma once
/// \file
/// \brief The simulator's cameras (`<camera>` in `<sensors>`) drawn by the off-screen renderer: the render
/// library's implementation of sim::SensorImageRenderer (sim/sensor_images.hpp).
///
/// One GL context for all the cameras, one Renderer per distinct image size (cameras of one size share
/// it and its uploaded scene). A camera's view: the eye at the camera's origin, looking along its +x with
/// its +z up (CameraSensorSpec's optical frame), its vertical field of view, near and far clip; RGB through
/// Renderer::read_rgb, depth through Renderer::read_depth (m along the view axis, +inf for nothing drawn).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/render/camera.hpp"
#include "mobmanip/render/gl_context.hpp"
#include "mobmanip/render/renderer.hpp"
#include "mobmanip/sim/sensor_images.hpp"

namespace mobmanip::render {

/// \brief The render options of a sensor camera: the renderer's defaults without the ground grid (a
/// drawing aid, not something a camera on the rover would see), without the edge anti-aliasing filter (it
/// blends colours across an edge, where the depth image has one surface per pixel: without it both images
/// show the surface at each pixel's centre) and with a 512-texel shadow map; width and height are the
/// camera's.
RenderOptions sensor_camera_options();

/// \brief The renderer's view of a camera of `spec` at world pose `pose` (camera -> world).
CameraView sensor_camera_view(const sim::CameraSensorSpec& spec, const Frame& pose);

/// \brief Draws the cameras of a simulation. No allocation per image after each camera's first.
class SensorCameraRenderer : public sim::SensorImageRenderer {
 public:
  /// `options`: the look of the images (sizes are each camera's own).
  explicit SensorCameraRenderer(RenderOptions options = sensor_camera_options());
  ~SensorCameraRenderer() override;
  /// \throws sim::InputError "FILE:LINE: <camera> 'NAME': ..." when no GL context can be made or the
  /// renderer refuses the camera's size or the scene.
  void begin(const sim::SceneDescription& scene, const std::vector<sim::CameraSensorSpec>& cameras,
             const std::string& world_path) override;
  /// \throws std::runtime_error when the GL context fails mid-run.
  void render(std::size_t k, const sim::ScenePoses& poses, sim::CameraImage& image) override;
  /// The GL context's backend and driver (empty before begin()).
  std::string description() const;
  /// Renderers made by begin(): one per distinct camera size.
  std::size_t renderer_count() const { return renderers_.size(); }

 private:
  RenderOptions options_;
  std::unique_ptr<GlContext> context_;
  std::vector<std::unique_ptr<Renderer>> renderers_;
  std::vector<sim::CameraSensorSpec> cameras_;
  std::vector<std::size_t> renderer_of_;  // camera -> renderers_ index
};

}  // namespace mobmanip::render
