#pragma once
/// \file
/// \brief Six-wheel rocker-bogie kinematics: body twist <-> steering angles and wheel rates (paper eqs. 7-10).
///
/// Frames and units: the body frame of rocker_bogie_geometry.hpp (x forward, y left, z up, origin at the
/// reference point between the middle wheels); the world frame is the ground plane with the heading theta
/// measured from world x to body x, counter-clockwise positive. A body twist is (vx, vy, omega): the
/// velocity of the reference point in body axes (m/s) and the yaw rate (rad/s). Steering angle gamma_i
/// (rad) is the angle from body x to wheel i's rolling direction, counter-clockwise positive; wheel rate
/// phi_dot_i (rad/s) is positive when the wheel rolls the contact point along +(cos gamma_i, sin gamma_i).
///
/// The wheel constraints (docs/kinematics-mobile.md, corrections M1-M3). Wheel i sits at polar coordinates
/// (l_i, alpha_i) and its plane makes the angle beta_i with the line to it (Table 2). Its contact point moves
/// with v_i = (vx - omega y_i, vy + omega x_i). With R(theta) of eq. (9) (world -> body):
///   rolling (eq. 7):     [ s(alpha_i+beta_i)  -c(alpha_i+beta_i)  -l_i c(beta_i) ] R(theta) xi_dot = r_i phi_dot_i
///   no sliding (eq. 8):  [ c(alpha_i+beta_i)   s(alpha_i+beta_i)   l_i s(beta_i) ] R(theta) xi_dot = 0
/// Eq. (8) as printed carries "- r phi_dot": the lateral velocity of a wheel is zero, it has no rolling term
/// (M1). With Table 2's beta_i, alpha_i + beta_i = pi/2 + gamma_i (mod 2 pi), so the rows are
/// u_i^T M_i and n_i^T M_i with u_i = (c gamma_i, s gamma_i), n_i = (-s gamma_i, c gamma_i) and
/// M_i = [1 0 -y_i; 0 1 x_i]: the rolling direction takes the whole contact velocity, the normal none.

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mobmanip/constants.hpp"
#include "mobmanip/detail/sincos.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"

