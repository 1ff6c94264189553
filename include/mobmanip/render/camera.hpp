#pragma once
/// \file
/// \brief Cameras (chase, side, top, fixed) and the projection the renderer uses.
///
/// Conventions: world frame z up (m). A CameraView is an eye, a target and an up vector plus a vertical
/// field of view; `view_matrix` is the usual right-handed look-at (camera looks along its -z), and
/// `projection_matrix` maps the view volume to OpenGL clip space (NDC depth -1..1). Pixel coordinates
/// have (0, 0) at the top-left corner of the image, x to the right, y down, pixel centres at +0.5.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/scene.hpp"

namespace mobmanip::render {

/// One camera placement.
struct CameraView {
  Eigen::Vector3d eye{-4.0, -4.0, 3.0};              ///< m, world
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< m, world
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();     ///< world; must not be parallel to target - eye
  double fov_y = 50.0 * kDegToRad;                   ///< rad, vertical field of view
  double near_clip = 0.05;                           ///< m
  double far_clip = 400.0;                           ///< m
};

/// World -> camera transform of a view.
Eigen::Matrix4f view_matrix(const CameraView& view);
/// Camera -> clip transform of a view for an image of aspect width / height.
Eigen::Matrix4f projection_matrix(const CameraView& view, double aspect);
/// \brief Where a world point lands in a width x height image.
/// \return (x, y) in pixels from the top-left corner, and false when the point is behind the eye.
bool project_to_pixel(const CameraView& view, int width, int height, const Eigen::Vector3d& world,
                      Eigen::Vector2d* pixel);

/// How a camera moves.
enum class CameraMode {
  kChase,  ///< behind and above the focus, turning with focus_yaw, smoothed
  kSide,   ///< to the right of the focus' heading, looking at it sideways, smoothed
  kTop,    ///< straight above the focus (image up = world +y), smoothed
  kFixed,  ///< eye and target given in CameraOptions
};

/// "chase", "side", "top" or "fixed".
const char* to_string(CameraMode mode);
/// Parses a camera name; false (and *mode untouched) for anything else.
bool parse_camera_mode(const std::string& name, CameraMode* mode);

/// Camera parameters; distances in m, angles in deg, times in s.
struct CameraOptions {
  CameraMode mode = CameraMode::kChase;
  double fov_y_deg = 50.0;
  // defaults frame a rover about 1 m long
  double distance = 3.2;                        ///< chase / side: horizontal distance from the focus
  double height = 1.4;                          ///< chase: eye height above the focus (side: half of it)
  double top_height = 8.0;                      ///< top: eye height above the focus
  double look_ahead = 0.6;                      ///< chase: target this far ahead of the focus along the heading
  double smoothing_time = 0.4;                  ///< time constant of the exponential follow (0 = rigid)
  Eigen::Vector3d fixed_eye{-5.0, -5.0, 3.0};   ///< fixed: eye (world)
  Eigen::Vector3d fixed_target{0.0, 0.0, 0.3};  ///< fixed: target (world)
  double near_clip = 0.05;
  double far_clip = 400.0;
};

/// \brief A camera that follows ScenePoses::focus / focus_yaw over time.
///
/// Smoothing is exponential in simulated time (ScenePoses::time): a frame dt after the previous one moves
/// the smoothed focus and heading by 1 - exp(-dt / smoothing_time) of the remaining gap, so the result does
/// not depend on the frame rate. The first frame (or one earlier than the last) snaps.
class CameraRig {
 public:
  explicit CameraRig(const CameraOptions& options = CameraOptions{});
  /// The view for this frame (updates the smoothing state).
  CameraView update(const sim::ScenePoses& poses);
  /// Forgets the smoothing state: the next update snaps.
  void reset() { initialised_ = false; }
  const CameraOptions& options() const { return options_; }

 private:
  CameraOptions options_;
  bool initialised_ = false;
  double last_time_ = 0.0;
  Eigen::Vector3d focus_ = Eigen::Vector3d::Zero();
  double yaw_ = 0.0;
};

}  // namespace mobmanip::render
