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
/// The solvers work on any kinematic model with this interface (DhChain<N>, PaperArm, JointChain):
///   static constexpr int kDof (or Eigen::Dynamic when the joint count is known at run time);
///   JointVector (kDof x 1) and Jacobian (6 x kDof), for a runtime count with inline storage (a maximum
///   size at compile time: no allocation), sized by lower_limits();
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
  /// \brief Abandon an attempt whose cost after 3 iterations is above this fraction of its cost at the start
  /// (0 = never; in [0, 1]): for seeds expected near a solution, whose attempts converge fast or not at all.
  double early_abandon = 0.0;
  bool enforce_limits = true;  ///< clamp every iterate to the joint limits
  /// Task weights: rows x y z (position) then rx ry rz (orientation); rows a task does not use are ignored.
  Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
  std::uint64_t seed = 0x5eed;  ///< restarts are drawn from this; same seed, same answer
};

/// \brief Outcome of an IK call for a model of N joints (N = Eigen::Dynamic: a runtime count of at most MaxN,
/// stored inline).
template <int N, int MaxN = N>
struct IkResult {
  using JointVector = Eigen::Matrix<double, N, 1, 0, MaxN, 1>;
  IkStatus status = IkStatus::InvalidInput;
  JointVector q = JointVector::Zero(N == Eigen::Dynamic ? 0 : N);  ///< best joint values found
  int iterations = 0;                                              ///< total over all attempts
  int attempts = 0;                                                ///< 1 + restarts used
  double position_error = 0.0;     ///< m, |p_target - p(q)| over the weighted (active) rows
  double orientation_error = 0.0;  ///< rad, rotation (or direction) error over the active rows; 0 for Position
  bool ok() const { return status == IkStatus::Converged; }
};

