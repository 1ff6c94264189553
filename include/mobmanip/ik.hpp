#pragma once
/// \file
/// \brief Iterative inverse kinematics: Newton-Raphson with the Jacobian pseudo-inverse, and damped least
/// squares (Levenberg-Marquardt) with joint limits, step limits and random restarts.
///
/// This replaces the paper's eq. (13). As printed, eq. (13) divides the error vector f (eq. 14, 3x1) by a
/// "second derivative" f''; that is the scalar Newton step for a root of f' (an optimum), not a step for
/// the root of a vector function of four unknowns, and f'' of a 3-vector in 4 variables is a 3x4x4
/// tensor that cannot divide anything. The multivariate Newton step for f(q) = p(q) - p_d = 0 is
///   q_{i+1} = q_i - J(q_i)^+ f(q_i),  J = dp/dq (3x4),
/// with ^+ the Moore-Penrose pseudo-inverse (minimum-norm step for the redundant arm). See
/// docs/kinematics.md, correction K3.
///
/// The solvers work on any kinematic model with this interface (DhChain<N>, PaperArm):
///   static constexpr int kDof; JointVector; Jacobian (6 x kDof);
///   void pose_and_jacobian(const JointVector&, Frame&, Jacobian&) const;
///   JointVector lower_limits() const, upper_limits() const;
///   double reach_bound() const; Eigen::Vector3d reach_centre() const (the tool is never farther than
///   reach_bound() from reach_centre()).
/// Poses and Jacobians are in the model's reference frame; units m and rad.

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "mobmanip/detail/cholesky.hpp"
#include "mobmanip/detail/random.hpp"
#include "mobmanip/detail/rotation_check.hpp"
#include "mobmanip/dh.hpp"
#include "mobmanip/rotation.hpp"