namespace mobmanip {

/// \brief Table 2's alpha_i (rad): polar angle of wheel `index` (0-based) in the body frame.
inline double table2_alpha(const RockerBogieGeometry& g, int index) {
  const double front = std::atan(g.b / (2.0 * g.a));
  const double rear = std::atan(g.b / (2.0 * g.c));
  switch (index) {
    case 0: return front;
    case 1: return 0.5 * kPi;
    case 2: return kPi - rear;
    case 3: return -kPi + rear;
    case 4: return -0.5 * kPi;
    default: return -front;
  }
}

/// \brief Table 2's beta_i (rad) of wheel `index` (0-based) for steering angle gamma (rad; ignored for the
/// fixed middle wheels, beta_2 = 0, beta_5 = pi). beta_4 carries Table 2's extra -2 pi (a range choice only:
/// every constraint uses sin and cos of beta, see M2).
inline double table2_beta(const RockerBogieGeometry& g, int index, double gamma) {
  switch (index) {
    case 1: return 0.0;
    case 4: return kPi;
    case 3: return (0.5 * kPi + gamma) - 2.0 * kPi - table2_alpha(g, index);
    default: return (0.5 * kPi + gamma) - table2_alpha(g, index);
  }
}

/// How a wheel inverse call ended. When several apply, the first in this list is reported.
enum class WheelStatus {
  Ok,                 ///< every wheel rolls without sliding and every steering angle is within limits
  InvalidInput,       ///< NaN / inf in the twist
  FixedWheelSlides,   ///< a fixed (middle) wheel would have to slide sideways: vy != 0 for wheels at x = 0
  SteeringSaturated,  ///< a steering angle was clamped at a limit; its wheel rate is the best rolling match
};

/// Human-readable name of a wheel status.
inline const char* to_string(WheelStatus s) {
  switch (s) {
    case WheelStatus::Ok: return "ok";
    case WheelStatus::InvalidInput: return "invalid_input";
    case WheelStatus::FixedWheelSlides: return "fixed_wheel_slides";
    case WheelStatus::SteeringSaturated: return "steering_saturated";
  }
  return "unknown";
}

/// \brief Steering angles and wheel rates of all six wheels (Table 2 wheel i at index i - 1).
struct WheelCommand {
  WheelStatus status = WheelStatus::InvalidInput;
  std::array<double, kWheelCount> steering{};  ///< rad, gamma_i; 0 for the fixed wheels
  std::array<double, kWheelCount> rate{};      ///< rad/s, phi_dot_i
  std::uint8_t saturated_mask = 0;             ///< bit i - 1 set: wheel i's steering was clamped at a limit
  std::uint8_t sliding_mask = 0;               ///< bit i - 1 set: fixed wheel i would slide sideways
  bool ok() const { return status == WheelStatus::Ok; }
};

/// \brief Result of the forward (odometry) model.
struct WheelOdometry {
  Eigen::Vector3d twist = Eigen::Vector3d::Zero();  ///< body twist (vx m/s, vy m/s, omega rad/s)
  /// m/s, contact slip of wheel i: rigid-body velocity of its contact point minus the velocity its rate and
  /// steering angle claim, in the wheel's axes (x: rolling direction, y: lateral).
  std::array<Eigen::Vector2d, kWheelCount> slip{};
  double slip_rms = 0.0;  ///< m/s, sqrt(sum_i |slip_i|^2 / 6): 0 for consistent wheel data
};

/// \brief Read-only model built once from a geometry: wheel positions and the constant normal matrix of the
/// forward least-squares problem. Precondition: positive radii, a + c > 0, b > 0, steer_min <= steer_max.
class RockerBogieModel {
 public:
  explicit RockerBogieModel(const RockerBogieGeometry& geometry) : geometry_(geometry) {
    valid_ = std::isfinite(geometry.a) && std::isfinite(geometry.b) && std::isfinite(geometry.c) && geometry.a > 0.0 &&
             geometry.b > 0.0 && geometry.c > 0.0 && std::isfinite(geometry.steer_min) &&
             std::isfinite(geometry.steer_max) && geometry.steer_min < geometry.steer_max;
    for (double r : geometry.wheel_radius) valid_ = valid_ && std::isfinite(r) && r > 0.0;
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    for (int i = 0; i < kWheelCount; ++i) {
      position_[i] = geometry.wheel_position(i);
      inv_radius_[i] = 1.0 / geometry.wheel_radius[i];
      const double x = position_[i].x(), y = position_[i].y();
      // M_i^T M_i with M_i = [1 0 -y; 0 1 x]: see twist_from_wheels
      normal(0, 0) += 1.0;
      normal(1, 1) += 1.0;
      normal(0, 2) -= y;
      normal(1, 2) += x;
      normal(2, 2) += x * x + y * y;
      reach_ = std::fmax(reach_, position_[i].norm());
    }
    normal(2, 0) = normal(0, 2);
    normal(2, 1) = normal(1, 2);
    normal_inverse_ = normal.inverse();
  }

  const RockerBogieGeometry& geometry() const { return geometry_; }
  /// False when the geometry cannot describe a platform (a, b, c or a wheel radius not positive and
  /// finite, or steer_min >= steer_max): the models then report InvalidInput (inverse) or NaN (forward).
  bool valid() const { return valid_; }
  /// Body-frame position (m) of wheel `index` (0-based).
  const Eigen::Vector2d& position(int index) const { return position_[index]; }
  /// 1 / r_i (1/m).
  double inverse_radius(int index) const { return inv_radius_[index]; }
  /// m, the largest distance of a wheel from the reference point.
  double reach() const { return reach_; }
  /// Inverse of sum_i M_i^T M_i (constant: see twist_from_wheels).
  const Eigen::Matrix3d& normal_inverse() const { return normal_inverse_; }

