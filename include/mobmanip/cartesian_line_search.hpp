#pragma once
/// \file
/// \brief Straight tool lines planned by a graph search over IK solutions: a joint path continuous within
/// the joint limits is found whenever one exists at the sampling resolution (docs/kinematics.md, section
/// "Straight-line motion by search").
///
/// plan_cartesian_line() follows one branch by continuation and stops where that branch leaves the limits
/// or jumps. plan_cartesian_line_search() plans the same segment, sampled the same way, as follows:
/// 1. Candidates. At every sample k = 1..n, a set of IK solutions within the joint limits. The paper's arm
///    (closed form, analytic_ik.hpp): for the position task, every branch (shoulder front / back x elbow
///    up / down) at `pitch_grid` approach pitches spread over the circle from the start's pitch, plus, where
///    a branch enters or leaves the limits or the workspace between two grid pitches, the pitch just inside
///    that edge (bisection), so that a path can slide along a joint limit; q5 stays at its start value (the
///    position does not depend on it). A first search on a coarser grid (`coarse_pitch_grid`) is kept
///    when it finds a path; when it does not, the search on the full grid decides. Position + axis: every branch at the
///    pitch of the start's tool axis; pose: every branch of solve_pose. A general chain: solve_ik seeded by each
///    candidate of the sample before (continuation) and from `random_seeds` random configurations (restarts).
/// 2. Search. Sample 0 is q_start alone. A step between candidates of neighbouring samples is allowed when
///    no joint moves more than `max_joint_jump`; a dynamic programme over the samples keeps, for every
///    candidate, the allowed path from q_start of least joint motion (the sum of the squared Euclidean
///    norms of the steps: many small steps cost less than one jump), and the path ending at the cheapest
///    candidate of the last sample is taken.
/// 3. Refinement. Where the joint-space midpoint of a step is farther than `max_deviation` from the line,
///    every interval is split into m equal parts solved by the iterative IK seeded by the interpolated
///    joints (m = sqrt of the ratio, the deviation being quadratic in the step), so that the tool stays on
///    the line between the samples. A step that still leaves the line by more than 4 max_deviation (it
///    jumps across a gap of the workspace or of the limits) is forbidden and the search runs again
///    (lazily, up to kLineSearchRounds times).
/// 4. Time scaling and resampling at dt exactly as plan_cartesian_line() (its steps 2 and 3).
///
/// "At the sampling resolution": a path is a sequence of in-limits IK solutions, one per sample, whose
/// consecutive steps are at most max_joint_jump on every joint (and which the tool can follow on the
/// line between the samples, step 3). The search is exact on its candidate set;
/// the closed-form candidate set covers the free pitch to within a grid step (and the edges of the feasible
/// pitch ranges to within 2 pi / pitch_grid / 2^boundary_bisections), so a path that exists only through a
/// window of pitch narrower than that can be missed. When no path is found the result says why: IkFailed
/// (a sample out of reach), OutOfLimits (reachable, but not within the limits; the joint), NoPath (the
/// candidates reachable from the start end at a sample; the joint that moves most on the closest step).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "mobmanip/analytic_ik.hpp"
#include "mobmanip/cartesian_line.hpp"
#include "mobmanip/detail/line_path_search.hpp"
#include "mobmanip/detail/random.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/seeded_ik.hpp"

