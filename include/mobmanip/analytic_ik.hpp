#pragma once
/// \file
/// \brief Closed-form IK of the paper's arm family: base yaw, three parallel pitch joints, wrist roll.
///
/// Derivation (docs/kinematics.md, section "Closed-form IK"): with the arm plane at azimuth q1 and plane
/// coordinates (r radial, h height above the shoulder), the tool axis makes the plane angle
/// psi = q2 + q3 + q4 + pi/2 and
///   (r, h) = W + l4 e(psi - pi/2) + l5 e(psi),   W = l2 e(q2) + l3 e(q2 + q3)   (the wrist point).
/// Given the target position and psi, W follows; the two-link (l2, l3) triangle gives the elbow
/// q3 = +-acos(D), D = (|W|^2 - l2^2 - l3^2) / (2 l2 l3), then q2 and q4 = psi - pi/2 - q2 - q3.
/// The arm plane can face the target (q1 = atan2(y, x)) or turn its back to it (q1 + pi, r < 0):
/// up to four solutions (shoulder front/back x elbow up/down), each checked against the joint limits.

#include <algorithm>
#include <array>
#include <cmath>

#include "mobmanip/angles.hpp"
#include "mobmanip/detail/atan2.hpp"
#include "mobmanip/detail/rotation_check.hpp"
#include "mobmanip/paper_arm.hpp"