 private:
  RockerBogieGeometry geometry_;
  std::array<Eigen::Vector2d, kWheelCount> position_{};
  std::array<double, kWheelCount> inv_radius_{};
  double reach_ = 0.0;
  Eigen::Matrix3d normal_inverse_ = Eigen::Matrix3d::Identity();
  bool valid_ = false;
};

/// \brief Body twist from the world-frame rate xi_dot = (x_dot, y_dot, theta_dot) and heading theta:
/// R(theta) xi_dot with R(theta) of eq. (9), which maps world components into body components.
inline Eigen::Vector3d body_twist_from_world(const Eigen::Vector3d& xi_dot_world, double theta) {
  double s, c;
  detail::sincos(theta, s, c);
  return {c * xi_dot_world.x() + s * xi_dot_world.y(), -s * xi_dot_world.x() + c * xi_dot_world.y(), xi_dot_world.z()};
}

/// \brief World-frame rate (x_dot, y_dot, theta_dot) from a body twist: R(theta)^T twist (eq. 9 inverted).
inline Eigen::Vector3d world_twist_from_body(const Eigen::Vector3d& twist_body, double theta) {
  double s, c;
  detail::sincos(theta, s, c);
  return {c * twist_body.x() - s * twist_body.y(), s * twist_body.x() + c * twist_body.y(), twist_body.z()};
}

/// \brief Inverse wheel kinematics: steering angles and wheel rates that realise a body twist (eqs. 7, 8).
///
/// Each steerable wheel points along its contact velocity v_i, so eq. (8) (corrected, M1) holds exactly and
/// eq. (7) gives phi_dot_i = |v_i| / r_i. Of the two equivalent settings (gamma, phi_dot) and
/// (gamma +- pi, -phi_dot) the one in [-pi/2, pi/2] is taken (so driving backwards keeps gamma near 0),
/// the other one only if the first is outside [steer_min, steer_max] and it is inside. If neither is, the
/// angle is clamped to the nearest limit, phi_dot_i = u_i . v_i / r_i (the rolling part; the rest would
/// slide) and the status is SteeringSaturated. A wheel whose contact point is at rest (it sits at the
/// instantaneous centre of rotation) gets gamma = 0, phi_dot = 0. A fixed wheel (gamma = 0) rolls with
/// v_i,x / r_i; if v_i,y is not zero (vy != 0 for the middle wheels) the twist needs sliding:
/// FixedWheelSlides. Tolerances are 1e-9 relative to |vx| + |vy| + |omega| reach.
///
/// \param[in] model Geometry and limits.
/// \param[in] twist Body twist (vx m/s, vy m/s, omega rad/s) in the body frame.
/// \return Status, gamma_i (rad), phi_dot_i (rad/s) and the masks of clamped and sliding wheels.
///         Never allocates.
inline WheelCommand wheel_commands_from_twist(const RockerBogieModel& model, const Eigen::Vector3d& twist) {
  WheelCommand out;
  if (!twist.allFinite() || !model.valid()) return out;
  const RockerBogieGeometry& g = model.geometry();
  const double vx = twist.x(), vy = twist.y(), w = twist.z();
  const double tol = 1e-9 * (std::fabs(vx) + std::fabs(vy) + std::fabs(w) * model.reach());
  constexpr double kAngleSlack = 1e-12;  // rad: rounding at a limit is not saturation
  for (int i = 0; i < kWheelCount; ++i) {
    const Eigen::Vector2d& p = model.position(i);
    const double ux = vx - w * p.y(), uy = vy + w * p.x();  // contact velocity v_i
    const double inv_r = model.inverse_radius(i);
    if (!g.steerable[i]) {
      out.steering[i] = 0.0;
      out.rate[i] = ux * inv_r;
      if (std::fabs(uy) > tol) out.sliding_mask |= static_cast<std::uint8_t>(1u << i);
      continue;
    }
    const double speed = std::sqrt(ux * ux + uy * uy);
    if (speed <= tol) {
      out.steering[i] = 0.0;
      out.rate[i] = 0.0;
      continue;
    }
    // atan of the ratio lands directly in [-pi/2, pi/2]; the wheel then rolls backwards when ux < 0
    // (ux = -0 too: uy / -0 flips the angle's sign, copysign the rate's). No branch to mispredict.
    double gamma = std::atan(uy / ux);
    double sign = std::copysign(1.0, ux);
    const auto inside = [&g](double a) { return a >= g.steer_min - kAngleSlack && a <= g.steer_max + kAngleSlack; };
    if (!inside(gamma)) {
      const double other = gamma > 0.0 ? gamma - kPi : gamma + kPi;
      if (inside(other)) {
        gamma = other;
        sign = -sign;
      } else {
        gamma = std::fmin(std::fmax(gamma, g.steer_min), g.steer_max);
        out.steering[i] = gamma;
        out.rate[i] = (std::cos(gamma) * ux + std::sin(gamma) * uy) * inv_r;
        out.saturated_mask |= static_cast<std::uint8_t>(1u << i);
        continue;
      }
    }
    out.steering[i] = std::fmin(std::fmax(gamma, g.steer_min), g.steer_max);
    out.rate[i] = sign * speed * inv_r;
  }
  out.status = out.sliding_mask     ? WheelStatus::FixedWheelSlides
               : out.saturated_mask ? WheelStatus::SteeringSaturated
                                    : WheelStatus::Ok;
  return out;
}

/// \brief wheel_commands_from_twist for the world-frame rate xi_dot = (x_dot, y_dot, theta_dot) (m/s, rad/s)
/// of a rover with heading theta (rad): the twist R(theta) xi_dot of eqs. (7)-(9).
inline WheelCommand wheel_commands_from_world_twist(const RockerBogieModel& model, const Eigen::Vector3d& xi_dot,
                                                    double theta) {
  return wheel_commands_from_twist(model, body_twist_from_world(xi_dot, theta));
}

/// \brief Forward wheel kinematics (odometry, eq. 10 corrected): the body twist that best explains the
/// measured steering angles (rad) and wheel rates (rad/s) of all six wheels, with the slip left over.
///
/// Eq. (10) "inverts" the 6x3 rolling matrix J1 of eq. (7); a 6x3 matrix has no inverse (M3). Worse, its
/// least-squares solution alone is not enough: when all wheels are parallel (straight driving, every
/// gamma_i = 0) J1's vy column is zero, rank 2, and vy cannot be observed from wheel rates at all. The
/// sliding rows of eq. (8) (corrected, M1) with their right-hand side 0 fix that. Stacking both rows of
/// every wheel gives the 12x3 system [u_i^T M_i; n_i^T M_i] xi = [r_i phi_dot_i; 0], whose normal matrix
/// sum_i M_i^T (u_i u_i^T + n_i n_i^T) M_i = sum_i M_i^T M_i does not depend on the steering angles: it is
/// inverted once in the model. So
///   xi = (sum_i M_i^T M_i)^-1 sum_i M_i^T (r_i phi_dot_i u_i),
/// the rigid planar motion closest (least squares) to the contact velocities the wheels claim; this is
/// exactly the Moore-Penrose pseudo-inverse of the stacked 12x3 matrix applied to the measurements.
///
/// \param[in] model Geometry.
/// \param[in] steering gamma_i (rad), Table 2 order; the fixed wheels' entries are used as given (normally 0).
/// \param[in] rate phi_dot_i (rad/s).
/// \return Body twist (vx, vy, omega), the per-wheel slip (m/s) and its RMS. Never allocates.
inline WheelOdometry twist_from_wheels(const RockerBogieModel& model, const std::array<double, kWheelCount>& steering,
                                       const std::array<double, kWheelCount>& rate) {
  if (!model.valid()) {
    WheelOdometry bad;
    bad.twist.setConstant(std::numeric_limits<double>::quiet_NaN());
    for (auto& s : bad.slip) s.setConstant(std::numeric_limits<double>::quiet_NaN());  // Eigen leaves them unset
    bad.slip_rms = std::numeric_limits<double>::quiet_NaN();
    return bad;
  }
  const RockerBogieGeometry& g = model.geometry();
  std::array<Eigen::Vector2d, kWheelCount> dir;
  std::array<Eigen::Vector2d, kWheelCount> claimed;
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (int i = 0; i < kWheelCount; ++i) {
    double s, c;
    detail::sincos(steering[i], s, c);
    dir[i] = {c, s};
    claimed[i] = (g.wheel_radius[i] * rate[i]) * dir[i];
    const Eigen::Vector2d& p = model.position(i);
    rhs.x() += claimed[i].x();
    rhs.y() += claimed[i].y();
    rhs.z() += p.x() * claimed[i].y() - p.y() * claimed[i].x();  // M_i^T v: third row (-y, x)
  }
  WheelOdometry out;
  out.twist = model.normal_inverse() * rhs;
  const double vx = out.twist.x(), vy = out.twist.y(), w = out.twist.z();
  double sum = 0.0;
  for (int i = 0; i < kWheelCount; ++i) {
    const Eigen::Vector2d& p = model.position(i);
    const Eigen::Vector2d e(vx - w * p.y() - claimed[i].x(), vy + w * p.x() - claimed[i].y());
    out.slip[i] = {dir[i].x() * e.x() + dir[i].y() * e.y(), -dir[i].y() * e.x() + dir[i].x() * e.y()};
    sum += e.squaredNorm();
  }
  out.slip_rms = std::sqrt(sum / kWheelCount);
  return out;
}

/// \brief Forward model for the commands of an inverse call (same arrays).
inline WheelOdometry twist_from_wheels(const RockerBogieModel& model, const WheelCommand& command) {
  return twist_from_wheels(model, command.steering, command.rate);
}

}  // namespace mobmanip