namespace mobmanip {

/// Options of the search in plan_cartesian_line_search() (the line's own options: CartesianLineOptions).
struct LineSearchOptions {
  int pitch_grid = 72;  ///< paper's arm, position task: approach pitches per sample (5 deg apart)
  /// paper's arm, position task: a first search on this coarser grid (0 = none); its path is kept when it
  /// finds one, otherwise the search on pitch_grid decides (a failure is always that search's)
  int coarse_pitch_grid = 24;
  int boundary_bisections = 7;  ///< bisection steps locating each edge of a branch's feasible pitch range
  double max_deviation = 1e-6;  ///< m: a joint-space step midpoint farther than this from the line is refined
  int max_subdivision = 64;     ///< at most this many IK sub-intervals per sample interval in the refinement
  int random_seeds = 6;         ///< general chain: random IK starts per sample (besides the continuation)
  int max_candidates = 16;      ///< general chain: candidates kept per sample
  std::uint64_t seed = 0x11e5;  ///< general chain: the random starts are drawn from this; same seed, same plan
};

namespace detail {

/// True when the search options are usable (positive counts within sane bounds, a positive deviation).
inline bool line_search_options_valid(const LineSearchOptions& o) {
  return o.pitch_grid >= 4 && o.pitch_grid <= 100000 &&
         (o.coarse_pitch_grid == 0 || (o.coarse_pitch_grid >= 4 && o.coarse_pitch_grid <= o.pitch_grid)) &&
         o.boundary_bisections >= 0 && o.boundary_bisections <= 60 && o.max_deviation > 0.0 &&
         std::isfinite(o.max_deviation) && o.max_subdivision >= 1 && o.max_subdivision <= 1000 && o.random_seeds >= 0 &&
         o.random_seeds <= 1000 && o.max_candidates >= 1 && o.max_candidates <= 100000;
}

/// \brief Step 3: when the joint-space midpoint of a step of `path` is farther than max_deviation from
/// the line, splits every interval into m equal parts (`factor` gets m; 1: the path is kept). The parts
/// of an interval whose midpoint is on the line within max_deviation are interpolated; the others are
/// solved by `solve(target, seed, reach, q)` from the interpolated joints, and keep the interpolation
/// when that fails or lands farther than the interval's own step (`reach`) from the sub-sample before or
/// from the interval's end (another branch).
template <class Model, class Solve, int N = Model::kDof>
std::vector<Eigen::Matrix<double, N, 1>> refine_line_path(const Model& model,
                                                          const std::vector<Eigen::Matrix<double, N, 1>>& path,
                                                          const Frame& start, const Eigen::Vector3d& goal,
                                                          const LineSearchOptions& search, Solve&& solve, int& factor,
                                                          std::vector<int>& off_line) {
  using Vec = Eigen::Matrix<double, N, 1>;
  const Eigen::Vector3d p0 = start.translation;
  const int n = static_cast<int>(path.size()) - 1;
  std::vector<double> off(static_cast<std::size_t>(n), 0.0);  // midpoint distance from the line (m)
  for (std::size_t k = 0; k < off.size(); ++k) {
    off[k] = distance_to_segment(model.tool_pose(Vec(0.5 * (path[k] + path[k + 1]))).translation, p0, goal);
  }
  const double worst = n > 0 ? *std::max_element(off.begin(), off.end()) : 0.0;
  factor = 1;
  off_line.clear();
  if (worst <= search.max_deviation) return path;
  factor = std::min(search.max_subdivision, static_cast<int>(std::ceil(std::sqrt(2.0 * worst / search.max_deviation))));
  std::vector<Vec> fine;
  fine.reserve(static_cast<std::size_t>(n * factor + 1));
  fine.push_back(path.front());
  Frame target = start;
  for (std::size_t k = 0; k < off.size(); ++k) {
    const double step = (path[k + 1] - path[k]).cwiseAbs().maxCoeff();  // a solution off by more is a jump
    for (int j = 1; j < factor; ++j) {
      const double tau = static_cast<double>(j) / factor;
      const Vec seed = path[k] + tau * (path[k + 1] - path[k]);
      Vec q = seed;
      target.translation = p0 + (static_cast<double>(k) + tau) / n * (goal - p0);
      const bool solved = off[k] > search.max_deviation && solve(target, seed, step, q) &&
                          (q - fine.back()).cwiseAbs().maxCoeff() <= step &&
                          (q - path[k + 1]).cwiseAbs().maxCoeff() <= step;
      fine.push_back(solved ? q : seed);
    }
    fine.push_back(path[k + 1]);
    if (off[k] <= search.max_deviation) continue;
    for (std::size_t i = fine.size() - static_cast<std::size_t>(factor) - 1; i + 1 < fine.size(); ++i) {
      const Vec mid = 0.5 * (fine[i] + fine[i + 1]);
      if (distance_to_segment(model.tool_pose(mid).translation, p0, goal) > 4.0 * search.max_deviation) {
        off_line.push_back(static_cast<int>(k));
        break;
      }
    }
  }
  return fine;
}

/// How many times the search runs again after forbidding steps that leave the line.
inline constexpr int kLineSearchRounds = 64;

/// \brief The search shared by the models: validates, samples the segment, asks `candidates(k, target,
/// search_state, out_candidates, line)` for each sample's candidates (it returns false, with the line's
/// status and failed_joint set, when a sample has none), searches, refines with `solve` (see
/// refine_line_path()) and time-scales.
template <class Model, class Candidates, class Solve, int N = Model::kDof>
CartesianLine<N> plan_line_by_search(const Model& model, const Eigen::Matrix<double, N, 1>& q_start,
                                     const Eigen::Vector3d& goal, const Eigen::Matrix<double, N, 1>& max_velocity,
                                     const CartesianLineOptions& options, const LineSearchOptions& search,
                                     Candidates&& candidates, Solve&& solve) {
  using Vec = Eigen::Matrix<double, N, 1>;
  CartesianLine<N> out;
  if (!cartesian_line_options_valid(options) || !line_search_options_valid(search) ||
      !cartesian_line_input_valid(model, q_start, goal, max_velocity)) {
    return out;
  }
  const Frame start = model.tool_pose(q_start);
  const Eigen::Vector3d p0 = start.translation;
  const double length = (goal - p0).norm();
  const int intervals = line_intervals(length, options.spacing);
  if (intervals == 0) return out;
  LinePathSearch<N> graph(q_start, options.max_joint_jump);
  std::vector<Vec> cands;
  Frame target = start;
  for (int k = 1; k <= intervals; ++k) {
    target.translation = p0 + static_cast<double>(k) / intervals * (goal - p0);
    cands.clear();
    const bool have = candidates(k, target, graph, cands, out);
    if (!have || !graph.add_sample(cands)) {
      if (have) {
        out.status = CartesianLineStatus::NoPath;
        out.failed_joint = graph.blocking_joint();
      }
      out.failed_sample = k;
      out.failed_at = static_cast<double>(k - 1) / intervals;
      return out;
    }
  }
  int factor = 1;
  std::vector<int> index, off_line;
  std::vector<Vec> qs;
  for (int round = 0;; ++round) {  // lazily: a step found off the line is forbidden, and the search runs again
    qs = refine_line_path(model, graph.best_path(index), start, goal, search, solve, factor, off_line);
    if (off_line.empty()) break;
    for (int k : off_line) graph.forbid_step_to(index[static_cast<std::size_t>(k) + 1]);
    if (round == kLineSearchRounds || !graph.search_again()) {
      out.status = CartesianLineStatus::NoPath;
      out.failed_sample = round == kLineSearchRounds ? off_line.front() + 1 : graph.failed_sample();
      out.failed_joint = graph.blocking_joint();
      if (round == kLineSearchRounds)
        (qs[static_cast<std::size_t>(off_line.front() * factor + factor)] -
         qs[static_cast<std::size_t>(off_line.front() * factor)])
            .cwiseAbs()
            .maxCoeff(&out.failed_joint);
      out.failed_at = static_cast<double>(out.failed_sample - 1) / intervals;
      return out;
    }
  }
  time_scale_line(model, qs, p0, goal, length / (intervals * factor), max_velocity, options, out);
  return out;
}

/// Distance (rad) from an angle's nearest 2 pi representative to [lo, hi]; 0 when one is inside.
inline double limit_violation(double x, double lo, double hi) {
  double best = std::numeric_limits<double>::infinity();
  for (double y : {x - 2.0 * kPi, x, x + 2.0 * kPi}) best = std::min(best, std::max({lo - y, y - hi, 0.0}));
  return best;
}

/// \brief Why a reachable position has no in-limits solution: over the pitches `pitches`, the geometric
/// solutions (every joint within +-pi), the one violating the limits least, and its most violated joint.
inline int blocking_limit_joint(const PaperArm& arm, const Eigen::Vector3d& p, const std::vector<double>& pitches,
                                double roll, double hint) {
  PaperArmParameters wide = arm.parameters();
  wide.lower.fill(-kPi);
  wide.upper.fill(kPi);
  const PaperArm free_arm(wide);
  const PaperArmParameters& prm = arm.parameters();
  double least = std::numeric_limits<double>::infinity();
  int joint = -1;
  for (double pitch : pitches) {
    const AnalyticIkSolutions s = solve_position_pitch(free_arm, p, pitch, roll, hint);
    for (int c = 0; c < s.count; ++c) {
      double total = 0.0, worst = 0.0;
      int worst_joint = 0;
      for (std::size_t i = 0; i < 4; ++i) {  // q5 is the free roll: it never blocks the position task
        const double v =
            limit_violation(s.q[static_cast<std::size_t>(c)][static_cast<int>(i)], prm.lower[i], prm.upper[i]);
        total += v;
        if (v > worst) {
          worst = v;
          worst_joint = static_cast<int>(i);
        }
      }
      if (total < least) {
        least = total;
        joint = worst_joint;
      }
    }
  }
  return joint;
}

/// Which of the four closed-form branches a solution is on: 2 (back shoulder) + 1 (elbow up).
inline int branch_slot(const AnalyticIkBranch& b) {
  return (b.shoulder_back ? 2 : 0) + (b.elbow_up ? 1 : 0);
}

/// \brief Step 1 for the paper's arm: the closed-form candidates of one sample (see the file comment).
class PaperArmLineCandidates {
 public:
  using Vec = PaperArm::JointVector;

