#pragma once
/// \file
/// \brief The seam between the simulator's cameras (`<camera>` in `<sensors>`) and whoever draws their images.
///
/// The simulator never includes GL: a Simulation whose world has cameras is given a SensorImageRenderer
/// (the renderer library implements it: render::SensorCameraRenderer) and calls it on each step a camera is
/// due, with the scene poses of that step and the camera's world pose. A world with cameras and no renderer
/// is an InputError at the first camera's line.

#include <cstddef>
#include <string>
#include <vector>

#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/sensors.hpp"

namespace mobmanip::sim {

/// \brief Draws camera images of a simulated scene (RGB, metric depth).
class SensorImageRenderer {
 public:
  virtual ~SensorImageRenderer() = default;
  /// \brief Called once, in the Simulation's constructor, before the first image: the static scene and the
  /// world's cameras (index k below is into `cameras`); `world_path` is for messages.
  /// \throws InputError "FILE:LINE: <camera> 'NAME': ..." for a camera it cannot draw (no GL context, an
  /// image larger than the GL implementation allows).
  virtual void begin(const SceneDescription& scene, const std::vector<CameraSensorSpec>& cameras,
                     const std::string& world_path) = 0;
  /// \brief Draws camera `k` seeing the bodies at `poses` from `image.pose` (camera -> world, the optical
  /// frame of CameraSensorSpec): fills `image.rgb` and, when the camera has depth, `image.depth` (both already of
  /// width * height pixels; depth in m along the camera's +x, +inf where nothing is seen). Must not
  /// allocate once each camera has drawn its first image.
  virtual void render(std::size_t k, const ScenePoses& poses, CameraImage& image) = 0;
};

}  // namespace mobmanip::sim
