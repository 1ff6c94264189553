#pragma once
/// \file
/// \brief Iterative IK of the paper's arm seeded from its closed form: fast on average.
///
/// `solve_ik` from an arbitrary seed spends most of its time on the targets whose seed is on the wrong
/// branch (restarts). The paper's arm has a closed form (analytic_ik.hpp), so this solver starts the
/// iterative one from the closed-form solution nearest the caller's seed: for a reachable pose that seed
/// is already a solution, and the iteration only confirms it (and enforces the task, the weights and the
/// tolerance of `options`). When the closed form has nothing to offer, the call is plain `solve_ik` from
/// q0, so the answer is never worse than the general solver's.
///
/// Seeds per task: Pose, `solve_pose`; PositionAxis, `solve_position_pitch` with the pitch of the target
/// axis in the vertical plane through the target (exact when the axis lies in that plane, a close seed
/// otherwise); Position, whose pitch is free, `solve_position_pitch` at the pitch of the seed's own tool
/// axis first (the nearest branch, continuity), then at pitches spread over the circle until one has a
/// solution within the limits.

#include <cmath>

#include "mobmanip/analytic_ik.hpp"
#include "mobmanip/ik.hpp"

namespace mobmanip {

namespace detail {

/// The solution of `s` nearest q (largest joint difference); false when `s` has none.
inline bool nearest_solution(const AnalyticIkSolutions& s, const PaperArm::JointVector& q,
                             PaperArm::JointVector& nearest) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.count; ++i) {
    const PaperArm::JointVector& qi = s.q[static_cast<std::size_t>(i)];
    const double d = (qi - q).cwiseAbs().maxCoeff();
    if (d < best) {
      best = d;
      nearest = qi;
    }
  }
  return s.count > 0;
}

/// Pitch of a tool axis `a` (rad) in the vertical plane through the base axis and the point `p`, as
/// solve_position_pitch measures it (the point's azimuth when it is off the base axis, else `azimuth`).
inline double axis_pitch(const Eigen::Vector3d& p, const Eigen::Vector3d& a, double azimuth) {
  const double rho = std::hypot(p.x(), p.y());
  const double c = rho > 0.0 ? p.x() / rho : std::cos(azimuth), s = rho > 0.0 ? p.y() / rho : std::sin(azimuth);
  return std::atan2(a.z(), a.x() * c + a.y() * s);
}

/// \brief A closed-form seed for `task` near q0; false when the closed form gives none within the limits.
inline bool closed_form_seed(const PaperArm& arm, const Frame& target, const PaperArm::JointVector& q0, IkTask task,
                             PaperArm::JointVector& seed) {
  const Eigen::Vector3d& p = target.translation;
  if (task == IkTask::Pose) return nearest_solution(solve_pose(arm, target, 1e-9, q0[0]), q0, seed);
  if (task == IkTask::PositionAxis) {
    const double pitch = axis_pitch(p, target.rotation.col(2), q0[0]);
    return nearest_solution(solve_position_pitch(arm, p, pitch, q0[4], q0[0]), q0, seed);
  }
  // position: the free pitch, from the seed's own tool axis first, then spread over the circle
  constexpr int kPitches = 9;
  const double first = axis_pitch(p, arm.tool_pose(q0).rotation.col(2), q0[0]);
  for (int k = 0; k < kPitches; ++k) {
    const double pitch = first + kPi * static_cast<double>((k + 1) / 2) / 4.0 * (k % 2 == 0 ? -1.0 : 1.0);
    if (nearest_solution(solve_position_pitch(arm, p, pitch, q0[4], q0[0]), q0, seed)) return true;
  }
  return false;
}

}  // namespace detail

/// \brief Solves the IK of the paper's arm like `solve_ik`, started from the closed-form solution nearest q0.
///
/// \param[in] arm The arm.
/// \param[in] target Desired tool frame (arm base frame; see solve_ik for what each task uses).
/// \param[in] q0 Seed (rad): the closed-form solution nearest it is refined; the fallback starts from it.
/// \param[in] options As for solve_ik (task, tolerance, weights, limits, budgets).
/// \return As solve_ik; `iterations` and `attempts` count the closed-form-seeded run and the fallback.
inline IkResult<5> solve_ik_seeded(const PaperArm& arm, const Frame& target, const PaperArm::JointVector& q0,
                                   const IkOptions& options = {}) {
  PaperArm::JointVector seed;
  const bool usable = q0.allFinite() && target.translation.allFinite() &&
                      (options.task == IkTask::Position || target.rotation.allFinite());
  if (!usable || !detail::closed_form_seed(arm, target, q0, options.task, seed)) {
    return solve_ik(arm, target, q0, options);
  }
  IkOptions one = options;
  one.max_attempts = 1;  // the seed is on the right branch, or the fallback below takes over
  IkResult<5> r = solve_ik(arm, target, seed, one);
  if (r.ok() || r.status == IkStatus::InvalidInput || r.status == IkStatus::Unreachable) return r;
  IkResult<5> fallback = solve_ik(arm, target, q0, options);
  fallback.iterations += r.iterations;
  fallback.attempts += r.attempts;
  return fallback;
}

}  // namespace mobmanip