  PaperArmLineCandidates(const PaperArm& arm, const Vec& q_start, const CartesianLineOptions& options,
                         const LineSearchOptions& search)
      : arm_(arm),
        task_(options.task),
        roll_(q_start[4]),
        hint_(q_start[0]),
        search_(search),
        ik_(line_ik_options(options)) {
    const Frame f = arm.tool_pose(q_start);
    axis_ = f.rotation.col(2);
    pitch0_ = axis_pitch(f.translation, axis_, q_start[0]);
    for (int i = 0; i < search.pitch_grid; ++i) pitches_.push_back(pitch0_ + 2.0 * kPi * i / search.pitch_grid);
    solutions_.resize(pitches_.size());
  }

  bool operator()(int /*k*/, const Frame& target, const LinePathSearch<5>& /*graph*/, std::vector<Vec>& cands,
                  CartesianLine<5>& line) {
    const Eigen::Vector3d& p = target.translation;
    bool out_of_limits = false;
    if (task_ == IkTask::Pose) {
      const AnalyticIkSolutions s = solve_pose(arm_, target, 1e-9, hint_);
      for (int c = 0; c < s.count; ++c) cands.push_back(s.q[static_cast<std::size_t>(c)]);
      out_of_limits = s.status == AnalyticIkStatus::OutOfLimits;
    } else if (task_ == IkTask::PositionAxis) {
      const AnalyticIkSolutions s = solve_position_pitch(arm_, p, axis_pitch(p, axis_, hint_), roll_, hint_);
      for (int c = 0; c < s.count; ++c) {
        Vec q = s.q[static_cast<std::size_t>(c)];
        q[4] = roll_;  // the tool axis does not depend on the roll
        if ((arm_.tool_pose(q).rotation.col(2) - axis_).norm() <= 1e-9) cands.push_back(q);
      }
      out_of_limits = s.status == AnalyticIkStatus::OutOfLimits;
    } else {
      position_candidates(p, cands, out_of_limits);
    }
    if (!cands.empty()) return true;
    line.status = out_of_limits ? CartesianLineStatus::OutOfLimits : CartesianLineStatus::IkFailed;
    if (out_of_limits && task_ == IkTask::Position) {
      line.failed_joint = blocking_limit_joint(arm_, p, pitches_, roll_, hint_);
    } else if (out_of_limits && task_ == IkTask::PositionAxis) {
      line.failed_joint = blocking_limit_joint(arm_, p, {axis_pitch(p, axis_, hint_)}, roll_, hint_);
    }
    return false;
  }