namespace mobmanip {

/// What the solver was asked to match.
enum class IkTask {
  Position,      ///< 3D: tool position (the paper's eq. 14)
  PositionAxis,  ///< 5D: tool position and the direction of the tool z axis
  Pose,          ///< 6D: tool position and orientation
};

/// Which iteration.
enum class IkMethod {
  NewtonRaphson,       ///< q -= J^+ e (SVD pseudo-inverse), joint limits by clamping, no damping
  LevenbergMarquardt,  ///< adaptive damped least squares, clamped to limits, with a step limit
};

/// How an IK call ended.
enum class IkStatus {
  Converged,      ///< error below tolerance (q is within the limits when they are enforced)
  MaxIterations,  ///< an attempt spent its iteration budget and no attempt converged; q is the best found
  Timeout,        ///< time budget spent; q is the best found
  Unreachable,    ///< the target is provably outside the workspace (beyond the reach bound)
  Stalled,        ///< every attempt ended early in a local minimum (or stopped converging): most likely unreachable
  InvalidInput,   ///< NaN / inf in the target, seed or options, a non-rotation target, or no weighted row
};

/// Human-readable name of a status.
inline const char* to_string(IkStatus s) {
  switch (s) {
    case IkStatus::Converged: return "converged";
    case IkStatus::MaxIterations: return "max_iterations";
    case IkStatus::Timeout: return "timeout";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::Stalled: return "stalled";
    case IkStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

/// Options of the iterative solvers. Defaults suit the reference arm.
struct IkOptions {
  IkTask task = IkTask::Pose;
  IkMethod method = IkMethod::LevenbergMarquardt;
  double tolerance = 1e-6;  ///< m for position, rad for orientation; each active part must be below
  int max_iterations = 30;  ///< per attempt; an attempt also ends early when progress stalls (the first from the seed,
                            ///< then random restarts)
  int max_attempts = 200;   ///< 1 = no restarts
  int restart_candidates = 8;    ///< random configurations screened (by cost) for each restart
  double initial_damping = 1.0;  ///< LM lambda at the start of an attempt, relative to diag(J^T W J)
  double time_budget_s = 0.0;    ///< wall-clock budget of the call; 0 = none
  double max_step = 1.0;         ///< rad (or m): the largest change of one joint per iteration
  bool enforce_limits = true;    ///< clamp every iterate to the joint limits
  /// Task weights: rows x y z (position) then rx ry rz (orientation); rows a task does not use are ignored.
  Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
  std::uint64_t seed = 0x5eed;  ///< restarts are drawn from this; same seed, same answer
};

/// Outcome of an IK call for a model of N joints.
template <int N>
struct IkResult {
  IkStatus status = IkStatus::InvalidInput;
  Eigen::Matrix<double, N, 1> q = Eigen::Matrix<double, N, 1>::Zero();  ///< best joint values found
  int iterations = 0;                                                   ///< total over all attempts
  int attempts = 0;                                                     ///< 1 + restarts used
  double position_error = 0.0;     ///< m, |p_target - p(q)| over the weighted (active) rows
  double orientation_error = 0.0;  ///< rad, rotation (or direction) error over the active rows; 0 for Position
  bool ok() const { return status == IkStatus::Converged; }
};

namespace detail {

/// True when Model has `void position_and_jacobian(const JointVector&, Eigen::Vector3d&,
/// Eigen::Matrix<double, 3, kDof>&) const`: a cheaper evaluation for the position task.
template <class Model, class = void>
struct has_position_and_jacobian : std::false_type {};
template <class Model>
struct has_position_and_jacobian<
    Model, std::void_t<decltype(std::declval<const Model&>().position_and_jacobian(
               std::declval<const Eigen::Matrix<double, Model::kDof, 1>&>(), std::declval<Eigen::Vector3d&>(),
               std::declval<Eigen::Matrix<double, 3, Model::kDof>&>()))>> : std::true_type {};

/// Task error e (6) and its Jacobian rows Jt (6 x N) for one task; inactive rows are zero.
template <int N>
inline void task_error(IkTask task, const Frame& target, const Frame& pose, const Eigen::Matrix<double, 6, N>& J,
                       Eigen::Matrix<double, 6, 1>& e, Eigen::Matrix<double, 6, N>& Jt) {
  e.template head<3>() = target.translation - pose.translation;
  Jt.template topRows<3>() = J.template topRows<3>();
  switch (task) {
    case IkTask::Position:
      e.template tail<3>().setZero();
      Jt.template bottomRows<3>().setZero();
      break;
    case IkTask::PositionAxis: {
      const Eigen::Vector3d a = pose.rotation.col(2);
      e.template tail<3>() = direction_error(a, target.rotation.col(2));
      // a rotation w moves the axis by w x a: only the part of w normal to a counts
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
      Jt.template bottomRows<3>() = P * J.template bottomRows<3>();
      break;
    }
    case IkTask::Pose:
      e.template tail<3>() = rotation_log(target.rotation * pose.rotation.transpose());
      Jt.template bottomRows<3>() = J.template bottomRows<3>();
      break;
  }
}

inline bool all_finite(const Frame& f) {
  return f.rotation.allFinite() && f.translation.allFinite();
}

}  // namespace detail

/// \brief Solves the IK of `model` for `target` from the seed `q0`.
///
/// \param[in] model Any kinematic model (see the file comment), e.g. DhChain<5> or PaperArm.
/// \param[in] target Desired tool frame in the model's reference frame; for IkTask::Position only its
///                   translation is used, for IkTask::PositionAxis its translation and rotation.col(2).
/// \param[in] q0 Seed (rad or m), dim kDof; clamped into the limits when limits are enforced.
/// \param[in] options Task, method, tolerance, budgets, weights and seed.
/// \return Status, best q, iterations, attempts and final errors. Never throws, never allocates.
template <class Model>
IkResult<Model::kDof> solve_ik(const Model& model, const Frame& target, const Eigen::Matrix<double, Model::kDof, 1>& q0,
                               const IkOptions& options = {}) {
  constexpr int N = Model::kDof;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat6N = Eigen::Matrix<double, 6, N>;
  using MatNN = Eigen::Matrix<double, N, N>;
  using Clock = std::chrono::steady_clock;

  IkResult<N> result;
  result.q = q0;
  const bool opts_ok = std::isfinite(options.tolerance) && options.tolerance > 0.0 && options.max_iterations > 0 &&
                       options.max_attempts > 0 && std::isfinite(options.max_step) && options.max_step > 0.0 &&
                       options.weights.allFinite() && (options.weights.array() >= 0.0).all() &&
                       std::isfinite(options.time_budget_s) && options.time_budget_s >= 0.0 &&
                       std::isfinite(options.initial_damping) && options.initial_damping > 0.0;
  if (!opts_ok || !q0.allFinite() || !target.translation.allFinite() ||
      (options.task != IkTask::Position && !target.rotation.allFinite())) {
    result.status = IkStatus::InvalidInput;
    return result;
  }

  if (options.task != IkTask::Position && !detail::is_rotation(target.rotation)) {
    result.status = IkStatus::InvalidInput;  // not a rotation matrix
    return result;
  }
  const Vec lo = model.lower_limits(), hi = model.upper_limits();
  auto clamp = [&](Vec& q) {
    if (options.enforce_limits) q = q.cwiseMax(lo).cwiseMin(hi);
  };

  // weights per row; orientation rows off for the position task
  Eigen::Matrix<double, 6, 1> w = options.weights;
  if (options.task == IkTask::Position) w.template tail<3>().setZero();
  const bool use_position = (w.template head<3>().array() > 0.0).any();
  const bool use_orientation = (w.template tail<3>().array() > 0.0).any();
  // rows with weight 0 are free: they count neither in the cost nor in convergence
  const Eigen::Matrix<double, 6, 1> active = (w.array() > 0.0).template cast<double>();
  if (!use_position && !use_orientation) {
    result.status = IkStatus::InvalidInput;  // nothing to solve for
    return result;
  }

  // the workspace bound: the tool is never farther than reach_bound() from reach_centre()
  const bool full_position = (w.template head<3>().array() > 0.0).all();
  if (full_position && (target.translation - model.reach_centre()).norm() > model.reach_bound() * (1.0 + 1e-9)) {
    result.status = IkStatus::Unreachable;
    clamp(result.q);
    Frame pose;
    typename Model::Jacobian J;
    model.pose_and_jacobian(result.q, pose, J);
    result.position_error = (target.translation - pose.translation).norm();
    return result;
  }

  // the current iterate's evaluation, and a candidate's (swapped in when a step is accepted)
  struct Eval {
    Frame pose;
    Mat6N J, Jt;
    Eigen::Matrix<double, 6, 1> e;
    double cost;
  };
  Eval buffers[2];
  Eval* cur = &buffers[0];
  Eval* cand = &buffers[1];
  auto evaluate = [&](const Vec& qq, Eval& ev) {
    if constexpr (detail::has_position_and_jacobian<Model>::value) {
      if (options.task == IkTask::Position) {  // orientation rows unused: skip the orientation work
        Eigen::Matrix<double, 3, N> Jp;
        model.position_and_jacobian(qq, ev.pose.translation, Jp);
        ev.e.template head<3>() = target.translation - ev.pose.translation;
        ev.e.template tail<3>().setZero();
        ev.Jt.template topRows<3>() = Jp;
        ev.Jt.template bottomRows<3>().setZero();
        ev.cost = ev.e.dot(w.asDiagonal() * ev.e);
        return;
      }
    }
    model.pose_and_jacobian(qq, ev.pose, ev.J);
    detail::task_error<N>(options.task, target, ev.pose, ev.J, ev.e, ev.Jt);
    ev.cost = ev.e.dot(w.asDiagonal() * ev.e);
  };
  auto converged = [&]() {
    const Eigen::Matrix<double, 6, 1>& e = cur->e;
    const bool pos_ok =
        !use_position || e.template head<3>().cwiseProduct(active.template head<3>()).norm() <= options.tolerance;
    const bool rot_ok =
        !use_orientation || e.template tail<3>().cwiseProduct(active.template tail<3>()).norm() <= options.tolerance;
    return pos_ok && rot_ok;
  };
  auto record = [&](const Vec& q) {
    const Eigen::Matrix<double, 6, 1>& e = cur->e;
    result.q = q;
    result.position_error = e.template head<3>().cwiseProduct(active.template head<3>()).norm();
    result.orientation_error = e.template tail<3>().cwiseProduct(active.template tail<3>()).norm();
  };
  auto limit_step = [&](Vec& dq) {
    const double m = dq.cwiseAbs().maxCoeff();
    if (m > options.max_step) dq *= options.max_step / m;
  };

  detail::SplitMix64 rng(options.seed);
  const auto start = Clock::now();
  double best_cost = std::numeric_limits<double>::infinity();
  bool all_stalled = true;
  Vec q = q0;
  clamp(q);

  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    if (attempt > 0) {
      if (options.time_budget_s > 0.0 &&
          std::chrono::duration<double>(Clock::now() - start).count() > options.time_budget_s) {
        result.status = IkStatus::Timeout;
        return result;
      }
      // restart from the best of a few random configurations (one FK each: cheap next to an attempt)
      double best_sample = std::numeric_limits<double>::infinity();
      for (int c = 0; c < std::max(1, options.restart_candidates); ++c) {
        Vec qs;
        for (int i = 0; i < N; ++i) {
          const double l = std::isfinite(lo[i]) ? lo[i] : -kPi, h = std::isfinite(hi[i]) ? hi[i] : kPi;
          qs[i] = rng.uniform(l, h);
        }
        evaluate(qs, *cand);
        if (cand->cost < best_sample) {
          best_sample = cand->cost;
          q = qs;
        }
      }
    }
    result.attempts = attempt + 1;
    evaluate(q, *cur);
    double lambda = options.initial_damping;
    bool stalled = false;
    double cost_history[4] = {0, 0, 0, 0};  // cost at it - 4 .. it - 1 (ring)
    for (int it = 0;; ++it) {
      // an attempt that no longer converges fast is abandoned for a restart: less than a 25%
      // cost decrease over the last three iterations
      if (it >= 6 && cur->cost > 0.75 * cost_history[(it - 3) & 3]) {
        stalled = true;
        break;
      }
      cost_history[it & 3] = cur->cost;
      if (cur->cost < best_cost) {
        best_cost = cur->cost;
        record(q);
      }
      if (converged()) {
        record(q);
        result.status = IkStatus::Converged;
        return result;
      }
      if (it == options.max_iterations) break;
      ++result.iterations;
      const Mat6N WJ = w.asDiagonal() * cur->Jt;
      Vec dq;
      if (options.method == IkMethod::NewtonRaphson) {
        // q += J^+ e on the weighted rows: the minimum-norm least-squares step
        const Eigen::Matrix<double, 6, 1> sw = w.cwiseSqrt();
        const Mat6N A = sw.asDiagonal() * cur->Jt;
        Eigen::JacobiSVD<Mat6N> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
        svd.setThreshold(1e-10);
        dq = svd.solve(Eigen::Matrix<double, 6, 1>(sw.asDiagonal() * cur->e));
        limit_step(dq);
        Vec qn = q + dq;
        clamp(qn);
        if ((qn - q).cwiseAbs().maxCoeff() < 1e-15) {
          stalled = true;
          break;
        }
        q = qn;
        evaluate(q, *cur);
        continue;
      }
      // Levenberg-Marquardt: (J^T W J + lambda (diag + eps)) dq = J^T W e, or its dual form for the
      // redundant position task; a step counts only if the cost drops
      const bool dual = options.task == IkTask::Position && N > 3;
      MatNN A;
      Vec g;
      if (!dual) {
        A.noalias() = cur->Jt.transpose() * WJ;
        g.noalias() = WJ.transpose() * cur->e;
      }
      for (;;) {
        if (dual) {
          // redundant position task: the damped least-squares (dual) form on the weighted rows
          // Js = W^1/2 J, es = W^1/2 e: dq = Js^T (Js Js^T + mu I)^-1 es, mu = lambda trace(Js Js^T) / 3,
          // a 3x3 solve giving minimum-norm steps (the same minimiser as the normal equations with mu I)
          const Eigen::Vector3d sw = w.template head<3>().cwiseSqrt();
          const Eigen::Matrix<double, 3, N> Js = sw.asDiagonal() * cur->Jt.template topRows<3>();
          Eigen::Matrix3d M = Js * Js.transpose();
          M.diagonal().array() += lambda * (M.trace() / 3.0 + 1e-12);
          Eigen::Vector3d y;
          const Eigen::Vector3d es = sw.cwiseProduct(cur->e.template head<3>());
          if (!detail::cholesky_solve<3>(M, es, y)) {
            lambda *= 10.0;
            continue;
          }
          dq = Js.transpose() * y;
        } else {
          MatNN H = A;
          H.diagonal().array() += lambda * (A.diagonal().array() + 1e-6);
          if (!detail::cholesky_solve<N>(H, g, dq)) {
            lambda *= 10.0;
            continue;
          }
        }
        limit_step(dq);
        Vec qn = q + dq;
        clamp(qn);
        if ((qn - q).cwiseAbs().maxCoeff() < 1e-14 || lambda > 1e8) {
          stalled = true;
          break;
        }
        evaluate(qn, *cand);
        if (cand->cost < cur->cost) {
          q = qn;
          std::swap(cur, cand);
          // no damping floor above rounding: near a singular solution the smallest singular value of J
          // shrinks with the error, and any fixed damping would end up dominating it (linear convergence
          // that the stall test then abandons), so lambda may fall to pure Gauss-Newton
          lambda = std::max(lambda * 0.2, std::numeric_limits<double>::epsilon());
          break;
        }
        lambda *= 10.0;
      }
      if (stalled) break;
    }
    all_stalled = all_stalled && stalled;
  }
  // give back the best iterate: re-evaluate its errors
  evaluate(result.q, *cur);
  record(result.q);
  result.status = all_stalled ? IkStatus::Stalled : IkStatus::MaxIterations;
  return result;
}

/// Convenience: a target frame from a position only (for IkTask::Position).
inline Frame position_target(const Eigen::Vector3d& p) {
  Frame f;
  f.translation = p;
  return f;
}

/// Convenience: a target frame from a position and a tool-axis direction (for IkTask::PositionAxis).
inline Frame position_axis_target(const Eigen::Vector3d& p, const Eigen::Vector3d& axis) {
  Frame f;
  f.translation = p;
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  f.rotation.col(0) = x;
  f.rotation.col(1) = z.cross(x);
  f.rotation.col(2) = z;
  return f;
}

}  // namespace mobmanip
