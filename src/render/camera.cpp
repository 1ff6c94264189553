// Camera placement, look-at and perspective matrices, and the follow cameras.
#include "mobmanip/render/camera.hpp"

#include <cmath>

namespace mobmanip::render {

Eigen::Matrix4f view_matrix(const CameraView& view) {
  const Eigen::Vector3d forward = (view.target - view.eye).normalized();
  const Eigen::Vector3d side = forward.cross(view.up).normalized();
  const Eigen::Vector3d up = side.cross(forward);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = side.transpose();
  m.block<1, 3>(1, 0) = up.transpose();
  m.block<1, 3>(2, 0) = -forward.transpose();
  m(0, 3) = -side.dot(view.eye);
  m(1, 3) = -up.dot(view.eye);
  m(2, 3) = forward.dot(view.eye);
  return m.cast<float>();
}

Eigen::Matrix4f projection_matrix(const CameraView& view, double aspect) {
  const double f = 1.0 / std::tan(0.5 * view.fov_y);
  const double n = view.near_clip, fa = view.far_clip;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (fa + n) / (n - fa);
  p(2, 3) = 2.0 * fa * n / (n - fa);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

bool project_to_pixel(const CameraView& view, int width, int height, const Eigen::Vector3d& world,
                      Eigen::Vector2d* pixel) {
  const Eigen::Matrix4d vp =
      (projection_matrix(view, static_cast<double>(width) / height) * view_matrix(view)).cast<double>();
  const Eigen::Vector4d clip = vp * world.homogeneous();
  if (clip.w() <= 0.0) return false;
  const double x_ndc = clip.x() / clip.w(), y_ndc = clip.y() / clip.w();
  *pixel = Eigen::Vector2d((x_ndc + 1.0) * 0.5 * width, (1.0 - y_ndc) * 0.5 * height);
  return true;
}

const char* to_string(CameraMode mode) {
  switch (mode) {
    case CameraMode::kChase: return "chase";
    case CameraMode::kSide: return "side";
    case CameraMode::kTop: return "top";
    case CameraMode::kFixed: return "fixed";
  }
  return "unknown";
}

bool parse_camera_mode(const std::string& name, CameraMode* mode) {
  for (CameraMode m : {CameraMode::kChase, CameraMode::kSide, CameraMode::kTop, CameraMode::kFixed}) {
    if (name == to_string(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

CameraRig::CameraRig(const CameraOptions& options) : options_(options) {}

CameraView CameraRig::update(const sim::ScenePoses& poses) {
  const double dt = poses.time - last_time_;
  if (!initialised_ || dt < 0.0 || options_.smoothing_time <= 0.0) {
    focus_ = poses.focus;
    yaw_ = poses.focus_yaw;
    initialised_ = true;
  } else {
    const double blend = 1.0 - std::exp(-dt / options_.smoothing_time);
    focus_ += blend * (poses.focus - focus_);
    yaw_ = wrap_angle(yaw_ + blend * wrap_angle(poses.focus_yaw - yaw_));
  }
  last_time_ = poses.time;

  CameraView view;
  view.fov_y = options_.fov_y_deg * kPi / 180.0;
  view.near_clip = options_.near_clip;
  view.far_clip = options_.far_clip;
  const Eigen::Vector3d heading(std::cos(yaw_), std::sin(yaw_), 0.0);
  const Eigen::Vector3d right(std::sin(yaw_), -std::cos(yaw_), 0.0);
  switch (options_.mode) {
    case CameraMode::kChase:
      view.eye = focus_ - options_.distance * heading + Eigen::Vector3d(0, 0, options_.height);
      view.target = focus_ + options_.look_ahead * heading;
      break;
    case CameraMode::kSide:
      view.eye = focus_ + options_.distance * right + Eigen::Vector3d(0, 0, 0.5 * options_.height);
      view.target = focus_;
      break;
    case CameraMode::kTop:
      view.eye = focus_ + Eigen::Vector3d(0, 0, options_.top_height);
      view.target = focus_;
      view.up = Eigen::Vector3d::UnitY();
      break;
    case CameraMode::kFixed:
      view.eye = options_.fixed_eye;
      view.target = options_.fixed_target;
      // looking straight down: image up = world +y
      if ((view.target - view.eye).normalized().cross(view.up).norm() < 1e-6) view.up = Eigen::Vector3d::UnitY();
      break;
  }
  return view;
}

}  // namespace mobmanip::render