  /// \brief A refinement sub-sample (position task): the in-limits closed-form solution nearest `seed`
  /// at the pitch of the seed's tool axis or, when none is within `reach` (rad) of the seed there, at the
  /// nearest pitch (offsets doubling from 1e-5 rad) that has one; the iterative IK when neither does.
  bool refine(const Frame& target, const Vec& seed, double reach, Vec& q) const {
    if (task_ == IkTask::Position) {
      const Eigen::Vector3d& p = target.translation;
      const double pitch = axis_pitch(p, arm_.tool_pose(seed).rotation.col(2), seed[0]);
      AnalyticIkSolutions s;
      for (double d = 0.0; d < 0.5; d = d == 0.0 ? 1e-5 : 2.0 * d) {
        for (double sign : {1.0, -1.0}) {
          solve(p, pitch + sign * d, s);
          if (nearest_solution(s, seed, q) && (q - seed).cwiseAbs().maxCoeff() <= reach) return true;
          if (d == 0.0) break;
        }
      }
    }
    const auto r = solve_ik(arm_, target, seed, ik_);
    q = r.q;
    return r.ok();
  }

 private:
  // the solutions of one pitch with q5 at the start's roll, and the bit set of the branches they are on
  int solve(const Eigen::Vector3d& p, double pitch, AnalyticIkSolutions& s) const {
    s = solve_position_pitch(arm_, p, pitch, roll_, hint_);
    int mask = 0;
    for (int c = 0; c < s.count; ++c) {
      s.q[static_cast<std::size_t>(c)][4] = roll_;
      mask |= 1 << branch_slot(s.branch[static_cast<std::size_t>(c)]);
    }
    return mask;
  }

