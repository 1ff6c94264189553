#pragma once
/// \file
/// \brief Instantaneous centre of rotation (ICR) to reach a goal on one arc (paper eqs. 11-12, corrected),
/// and the Ackermann steering that drives it.
///
/// Convention: pose (x1, y1, theta) of the body reference point in the world frame (m, rad; theta from world
/// x to the heading, counter-clockwise); goal (x2, y2) in the world frame. The arc leaves the pose along
/// the heading, so it is tangent to the heading at (x1, y1) and its centre lies on the heading's
/// perpendicular (M4; eq. 11's third equation puts it on the heading line itself):
///   (h, k) = (x1, y1) + R (-sin theta, cos theta),
/// with the signed radius R > 0 for a left turn (centre on the left), R < 0 for a right turn. With the goal
/// in body axes (dx forward, dy left), |goal - centre| = |R| gives dx^2 + (dy - R)^2 = R^2, so
///   kappa = 1 / R = 2 dy / (dx^2 + dy^2),    turn angle psi = 2 atan2(dy, dx),    arc s = psi / kappa.
/// Curvature kappa is finite everywhere (0 on the heading line): the steering uses kappa, not R.

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "mobmanip/detail/sincos.hpp"
#include "mobmanip/rocker_bogie.hpp"

namespace mobmanip {

/// How an ICR solve ended.
enum class IcrStatus {
  Arc,           ///< goal ahead (dx > 0) off the heading line: turn |psi| < pi
  Straight,      ///< goal ahead on the heading line: infinite radius, zero curvature, zero steering
  GoalBehind,    ///< goal beside or behind (dx <= 0): the forward arc turns |psi| >= pi (still valid)
  BehindOnLine,  ///< goal behind on the heading line: no forward arc; reverse straight (reverse_arc_length)
  AtGoal,        ///< goal within the tolerance of the current position: nothing to do
  InvalidInput,  ///< NaN / inf in the pose or goal, or a negative tolerance
};

/// Human-readable name of an ICR status.
inline const char* to_string(IcrStatus s) {
  switch (s) {
    case IcrStatus::Arc: return "arc";
    case IcrStatus::Straight: return "straight";
    case IcrStatus::GoalBehind: return "goal_behind";
    case IcrStatus::BehindOnLine: return "behind_on_line";
    case IcrStatus::AtGoal: return "at_goal";
    case IcrStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

/// \brief The circle through pose and goal, tangent to the heading.
struct IcrSolution {
  IcrStatus status = IcrStatus::InvalidInput;
  /// m, world-frame centre (h, k); NaN when there is no finite centre (Straight, BehindOnLine, AtGoal).
  Eigen::Vector2d centre = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double radius = std::numeric_limits<double>::infinity();  ///< m, signed (> 0 left); +inf when straight
  double curvature = 0.0;                                   ///< 1/m, signed, 1 / radius (0 when straight)
  double turn_angle = 0.0;  ///< rad, heading change driving forward from pose to goal, in (-2 pi, 2 pi)
  double arc_length = 0.0;  ///< m, >= 0, path length driving forward; +inf for BehindOnLine
  /// m, >= 0, path length driving backwards along the same circle (2 pi |R| - arc_length; |dx| on the line).
  double reverse_arc_length = std::numeric_limits<double>::infinity();
  bool ok() const {
    return status == IcrStatus::Arc || status == IcrStatus::Straight || status == IcrStatus::GoalBehind;
  }
};

/// Options of solve_icr.
struct IcrOptions {
  double goal_tolerance = 1e-9;       ///< m: closer goals are AtGoal
  double straight_tolerance = 1e-12;  ///< |dy| / distance below which the goal counts as on the heading line
};

/// \brief Solves eq. (11) corrected (M4): the circle through the pose and the goal tangent to the heading.
///
/// \param[in] pose (x1, y1, theta): world position (m) and heading (rad) of the reference point.
/// \param[in] goal (x2, y2): world position (m).
/// \param[in] options Tolerances.
/// \return Status, centre (h, k), signed radius and curvature, turn angle and arc lengths. Never allocates.
inline IcrSolution solve_icr(const Eigen::Vector3d& pose, const Eigen::Vector2d& goal, const IcrOptions& options = {}) {
  IcrSolution out;
  if (!pose.allFinite() || !goal.allFinite() || !(options.goal_tolerance >= 0.0) ||
      !(options.straight_tolerance >= 0.0))
    return out;
  double s, c;
  detail::sincos(pose.z(), s, c);
  const double ex = goal.x() - pose.x(), ey = goal.y() - pose.y();
  const double dx = c * ex + s * ey;   // forward
  const double dy = -s * ex + c * ey;  // left
  const double d2 = dx * dx + dy * dy;
  const double dist = std::sqrt(d2);
  if (dist <= options.goal_tolerance) {
    out.status = IcrStatus::AtGoal;
    out.arc_length = 0.0;
    out.reverse_arc_length = 0.0;
    return out;
  }
  if (std::fabs(dy) <= options.straight_tolerance * dist) {
    out.radius = std::numeric_limits<double>::infinity();
    out.curvature = 0.0;
    out.turn_angle = 0.0;
    if (dx > 0.0) {
      out.status = IcrStatus::Straight;
      out.arc_length = dx;
    } else {
      out.status = IcrStatus::BehindOnLine;
      out.arc_length = std::numeric_limits<double>::infinity();
      out.reverse_arc_length = -dx;
    }
    return out;
  }
  out.status = dx > 0.0 ? IcrStatus::Arc : IcrStatus::GoalBehind;
  out.curvature = 2.0 * dy / d2;
  out.radius = d2 / (2.0 * dy);
  out.centre = {pose.x() - out.radius * s, pose.y() + out.radius * c};
  const double chord = std::atan2(dy, dx);  // tangent-chord angle: half the turn
  out.turn_angle = 2.0 * chord;
  out.arc_length = out.turn_angle * out.radius;  // psi and R share their sign
  out.reverse_arc_length = 2.0 * kPi * std::fabs(out.radius) - out.arc_length;
  return out;
}

/// \brief Body twist (vx, 0, vx kappa) of the reference point moving at `speed` (m/s, > 0 forward) on a path
/// of curvature `curvature` (1/m, > 0 left). The ICR is then at (0, 1/kappa) in the body frame.
inline Eigen::Vector3d twist_from_curvature(double curvature, double speed) {
  return {speed, 0.0, speed * curvature};
}

/// \brief Ackermann steering and wheel rates for driving a path of curvature `curvature` at `speed`.
///
/// Every wheel's rolling direction is perpendicular to its own line to the ICR (0, R) (body frame), so
/// tan gamma_i = x_i / (R - y_i): the inner and outer wheels differ, the front and rear ones have opposite
/// signs, and |phi_dot_i| = |omega| |p_i - ICR| / r_i. Eq. (12) is the special case of a virtual wheel on
/// the centre line (y_i = 0): gamma = atan(a / R) at the front and -atan(c / R) at the rear (M5). The
/// angles come from the wheel inverse model (wheel_commands_from_twist of the twist (v, 0, v kappa)), so
/// the two can never disagree; saturation at a steering limit is reported there (SteeringSaturated).
///
/// \param[in] model Geometry and limits.
/// \param[in] curvature 1/m, signed (solve_icr's curvature; 0 = straight ahead).
/// \param[in] speed m/s of the reference point along the heading (negative drives backwards on the arc).
inline WheelCommand icr_steering(const RockerBogieModel& model, double curvature, double speed) {
  return wheel_commands_from_twist(model, twist_from_curvature(curvature, speed));
}

/// \brief icr_steering for a solved ICR (uses its curvature). Not-ok solutions (AtGoal, BehindOnLine,
/// InvalidInput) give InvalidInput: there is no forward arc to steer.
inline WheelCommand icr_steering(const RockerBogieModel& model, const IcrSolution& icr, double speed) {
  if (!icr.ok()) return WheelCommand{};
  return icr_steering(model, icr.curvature, speed);
}

/// \brief Point turn (spin in place about the reference point) at yaw rate `omega` (rad/s, > 0 left).
///
/// The ICR is the reference point, so each steerable wheel is set perpendicular to its position:
/// |gamma| = atan(a / (b/2)) at the front, atan(c / (b/2)) at the rear, with the flip of
/// wheel_commands_from_twist keeping them within [-pi/2, pi/2]; the middle wheels roll at -/+ omega b / (2 r).
inline WheelCommand point_turn(const RockerBogieModel& model, double omega) {
  return wheel_commands_from_twist(model, Eigen::Vector3d(0.0, 0.0, omega));
}

}  // namespace mobmanip