namespace mobmanip {

/// How a closed-form IK call ended.
enum class AnalyticIkStatus {
  Ok,            ///< at least one solution within the joint limits
  OutOfLimits,   ///< the target is reachable by the geometry, but no solution is within the limits
  Unreachable,   ///< no branch reaches the target (too far, too close, or an inconsistent pose)
  InvalidInput,  ///< NaN or inf in an input, a negative tolerance, or a target rotation that is not a rotation
};

/// Human-readable name of a status.
inline const char* to_string(AnalyticIkStatus s) {
  switch (s) {
    case AnalyticIkStatus::Ok: return "ok";
    case AnalyticIkStatus::OutOfLimits: return "out_of_limits";
    case AnalyticIkStatus::Unreachable: return "unreachable";
    case AnalyticIkStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

/// Which of the four solution branches a solution is on.
struct AnalyticIkBranch {
  bool shoulder_back = false;  ///< q1 = azimuth of the target + pi (the arm reaches over its back)
  bool elbow_up = false;       ///< q3 < 0 (for the front shoulder, the elbow above the shoulder-wrist line)
  /// solve_position_pitch only: the requested roll does not fit the q5 limits on this shoulder, so q5 is
  /// the other roll of the same tool axis (+ pi): the tool frame is the requested one turned half a turn
  /// about the tool axis. Always false from solve_pose.
  bool roll_flipped = false;
};

/// All closed-form solutions within the joint limits (at most 4), and a status. Each joint angle is given
/// by one representative of its 2 pi class (limit ranges wider than 2 pi admit more, not enumerated).
struct AnalyticIkSolutions {
  AnalyticIkStatus status = AnalyticIkStatus::InvalidInput;
  int count = 0;                             ///< solutions within limits, stored first in `q`
  std::array<PaperArm::JointVector, 4> q{};  ///< rad
  std::array<AnalyticIkBranch, 4> branch{};
  int geometric_count = 0;  ///< solutions ignoring the limits
  bool ok() const { return status == AnalyticIkStatus::Ok; }
};

namespace detail {

using mobmanip::wrap_angle;  // angles.hpp

/// Brings x into [lo, hi] by a multiple of 2 pi when that is possible; returns false otherwise.
inline bool fit_in_limits(double& x, double lo, double hi) {
  x = wrap_angle(x);
  if (x >= lo && x <= hi) return true;
  if (x + 2.0 * kPi >= lo && x + 2.0 * kPi <= hi) {
    x += 2.0 * kPi;
    return true;
  }
  if (x - 2.0 * kPi >= lo && x - 2.0 * kPi <= hi) {
    x -= 2.0 * kPi;
    return true;
  }
  return false;
}

/// Below this, relative to the arm's reach (for a position) or to 1 (for a unit direction), a horizontal
/// component is taken for zero: the point is on the base axis, the direction vertical.
inline constexpr double kOnAxis = 1e-12;

/// \brief One shoulder's planar problem (its q1 and q5 fixed), solved up to the elbow and shoulder angles,
/// which are left to one batched atan2 over both shoulders (solve_shoulders()).
struct ArmPlaneCase {
  double q1 = 0.0, q5 = 0.0, psi = 0.0;
  bool back = false, flipped = false;
  int n_elbow = 0;            ///< solutions to add: 0 (none within reach or limits), 1 (stretched or folded) or 2
  double wr = 0.0, wh = 1.0;  ///< the wrist point in the plane (m)
  double c3 = 1.0, s3 = 0.0;  ///< cos q3 and |sin q3|
};

/// \brief Sets up the planar part for one q1: the wrist point, the elbow cosine and whether q1 and q5 can
/// be within their limits; counts the geometric solutions in `out`.
/// \param[in] r, h Target in the arm plane (m): radial from the base axis along (cos q1, sin q1), height
///            above the shoulder. \param[in] psi, s_psi, c_psi The tool axis' plane angle and its sine and cosine.
/// \param[in] roll_mod_pi When q5 cannot be within its limits, q5 + pi may be used instead (the same tool
///            axis, the frame turned half a turn about it); such solutions are marked roll_flipped.
inline ArmPlaneCase prepare_arm_plane(const PaperArm& arm, double q1, double r, double h, double psi, double s_psi,
                                      double c_psi, double q5, bool back, bool roll_mod_pi, AnalyticIkSolutions& out) {
  const PaperArmParameters& p = arm.parameters();
  ArmPlaneCase pc;
  pc.back = back;
  pc.psi = psi;
  // phi = q2 + q3 + q4 = psi - pi/2: sin phi = -cos psi, cos phi = sin psi
  const double sp = -c_psi, cp = s_psi;
  // wrist point: subtract the fixed l4 / l5 offsets of the last link
  const double wr = r - p.l4 * cp + p.l5 * sp;
  const double wh = h - p.l4 * sp - p.l5 * cp;
  // the reciprocal depends on the arm only, so its division runs while the wrist point is computed
  const double inv_2l2l3 = 1.0 / (2.0 * p.l2 * p.l3);
  const double D = (wr * wr + wh * wh - p.l2 * p.l2 - p.l3 * p.l3) * inv_2l2l3;
  if (!(std::fabs(D) <= 1.0 + 1e-12)) return pc;
  const double c3 = std::max(-1.0, std::min(1.0, D));
  const int n_elbow = c3 == 1.0 || c3 == -1.0 ? 1 : 2;  // a stretched or folded arm has one elbow
  out.geometric_count += n_elbow;
  // q1 and q5 are shared by both elbows: when either cannot be within its limits, no solution
  if (!fit_in_limits(q1, p.lower[0], p.upper[0])) return pc;
  if (!fit_in_limits(q5, p.lower[4], p.upper[4])) {
    if (!roll_mod_pi) return pc;
    q5 += kPi;
    if (!fit_in_limits(q5, p.lower[4], p.upper[4])) return pc;
    pc.flipped = true;
  }
  pc.q1 = q1;
  pc.q5 = q5;
  pc.n_elbow = n_elbow;
  pc.wr = wr;
  pc.wh = wh;
  pc.c3 = c3;
  pc.s3 = std::sqrt(std::max(0.0, (1.0 - c3) * (1.0 + c3)));
  return pc;
}

/// \brief The atan2 arguments of a case: q3 = atan2(s3, c3) and, for each elbow (sin q3 = +-s3),
/// q2 = atan2(wh, wr) - atan2(l3 sin q3, l2 + l3 c3), as one atan2 of the difference angle.
inline void arm_plane_angles_arguments(const PaperArm& arm, const ArmPlaneCase& pc, double* y, double* x) {
  const PaperArmParameters& p = arm.parameters();
  const double kx = p.l2 + p.l3 * pc.c3;
  y[0] = pc.s3;
  x[0] = pc.c3;
  for (int e = 0; e < 2; ++e) {
    const double ky = e == 0 ? p.l3 * pc.s3 : -p.l3 * pc.s3;
    y[1 + e] = pc.wh * kx - pc.wr * ky;
    x[1 + e] = pc.wr * kx + pc.wh * ky;
  }
}

/// Adds a case's solutions within the limits to `out`, given its angles q3_abs = |q3| and q2 per elbow.
inline void finish_arm_plane(const PaperArm& arm, const ArmPlaneCase& pc, double q3_abs, const double* q2,
                             AnalyticIkSolutions& out) {
  const PaperArmParameters& p = arm.parameters();
  for (int e = 0; e < pc.n_elbow; ++e) {
    const double q3 = e == 0 ? q3_abs : -q3_abs;
    PaperArm::JointVector q(pc.q1, q2[e], q3, pc.psi - 0.5 * kPi - q2[e] - q3, pc.q5);
    bool in = true;
    for (int i = 1; i < 4; ++i) {
      in = fit_in_limits(q[i], p.lower[static_cast<std::size_t>(i)], p.upper[static_cast<std::size_t>(i)]) && in;
    }
    if (in && out.count < 4) {
      out.q[static_cast<std::size_t>(out.count)] = q;
      out.branch[static_cast<std::size_t>(out.count)] = AnalyticIkBranch{pc.back, q3 < 0.0, pc.flipped};
      ++out.count;
    }
  }
}

/// \brief Both shoulders' planar problems, their six angles in one batched atan2, and their solutions
/// (front shoulder first) added to `out`.
inline void solve_shoulders(const PaperArm& arm, const ArmPlaneCase& front, const ArmPlaneCase& back,
                            AnalyticIkSolutions& out) {
  double y[6], x[6], a[6];
  arm_plane_angles_arguments(arm, front, y, x);
  arm_plane_angles_arguments(arm, back, y + 3, x + 3);
  atan2_n<6>(y, x, a);
  finish_arm_plane(arm, front, a[0], a + 1, out);
  finish_arm_plane(arm, back, a[3], a + 4, out);
}

inline void finish_status(AnalyticIkSolutions& out) {
  out.status = out.count > 0             ? AnalyticIkStatus::Ok
               : out.geometric_count > 0 ? AnalyticIkStatus::OutOfLimits
                                         : AnalyticIkStatus::Unreachable;
}

}  // namespace detail

/// \brief Closed-form IK for a tool position and the pitch of the tool axis (+ the roll joint).
///
/// The task is 5D: the position and the pitch fix the tool point and the direction of the tool axis (in
/// the vertical plane through the base axis and the target); every branch reaching them is returned. The
/// roll about that axis is not part of the task, but q5 must be given a value, and `roll` chooses it:
/// the requested roll is met exactly when q5 can be within its limits, otherwise modulo pi (q5 + pi: the
/// same axis, the tool frame turned half a turn about it, e.g. the same grasp for a two-finger gripper),
/// marked AnalyticIkBranch::roll_flipped. So the back-shoulder branches are not lost to a roll the q5
/// limits cannot give there; for the exact tool frame use solve_pose, or keep only the unflipped solutions.
///
/// \param[in] arm The arm (its l1..l5 and limits).
/// \param[in] position Tool position in the arm base frame (m).
/// \param[in] pitch Elevation of the tool axis z5 above the horizontal (rad), measured in the vertical
///            plane through the base axis and the target, positive upward, 0 = pointing away from the
///            base axis; pi/2 = tool axis up, -pi/2 = down (grasping from above).
/// \param[in] roll The tool's roll about its axis (rad): q5 of the front-shoulder solutions; the back-shoulder
///            ones get roll + pi, so that every solution reaches the same tool frame (each up to the half turn
///            described above).
/// \param[in] azimuth_hint q1 (rad) used when the target lies on the base axis (within 1e-12 of the reach),
///            where q1 is free.
/// \return Every solution within the limits (at most 4) with its branch; status explains an empty set
///         (InvalidInput for a NaN or inf argument).
inline AnalyticIkSolutions solve_position_pitch(const PaperArm& arm, const Eigen::Vector3d& position, double pitch,
                                                double roll = 0.0, double azimuth_hint = 0.0) {
  AnalyticIkSolutions out;
  if (!position.allFinite() || !std::isfinite(pitch) || !std::isfinite(roll) || !std::isfinite(azimuth_hint)) {
    return out;
  }
  const double rho = std::sqrt(position.x() * position.x() + position.y() * position.y());
  const double azimuth =
      rho > detail::kOnAxis * arm.reach_bound() ? std::atan2(position.y(), position.x()) : azimuth_hint;
  const double h = position.z() - arm.parameters().l1;
  // facing the target: r = +rho, plane angle psi = pitch; back to it: r = -rho, psi = pi - pitch
  double sp, cp;
  detail::sincos(pitch, sp, cp);
  const detail::ArmPlaneCase front =
      detail::prepare_arm_plane(arm, azimuth, rho, h, pitch, sp, cp, roll, false, true, out);
  // the back shoulder reverses x4 and y4: the same tool frame needs q5 = roll + pi there
  const detail::ArmPlaneCase back =
      detail::prepare_arm_plane(arm, azimuth + kPi, -rho, h, kPi - pitch, sp, -cp, roll + kPi, true, true, out);
  detail::solve_shoulders(arm, front, back, out);
  detail::finish_status(out);
  return out;
}

/// \brief Closed-form IK for a full tool pose (6D) of the 5-DOF arm.
///
/// A 5-DOF arm reaches only poses whose tool point and tool axis lie in one vertical plane through the
/// base axis; other poses are reported Unreachable (their best approximation is a task for solve_ik with
/// weights). The plane's azimuth is taken from the tool point and the tool axis together, each on its own
/// scale (L = l2 + l3 + l4 + l5 for the point, 1 for the axis), so that a tool point on or near the base
/// axis does not decide it by its rounding; when both are on the axis (within min(tolerance, 1e-12) of
/// those scales), azimuth_hint is used.
///
/// \param[in] tolerance Relative consistency allowed (>= 0): the tool point may be off the arm plane by
///            tolerance * arm.reach_bound() (m), the tool axis by tolerance (rad).
/// \param[in] azimuth_hint q1 (rad) when the plane is free (the tool point on the base axis, the axis vertical).
/// \return Every solution within the limits (at most 4); InvalidInput for a NaN or inf argument, a negative
///         tolerance, or a target rotation that is not one (detail::is_rotation: orthonormal within 1e-6,
///         det > 0).
inline AnalyticIkSolutions solve_pose(const PaperArm& arm, const Frame& target, double tolerance = 1e-9,
                                      double azimuth_hint = 0.0) {
  AnalyticIkSolutions out;
  if (!target.translation.allFinite() || !target.rotation.allFinite() || !std::isfinite(azimuth_hint) ||
      !std::isfinite(tolerance) || !(tolerance >= 0.0) || !detail::is_rotation(target.rotation)) {
    return out;
  }
  const Eigen::Vector3d& p = target.translation;
  const Eigen::Vector3d a = target.rotation.col(2), x5 = target.rotation.col(0);
  // the arm plane's radial direction u = (c1, s1, 0) is parallel to the horizontal part of the tool point
  // and to that of the tool axis (a_xy = -sin(q234) u). The rounding of p is relative to the arm's size L
  // and that of a unit axis relative to 1, so their sum on one scale, p_xy + L a_xy with the axis signed
  // to face the tool point like the front shoulder, is as well conditioned as the better of the two: the
  // point far from the base axis, the axis near it. No branch (which one dominates is a coin toss over
  // random targets), and L = l2 + l3 + l4 + l5 needs no square root on the way to the atan2.
  const PaperArmParameters& prm = arm.parameters();
  const double size = prm.l2 + prm.l3 + prm.l4 + prm.l5;
  const double w = std::copysign(size, p.x() * a.x() + p.y() * a.y());
  const double vx = p.x() + w * a.x(), vy = p.y() + w * a.y();
  const double v2 = vx * vx + vy * vy;
  const double free_below = size * std::min(tolerance, detail::kOnAxis);
  const bool plane_fixed = v2 > free_below * free_below;
  // the radial direction unnormalised, (ux, uy) = |u| (c1, s1): the angles below are atan2 of ratios, so
  // they need no normalisation, and the square roots and divisions run beside them, not before them
  double ux = vx, uy = vy, ulen2 = v2;
  if (!plane_fixed) {
    detail::sincos(azimuth_hint, uy, ux);
    ulen2 = 1.0;
  }
  const double ulen = std::sqrt(ulen2), inv = 1.0 / ulen;
  const double c1 = ux * inv, s1 = uy * inv;
  // front plane: radial u = (c1, s1, 0), normal n = (s1, -c1, 0); the back plane reverses both, which
  // turns psi into pi - psi, x4 and y4 into -x4 and -y4 (so q5 into q5 + pi), r into -r
  const Eigen::Vector3d u(c1, s1, 0.0), n(s1, -c1, 0.0);
  if (std::fabs(p.dot(n)) > tolerance * arm.reach_bound() || std::fabs(a.dot(n)) > tolerance) {  // not in the arm plane
    detail::finish_status(out);
    return out;
  }
  // psi = atan2(a_z, a.u) = atan2(|u| a_z, wa), cos / sin psi, from wa = |u| (a.u) and
  // n2 = |u|^2 (a_z^2 + (a.u)^2)
  const double wa = a.x() * ux + a.y() * uy;
  const double n2 = a.z() * a.z() * ulen2 + wa * wa;
  const double root_n2 = std::sqrt(n2), rn = 1.0 / root_n2;
  const double s_psi = a.z() * ulen * rn, c_psi = wa * rn;
  // q5 = atan2(x5.y4, x5.x4) with x4 = e(phi) in the plane (phi = psi - pi/2) and y4 = -n, both scaled by
  // |u| sqrt(n2) > 0
  const double q5_y = (x5.y() * ux - x5.x() * uy) * root_n2;
  const double q5_x = ulen * (a.z() * (x5.x() * ux + x5.y() * uy) - wa * x5.z());
  // the azimuth, psi and q5 in one batched atan2
  const double ys[3] = {vy, a.z() * ulen, q5_y}, xs[3] = {vx, wa, q5_x};
  double angles[3];
  detail::atan2_n<3>(ys, xs, angles);
  const double azimuth = plane_fixed ? angles[0] : azimuth_hint, psi = angles[1], q5 = angles[2];
  const double r = p.dot(u), h = p.z() - prm.l1;
  const detail::ArmPlaneCase front =
      detail::prepare_arm_plane(arm, azimuth, r, h, psi, s_psi, c_psi, q5, false, false, out);
  const detail::ArmPlaneCase back =
      detail::prepare_arm_plane(arm, azimuth + kPi, -r, h, kPi - psi, s_psi, -c_psi, q5 + kPi, true, false, out);
  detail::solve_shoulders(arm, front, back, out);
  detail::finish_status(out);
  return out;
}

}  // namespace mobmanip