  static const Vec* on_slot(const AnalyticIkSolutions& s, int slot) {
    for (int c = 0; c < s.count; ++c) {
      if (branch_slot(s.branch[static_cast<std::size_t>(c)]) == slot) return &s.q[static_cast<std::size_t>(c)];
    }
    return nullptr;
  }

  void position_candidates(const Eigen::Vector3d& p, std::vector<Vec>& cands, bool& out_of_limits) {
    const std::size_t m = pitches_.size();
    masks_.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
      masks_[i] = solve(p, pitches_[i], solutions_[i]);
      out_of_limits = out_of_limits || solutions_[i].status == AnalyticIkStatus::OutOfLimits;
      for (int c = 0; c < solutions_[i].count; ++c) cands.push_back(solutions_[i].q[static_cast<std::size_t>(c)]);
    }
    // the edges of each branch's feasible pitch range between two grid pitches, by bisection
    const double h = 2.0 * kPi / static_cast<double>(m);
    AnalyticIkSolutions mid;
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t next = (i + 1) % m;
      const int change = masks_[i] ^ masks_[next];
      for (int slot = 0; slot < 4; ++slot) {
        if (!(change & (1 << slot))) continue;
        const bool inside_first = (masks_[i] >> slot) & 1;
        double in = inside_first ? pitches_[i] : pitches_[i] + h,
               outside = inside_first ? pitches_[i] + h : pitches_[i];
        Vec best = *on_slot(solutions_[inside_first ? i : next], slot);
        bool moved = false;
        for (int b = 0; b < search_.boundary_bisections; ++b) {
          const double x = 0.5 * (in + outside);
          if ((solve(p, x, mid) >> slot) & 1) {
            in = x;
            best = *on_slot(mid, slot);
            moved = true;
          } else {
            outside = x;
          }
        }
        if (moved) cands.push_back(best);
      }
    }
  }

  const PaperArm& arm_;
  IkTask task_;
  double roll_, hint_;
  LineSearchOptions search_;
  IkOptions ik_;
  Eigen::Vector3d axis_;
  double pitch0_ = 0.0;
  std::vector<double> pitches_;
  std::vector<AnalyticIkSolutions> solutions_;
  std::vector<int> masks_;
};

}  // namespace detail