namespace detail {

/// The IkResult of a model: its joint count and, for a runtime count, its maximum.
template <class Model>
using ik_result_t = IkResult<Model::kDof, Model::JointVector::MaxRowsAtCompileTime>;

/// True when Model has `void position_and_jacobian(const JointVector&, Eigen::Vector3d&,
/// Eigen::Matrix<double, 3, kDof>&) const` (3 x kDof with the JointVector's maximum for a runtime count): a
/// cheaper evaluation for the position task.
template <class Model, class = void>
struct has_position_and_jacobian : std::false_type {};
template <class Model>
struct has_position_and_jacobian<
    Model,
    std::void_t<decltype(std::declval<const Model&>().position_and_jacobian(
        std::declval<const typename Model::JointVector&>(), std::declval<Eigen::Vector3d&>(),
        std::declval<Eigen::Matrix<double, 3, Model::kDof, 0, 3, Model::JointVector::MaxRowsAtCompileTime>&>()))>>
    : std::true_type {};

/// Task error e (6) and its Jacobian rows Jt (6 x N, the model's Jacobian type) for one task; inactive rows are zero.
template <class Jacobian>
inline void task_error(IkTask task, const Frame& target, const Frame& pose, const Jacobian& J,
                       Eigen::Matrix<double, 6, 1>& e, Jacobian& Jt) {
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

namespace detail {

/// True when the options are usable: a positive finite tolerance, budgets, step and damping, and finite
/// non-negative weights.
inline bool ik_options_valid(const IkOptions& o) {
  const bool finite = std::isfinite(o.tolerance) && std::isfinite(o.max_step) && std::isfinite(o.time_budget_s) &&
                      std::isfinite(o.initial_damping) && o.weights.allFinite() && std::isfinite(o.early_abandon);
  return finite && o.tolerance > 0.0 && o.max_iterations > 0 && o.max_attempts > 0 && o.max_step > 0.0 &&
         (o.weights.array() >= 0.0).all() && o.time_budget_s >= 0.0 && o.initial_damping > 0.0 &&
         o.early_abandon >= 0.0 && o.early_abandon <= 1.0;
}

/// \brief True when the seed has `dof` entries, the seed and the target are finite and, for a task with
/// orientation, the target's rotation is one.
template <class JointVector>
bool ik_input_valid(const Frame& target, const JointVector& q0, Eigen::Index dof, IkTask task) {
  if (q0.size() != dof || !q0.allFinite() || !target.translation.allFinite()) return false;
  return task == IkTask::Position || (target.rotation.allFinite() && is_rotation(target.rotation));
}

/// \brief The interval [l, h] that restarts draw a joint from: its limits [lo, hi], an infinite limit
/// replaced by -pi (lower) or pi (upper).
inline void restart_range(double lo, double hi, double& l, double& h) {
  l = std::isfinite(lo) ? lo : -kPi;
  h = std::isfinite(hi) ? hi : kPi;
}

/// How one attempt (one descent from one start) ended.
enum class IkAttemptEnd {
  Converged,  ///< the error is below tolerance
  Stalled,    ///< stopped converging (too slow a decrease, or no step that lowers the cost)
  Exhausted,  ///< spent max_iterations
};

/// \brief The steps of solve_ik(): evaluation, restart screening, one attempt, one iteration of each method
/// and the acceptance of a step. Holds the validated options, the row weights and the best iterate so far.
template <class Model>
class IkSolver {
 public:
  static constexpr int N = Model::kDof;  // Eigen::Dynamic for a runtime joint count
  using Vec = typename Model::JointVector;
  using Mat6N = typename Model::Jacobian;
  static constexpr int MaxN = Vec::MaxRowsAtCompileTime;
  using MatNN = Eigen::Matrix<double, N, N, 0, MaxN, MaxN>;
  using Mat3N = Eigen::Matrix<double, 3, N, 0, 3, MaxN>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Result = IkResult<N, MaxN>;
  using Clock = std::chrono::steady_clock;

  /// \param[in] options Already checked by ik_options_valid().
  IkSolver(const Model& model, const Frame& target, const IkOptions& options)
      : model_(model),
        target_(target),
        options_(options),
        lo_(model.lower_limits()),
        hi_(model.upper_limits()),
        n_(static_cast<int>(lo_.size())) {
    for (Eval& ev : buffers_) {  // a runtime-sized model's rows get their columns here (no-ops for a fixed N)
      ev.J.resize(6, n());
      ev.Jt.resize(6, n());
    }
    // rows with weight 0 are free: they count neither in the cost nor in convergence
    w_ = options.weights;
    if (options.task == IkTask::Position) w_.template tail<3>().setZero();
    use_position_ = (w_.template head<3>().array() > 0.0).any();
    use_orientation_ = (w_.template tail<3>().array() > 0.0).any();
    active_ = (w_.array() > 0.0).template cast<double>();
  }

  /// The joint count: N itself when it is known at compile time (constant loop bounds and sizes).
  int n() const { return N == Eigen::Dynamic ? n_ : N; }

  /// False when no row has a positive weight (nothing to solve for).
  bool has_task() const { return use_position_ || use_orientation_; }

  /// The workspace bound: true when every position row counts and the target lies beyond reach_bound().
  bool provably_unreachable() const {
    const bool full_position = (w_.template head<3>().array() > 0.0).all();
    return full_position && (target_.translation - model_.reach_centre()).norm() > model_.reach_bound() * (1.0 + 1e-9);
  }

  /// The answer for an unreachable target: the (clamped) seed and its position error.
  Result unreachable(const Vec& q0) const {
    Result r;
    r.status = IkStatus::Unreachable;
    r.q = q0;
    clamp(r.q);
    Frame pose;
    typename Model::Jacobian J;
    model_.pose_and_jacobian(r.q, pose, J);
    r.position_error = (target_.translation - pose.translation).norm();
    return r;
  }

  /// \brief Attempts from the seed, then from screened random restarts, until one converges or the
  /// attempt or time budget is spent.
  Result run(const Vec& q0) {
    result_.q = q0;
    Vec q = q0;
    clamp(q);
    SplitMix64 rng(options_.seed);
    const auto start = Clock::now();
    bool all_stalled = true;
    for (int attempt = 0; attempt < options_.max_attempts; ++attempt) {
      if (attempt > 0) {
        if (out_of_time(start)) {
          result_.status = IkStatus::Timeout;
          return result_;
        }
        q = screen_restart(rng);
      }
      result_.attempts = attempt + 1;
      const IkAttemptEnd end = run_attempt(q);
      if (end == IkAttemptEnd::Converged) {
        result_.status = IkStatus::Converged;
        return result_;
      }
      all_stalled = all_stalled && end == IkAttemptEnd::Stalled;
    }
    // give back the best iterate: re-evaluate its errors
    evaluate(result_.q, *cur_);
    record(result_.q);
    result_.status = all_stalled ? IkStatus::Stalled : IkStatus::MaxIterations;
    return result_;
  }

 private:
  /// One configuration's evaluation: pose, Jacobian, task error (6) and rows (6 x N), weighted cost.
  struct Eval {
    Frame pose;
    Mat6N J, Jt;
    Vec6 e;
    double cost;
  };

  void clamp(Vec& q) const {
    if (options_.enforce_limits) q = q.cwiseMax(lo_).cwiseMin(hi_);
  }
  void limit_step(Vec& dq) const {
    const double m = dq.cwiseAbs().maxCoeff();
    if (m > options_.max_step) dq *= options_.max_step / m;
  }
  bool out_of_time(Clock::time_point start) const {
    return options_.time_budget_s > 0.0 &&
           std::chrono::duration<double>(Clock::now() - start).count() > options_.time_budget_s;
  }

  void evaluate(const Vec& q, Eval& ev) const {
    if constexpr (has_position_and_jacobian<Model>::value) {
      if (options_.task == IkTask::Position) {  // orientation rows unused: skip the orientation work
        Mat3N Jp(3, n());
        model_.position_and_jacobian(q, ev.pose.translation, Jp);
        ev.e.template head<3>() = target_.translation - ev.pose.translation;
        ev.e.template tail<3>().setZero();
        ev.Jt.template topRows<3>() = Jp;
        ev.Jt.template bottomRows<3>().setZero();
        ev.cost = ev.e.dot(w_.asDiagonal() * ev.e);
        return;
      }
    }
    model_.pose_and_jacobian(q, ev.pose, ev.J);
    task_error(options_.task, target_, ev.pose, ev.J, ev.e, ev.Jt);
    ev.cost = ev.e.dot(w_.asDiagonal() * ev.e);
  }
  bool converged(const Eval& ev) const {
    const bool pos_ok =
        !use_position_ || ev.e.template head<3>().cwiseProduct(active_.template head<3>()).norm() <= options_.tolerance;
    const bool rot_ok = !use_orientation_ ||
                        ev.e.template tail<3>().cwiseProduct(active_.template tail<3>()).norm() <= options_.tolerance;
    return pos_ok && rot_ok;
  }
  /// Stores q and the current evaluation's errors as the answer.
  void record(const Vec& q) {
    result_.q = q;
    result_.position_error = cur_->e.template head<3>().cwiseProduct(active_.template head<3>()).norm();
    result_.orientation_error = cur_->e.template tail<3>().cwiseProduct(active_.template tail<3>()).norm();
  }

  /// Restart screening: the lowest-cost of a few random configurations (one FK each: cheap next to an attempt).
  Vec screen_restart(SplitMix64& rng) {
    Vec q = Vec::Zero(n());
    double best_sample = std::numeric_limits<double>::infinity();
    for (int c = 0; c < std::max(1, options_.restart_candidates); ++c) {
      Vec qs(n());
      for (int i = 0; i < n(); ++i) {
        double l, h;
        restart_range(lo_[i], hi_[i], l, h);
        qs[i] = rng.uniform(l, h);
      }
      evaluate(qs, *cand_);
      if (cand_->cost < best_sample) {
        best_sample = cand_->cost;
        q = qs;
      }
    }
    return q;
  }

  /// \brief One attempt from q: iterations until convergence, a stall or the iteration budget. An attempt
  /// that no longer converges fast (less than a 25% cost decrease over the last three iterations) is
  /// abandoned for a restart.
  IkAttemptEnd run_attempt(Vec& q) {
    evaluate(q, *cur_);
    double lambda = options_.initial_damping;
    double cost_history[4] = {0, 0, 0, 0};  // cost at it - 4 .. it - 1 (ring)
    for (int it = 0;; ++it) {
      if (it >= 6 && cur_->cost > 0.75 * cost_history[(it - 3) & 3]) return IkAttemptEnd::Stalled;
      if (it == 3 && cur_->cost > options_.early_abandon * cost_history[0] && options_.early_abandon > 0.0) {
        return IkAttemptEnd::Stalled;
      }
      cost_history[it & 3] = cur_->cost;
      if (cur_->cost < best_cost_) {
        best_cost_ = cur_->cost;
        record(q);
      }
      if (converged(*cur_)) {
        record(q);
        return IkAttemptEnd::Converged;
      }
      if (it == options_.max_iterations) return IkAttemptEnd::Exhausted;
      ++result_.iterations;
      const bool moved = options_.method == IkMethod::NewtonRaphson ? newton_iteration(q) : lm_iteration(q, lambda);
      if (!moved) return IkAttemptEnd::Stalled;
    }
  }

  /// Newton-Raphson: q += J^+ e on the weighted rows, the minimum-norm least-squares step. False when stuck.
  bool newton_iteration(Vec& q) {
    const Vec6 sw = w_.cwiseSqrt();
    const Mat6N A = sw.asDiagonal() * cur_->Jt;
    Eigen::JacobiSVD<Mat6N> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
    svd.setThreshold(1e-10);
    Vec dq = svd.solve(Vec6(sw.asDiagonal() * cur_->e));
    limit_step(dq);
    Vec qn = q + dq;
    clamp(qn);
    if ((qn - q).cwiseAbs().maxCoeff() < 1e-15) return false;
    q = qn;
    evaluate(q, *cur_);
    return true;
  }

  /// \brief Levenberg-Marquardt: (J^T W J + lambda (diag + eps)) dq = J^T W e, or its dual form for the
  /// redundant position task, raising lambda until a step is accepted. False when no step helps.
  bool lm_iteration(Vec& q, double& lambda) {
    const bool dual = options_.task == IkTask::Position && n() > 3;
    MatNN A(n(), n());
    Vec g(n());
    if (!dual) {
      const Mat6N WJ = w_.asDiagonal() * cur_->Jt;
      A.noalias() = cur_->Jt.transpose() * WJ;
      g.noalias() = WJ.transpose() * cur_->e;
    }
    for (;;) {
      Vec dq(n());
      if (!(dual ? dual_step(lambda, dq) : normal_step(A, g, lambda, dq))) {
        lambda *= 10.0;  // not positive definite to working precision: more damping
        continue;
      }
      limit_step(dq);
      Vec qn = q + dq;
      clamp(qn);
      if ((qn - q).cwiseAbs().maxCoeff() < 1e-14 || lambda > 1e8) return false;
      if (accept(qn, q, lambda)) return true;
      lambda *= 10.0;
    }
  }

  /// The damped normal equations: (A + lambda (diag A + 1e-6)) dq = g. False when the factorisation fails.
  static bool normal_step(const MatNN& A, const Vec& g, double lambda, Vec& dq) {
    MatNN H = A;
    H.diagonal().array() += lambda * (A.diagonal().array() + 1e-6);
    return cholesky_solve<N, MaxN>(H, g, dq);
  }

  /// \brief The redundant position task's damped least squares in dual form on the weighted rows
  /// Js = W^1/2 J, es = W^1/2 e: dq = Js^T (Js Js^T + mu I)^-1 es, mu = lambda trace(Js Js^T) / 3, a 3x3 solve
  /// giving minimum-norm steps (the same minimiser as the normal equations with mu I).
  bool dual_step(double lambda, Vec& dq) const {
    const Eigen::Vector3d sw = w_.template head<3>().cwiseSqrt();
    const Mat3N Js = sw.asDiagonal() * cur_->Jt.template topRows<3>();
    Eigen::Matrix3d M = Js * Js.transpose();
    M.diagonal().array() += lambda * (M.trace() / 3.0 + 1e-12);
    Eigen::Vector3d y;
    const Eigen::Vector3d es = sw.cwiseProduct(cur_->e.template head<3>());
    if (!cholesky_solve<3>(M, es, y)) return false;
    dq = Js.transpose() * y;
    return true;
  }

  /// \brief Acceptance: the step to qn counts only if the cost drops; then qn becomes the iterate and the
  /// damping falls.
  ///
  /// No damping floor above rounding: near a singular solution the smallest singular value of J shrinks
  /// with the error, and any fixed damping would end up dominating it (linear convergence that the stall
  /// test then abandons), so lambda may fall to pure Gauss-Newton.
  bool accept(const Vec& qn, Vec& q, double& lambda) {
    evaluate(qn, *cand_);
    if (!(cand_->cost < cur_->cost)) return false;
    q = qn;
    std::swap(cur_, cand_);
    lambda = std::max(lambda * 0.2, std::numeric_limits<double>::epsilon());
    return true;
  }

  const Model& model_;
  const Frame& target_;
  const IkOptions& options_;
  const Vec lo_, hi_;
  const int n_;  // the joint count; read through n(), a constant for a fixed N
  Vec6 w_, active_;
  bool use_position_ = false, use_orientation_ = false;
  Eval buffers_[2];
  Eval* cur_ = &buffers_[0];   // the current iterate's evaluation
  Eval* cand_ = &buffers_[1];  // a candidate's (swapped in when a step is accepted)
  double best_cost_ = std::numeric_limits<double>::infinity();
  Result result_;
};

}  // namespace detail

/// \brief Solves the IK of `model` for `target` from the seed `q0`.
///
/// \param[in] model Any kinematic model (see the file comment), e.g. DhChain<5> or PaperArm.
/// \param[in] target Desired tool frame in the model's reference frame; for IkTask::Position only its
///                   translation is used, for IkTask::PositionAxis its translation and rotation.col(2).
/// \param[in] q0 Seed (rad or m), dim kDof (for a runtime-sized model its joint count, else InvalidInput);
///               clamped into the limits when limits are enforced.
/// \param[in] options Task, method, tolerance, budgets, weights and seed.
/// \return Status, best q, iterations, attempts and final errors. Never throws, never allocates.
template <class Model>
detail::ik_result_t<Model> solve_ik(const Model& model, const Frame& target, const typename Model::JointVector& q0,
                                    const IkOptions& options = {}) {
  detail::ik_result_t<Model> invalid;
  invalid.q = q0;
  const Eigen::Index dof = Model::kDof == Eigen::Dynamic ? model.lower_limits().size() : Model::kDof;
  if (!detail::ik_options_valid(options) || !detail::ik_input_valid(target, q0, dof, options.task)) {
    return invalid;
  }
  detail::IkSolver<Model> solver(model, target, options);
  if (!solver.has_task()) return invalid;
  if (solver.provably_unreachable()) return solver.unreachable(q0);
  return solver.run(q0);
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