/// \brief Plans the paper's arm's straight tool line by a search over its closed-form branches and the
/// approach pitch (see the file comment); a path is found whenever one exists at the sampling resolution.
///
/// \param[in] arm The arm (its lengths and limits).
/// \param[in] q_start Start configuration (rad, within limits); the line starts at its tool position, and
///            the tool axis (PositionAxis) or the tool frame (Pose) of q_start is held when options.task asks.
/// \param[in] goal End point of the line (m, arm base frame).
/// \param[in] max_velocity Joint velocity limits (rad/s), all positive.
/// \param[in] options The line: spacing (m), dt (s), tool speed and acceleration, max_joint_jump (rad, the
///            largest step of a joint between neighbouring samples), task.
/// \param[in] search The search: pitch grid, bisections, refinement.
/// \return As plan_cartesian_line(); when no path is found, also failed_sample and failed_joint.
inline CartesianLine<5> plan_cartesian_line_search(const PaperArm& arm, const PaperArm::JointVector& q_start,
                                                   const Eigen::Vector3d& goal,
                                                   const PaperArm::JointVector& max_velocity,
                                                   const CartesianLineOptions& options = {},
                                                   const LineSearchOptions& search = {}) {
  if (!detail::line_search_options_valid(search)) return {};
  const auto plan = [&](const LineSearchOptions& s) {
    detail::PaperArmLineCandidates candidates(arm, q_start, options, s);
    const auto refine = [&](const Frame& target, const PaperArm::JointVector& seed, double reach,
                            PaperArm::JointVector& q) { return candidates.refine(target, seed, reach, q); };
    return detail::plan_line_by_search(arm, q_start, goal, max_velocity, options, s, candidates, refine);
  };
  if (options.task == IkTask::Position && search.coarse_pitch_grid > 0 &&
      search.coarse_pitch_grid < search.pitch_grid) {
    LineSearchOptions coarse = search;
    coarse.pitch_grid = search.coarse_pitch_grid;
    CartesianLine<5> first = plan(coarse);
    if (first.ok() || first.status == CartesianLineStatus::InvalidInput) return first;
  }
  return plan(search);
}

/// \brief Plans a general chain's straight tool line by the same search, its candidates from the iterative
/// IK: each candidate of the sample before as a seed (continuation), and `search.random_seeds` random
/// configurations within the limits (restarts), duplicates (within 1e-6 rad) dropped, at most
/// `search.max_candidates` kept (the continuation's first, the cheapest first).
///
/// \param[in] model Kinematic model (see ik.hpp), with `Frame tool_pose(const JointVector&) const`.
/// \param[in] q_start Start configuration (within limits); the line starts at its tool position.
/// \param[in] goal End point of the line (m, model reference frame).
/// \param[in] max_velocity Joint velocity limits (rad/s or m/s), all positive.
/// \param[in] options, search As for the paper's arm.
/// \return As plan_cartesian_line(); a sample with no converged candidate is IkFailed.
template <class Model>
CartesianLine<Model::kDof> plan_cartesian_line_search(const Model& model,
                                                      const Eigen::Matrix<double, Model::kDof, 1>& q_start,
                                                      const Eigen::Vector3d& goal,
                                                      const Eigen::Matrix<double, Model::kDof, 1>& max_velocity,
                                                      const CartesianLineOptions& options = {},
                                                      const LineSearchOptions& search = {}) {
  constexpr int N = Model::kDof;
  using Vec = Eigen::Matrix<double, N, 1>;
  IkOptions ik = detail::line_ik_options(options);
  ik.max_step = 1.0;  // from a random start, the default step and budget
  ik.max_iterations = 100;
  const IkOptions sub = detail::line_ik_options(options);
  const Vec lo = model.lower_limits(), hi = model.upper_limits();
  detail::SplitMix64 rng(search.seed);
  auto candidates = [&](int, const Frame& target, const detail::LinePathSearch<N>& graph, std::vector<Vec>& cands,
                        CartesianLine<N>& line) {
    std::vector<Vec> seeds = graph.reachable_last();
    for (int r = 0; r < search.random_seeds; ++r) {
      Vec q;
      for (int i = 0; i < N; ++i) q[i] = rng.uniform(std::max(lo[i], -kPi), std::min(hi[i], kPi));
      seeds.push_back(q);
    }
    for (const Vec& seed : seeds) {
      if (static_cast<int>(cands.size()) >= search.max_candidates) break;
      const auto res = solve_ik(model, target, seed, ik);
      if (!res.ok()) continue;
      bool dup = false;
      for (const Vec& c : cands) dup = dup || (c - res.q).cwiseAbs().maxCoeff() <= 1e-6;
      if (!dup) cands.push_back(res.q);
    }
    if (cands.empty()) line.status = CartesianLineStatus::IkFailed;
    return !cands.empty();
  };
  const auto refine = [&](const Frame& target, const Vec& seed, double, Vec& q) {
    const auto r = solve_ik(model, target, seed, sub);
    q = r.q;
    return r.ok();
  };
  return detail::plan_line_by_search(model, q_start, goal, max_velocity, options, search, candidates, refine);
}

}  // namespace mobmanip
