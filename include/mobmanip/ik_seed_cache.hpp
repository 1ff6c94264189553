#pragma once
/// \file
/// \brief Iterative IK of a general chain seeded from a small cache of configurations spread over its
/// joint space: fast on average and in the tail, without a closed form.
///
/// `solve_ik` from an arbitrary seed spends most of its time on the targets whose seed is far from any
/// solution (random restarts). `IkSeedCache` stores, once, N configurations spread evenly over the joint
/// limits (the Halton low-discrepancy sequence, deterministic) and their tool poses. `solve` starts one
/// attempt of `solve_ik` from each of the cached configurations whose tool poses are nearest the target,
/// nearest first (the 8 nearest, then, if none converges, up to 32), each abandoned after 3 iterations
/// unless its cost has fallen a hundredfold (IkOptions::early_abandon), and falls back to `solve_ik` from
/// the caller's seed, restarts included, when none converges: the answer is never worse than the general solver's and
/// the statuses are its statuses. An empty cache (N = 0) is plain `solve_ik`. Works with any model of ik.hpp's
/// interface (DhChain<N>, PaperArm, JointChain).
///
/// Distance of a cached tool pose (p_i, R_i) from the target (p, R), in m^2:
///   d_i = |p - p_i|^2 + w^2 (3 - trace(R^T R_i)),
/// and 3 - trace(R^T R_i) = 4 sin^2(theta_i / 2) with theta_i the angle between the two rotations, so the
/// orientation term is the square of w times the chord 2 sin(theta_i / 2) ~ theta_i (w in m per rad). For
/// IkTask::PositionAxis only the tool z axes count (|z - z_i|^2 = 4 sin^2 of half their angle), for
/// IkTask::Position only the positions.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "mobmanip/ik.hpp"

namespace mobmanip {

/// \brief A cache of configurations of one model and their tool poses, for seeding solve_ik.
///
/// Built once (allocates); `solve` and `nearest` never allocate. Holds its own copy of the model. Invariant:
/// every entry is within the model's joint limits (the sampling range for an infinite limit is that of
/// solve_ik's restarts, detail::restart_range).
template <class Model>
class IkSeedCache {
 public:
  using JointVector = typename Model::JointVector;
  using Result = detail::ik_result_t<Model>;
  /// The most cached configurations `solve` tries before its fallback.
  static constexpr int kMaxSeeds = 32;
  /// The cached configurations `solve` ranks and tries first (the rest of `seeds` only if all of these fail).
  static constexpr int kFirstSeeds = 8;
  /// \brief The LM damping a cached attempt starts with (at most the options'): its seed is near a
  /// solution, so it starts nearly as Gauss-Newton (1, solve_ik's default, costs two more iterations).
  static constexpr double kSeedDamping = 0.01;
  /// \brief The early_abandon of a cached attempt (unless the options set one): from a seed near a solution
  /// the cost falls a hundredfold within 3 iterations in most attempts that converge, and rarely in one that
  /// does not (docs/performance.md).
  static constexpr double kSeedAbandon = 0.01;
  /// The most joints of a cached model (the Halton sequence's primes).
  static constexpr int kMaxJoints = 8;
  /// Numbers stored per tool pose (features()).
  static constexpr std::size_t kFeatures = 10;
  static_assert(JointVector::MaxRowsAtCompileTime != Eigen::Dynamic && JointVector::MaxRowsAtCompileTime <= kMaxJoints,
                "IkSeedCache: at most kMaxJoints joints");

  /// \param[in] model The chain; copied.
  /// \param[in] size Number of cached configurations (0: `solve` is plain solve_ik).
  /// \param[in] orientation_weight w of the distance (m per rad), >= 0; negative or NaN: reach_bound() / 2.
  /// \param[in] seeds Cached configurations `solve` tries, nearest first (1..kMaxSeeds; clamped).
  explicit IkSeedCache(const Model& model, int size = 256, double orientation_weight = -1.0, int seeds = kMaxSeeds)
      : model_(model),
        weight_(orientation_weight >= 0.0 ? orientation_weight : model.reach_bound() / 2.0),
        seeds_(std::clamp(seeds, 1, kMaxSeeds)) {
    const JointVector lo = model.lower_limits(), hi = model.upper_limits();
    const std::size_t count = static_cast<std::size_t>(std::max(size, 0));
    q_.reserve(count);
    for (auto& column : feature_) column.resize(count);
    typename Model::Jacobian J;
    for (std::size_t k = 0; k < count; ++k) {
      const JointVector q = spread_configuration(k, lo, hi);
      Frame f;
      model.pose_and_jacobian(q, f, J);
      store_pose(k, f);
      q_.push_back(q);
    }
  }

  const Model& model() const { return model_; }
  /// Number of cached configurations.
  std::size_t size() const { return q_.size(); }
  /// Cached configuration k (rad or m).
  const JointVector& configuration(std::size_t k) const { return q_[k]; }
  /// w of the distance (m per rad).
  double orientation_weight() const { return weight_; }

  /// \brief The indices of the (up to) `count` cached configurations nearest `target` for `task`, nearest
  /// first (ties: the lower index first); returns how many were written (min(count, size())).
  int nearest(const Frame& target, IkTask task, int count, std::array<std::size_t, kMaxSeeds>& out) const {
    count = std::clamp(count, 0, std::min(kMaxSeeds, static_cast<int>(size())));
    std::array<float, kMaxSeeds> best;
    best.fill(std::numeric_limits<float>::infinity());
    std::array<double, kFeatures> t{};  // what the task leaves free stays 0 (and may be NaN in the target)
    const std::array<double, kFeatures> all = features(target);
    const std::size_t used = task == IkTask::Position ? 3 : kFeatures;
    std::copy(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(used), t.begin());
    constexpr std::size_t kChunk = 64;
    float d[kChunk];
    if (count == 0) return 0;
    // the count-th best so far, kept in a register: the rare entry nearer than it is inserted (a branch
    // that is predicted well once the list has filled)
    float worst = best[static_cast<std::size_t>(count - 1)];
    for (std::size_t k0 = 0; k0 < size(); k0 += kChunk) {
      const std::size_t m = std::min(kChunk, size() - k0);
      distances(t, task, k0, m, d);
      for (std::size_t j = 0; j < m; ++j) {
        if (d[j] < worst) {
          insert(d[j], k0 + j, count, best, out);
          worst = best[static_cast<std::size_t>(count - 1)];
        }
      }
    }
    return count;
  }

  /// \brief Solves the IK of the cached model for `target` like solve_ik: one attempt from each of the
  /// nearest cached configurations (kFirstSeeds, then up to the constructor's `seeds`; early_abandon
  /// kSeedAbandon unless `options` set one), then solve_ik from q0 (restarts included).
  ///
  /// \param[in] target Desired tool frame (the model's reference frame; see solve_ik for what each task uses).
  /// \param[in] q0 The fallback's seed (rad or m), dim as for solve_ik.
  /// \param[in] options As for solve_ik; each cached attempt has its max_iterations, and the time budget
  ///                    covers the whole call (no cached attempt starts once it is spent).
  /// \return As solve_ik, the same statuses; `iterations` and `attempts` count the cached attempts too.
  ///         Never throws, never allocates.
  Result solve(const Frame& target, const JointVector& q0, const IkOptions& options = {}) const {
    const Eigen::Index dof = model_.lower_limits().size();
    if (size() == 0 || !detail::ik_options_valid(options) || !detail::ik_input_valid(target, q0, dof, options.task)) {
      return solve_ik(model_, target, q0, options);
    }
    const auto start = std::chrono::steady_clock::now();
    IkOptions one = options;
    one.max_attempts = 1;
    one.initial_damping = std::min(options.initial_damping, kSeedDamping);
    if (one.early_abandon == 0.0) one.early_abandon = kSeedAbandon;
    int iterations = 0, attempts = 0;
    // the nearest kFirstSeeds first; only when they all fail (rare), the next ones up to seeds_ (a second
    // scan: ranking many costs more than the first few attempts' misses)
    std::array<std::size_t, kMaxSeeds> index;
    bool stop = false;  // out of time, or a status plain solve_ik would end on: straight to the fallback
    int tried = 0;
    for (const int stage : {std::min(seeds_, kFirstSeeds), seeds_}) {
      const int count = nearest(target, options.task, stage, index);
      for (; tried < count && !stop; ++tried) {
        if (out_of_time(options, start)) {
          stop = true;
          break;
        }
        const Result r = solve_ik(model_, target, q_[index[static_cast<std::size_t>(tried)]], one);
        stop = r.status == IkStatus::InvalidInput || r.status == IkStatus::Unreachable;
        if (r.ok()) return counted(r, iterations, attempts);
        iterations += r.iterations;
        attempts += r.attempts;
      }
      if (stop || stage == seeds_ || count < stage) break;  // count < stage: every entry has been tried
    }
    IkOptions rest = options;
    if (options.time_budget_s > 0.0) {  // what the cached attempts left of the budget (at least a start)
      rest.time_budget_s = std::max(options.time_budget_s - seconds_since(start), std::numeric_limits<double>::min());
    }
    return counted(solve_ik(model_, target, q0, rest), iterations, attempts);
  }

 private:
  static double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  static bool out_of_time(const IkOptions& options, std::chrono::steady_clock::time_point start) {
    return options.time_budget_s > 0.0 && seconds_since(start) > options.time_budget_s;
  }

  /// \brief Configuration k of the Halton sequence (joint j: the radical inverse of k + 1 in the j-th prime;
  /// every joint's values evenly spread, and the joints' sequences independent of each other), scaled to
  /// the joints' restart ranges.
  static JointVector spread_configuration(std::size_t k, const JointVector& lo, const JointVector& hi) {
    constexpr unsigned kPrimes[kMaxJoints] = {2, 3, 5, 7, 11, 13, 17, 19};
    JointVector q(lo.size());
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      const unsigned base = kPrimes[i];
      double u = 0.0, digit = 1.0 / base;
      for (std::size_t m = k + 1; m > 0; m /= base, digit /= base) u += static_cast<double>(m % base) * digit;
      double l, h;
      detail::restart_range(lo[i], hi[i], l, h);
      q[i] = l + (h - l) * u;
    }
    return q;
  }

  /// The features of a tool pose: position x y z, the rotation as a unit quaternion w x y z, the z axis.
  static std::array<double, kFeatures> features(const Frame& f) {
    const Eigen::Quaterniond u(f.rotation);  // unit for a rotation
    return {f.translation.x(), f.translation.y(), f.translation.z(), u.w(), u.x(), u.y(), u.z(),
            f.rotation(0, 2),  f.rotation(1, 2),  f.rotation(2, 2)};
  }
  void store_pose(std::size_t k, const Frame& f) {
    const std::array<double, kFeatures> v = features(f);
    for (std::size_t i = 0; i < kFeatures; ++i) feature_[i][k] = static_cast<float>(v[i]);
  }

  /// \brief d[j] = distance of entry k0 + j from the target (j < m) less a constant of the task (a ranking
  /// needs neither it nor more than single precision): one pass per task over the features it uses, which
  /// vectorises. 4 sin^2(theta / 2) = 4 - 4 (u . u_i)^2 for unit quaternions u, u_i (either sign), and
  /// |z - z_i|^2 = 2 - 2 z . z_i.
  void distances(const std::array<double, kFeatures>& target, IkTask task, std::size_t k0, std::size_t m,
                 float* d) const {
    float t[kFeatures];
    const float* e[kFeatures];
    for (std::size_t i = 0; i < kFeatures; ++i) {
      t[i] = static_cast<float>(target[i]);
      e[i] = feature_[i].data() + k0;
    }
    for (std::size_t j = 0; j < m; ++j) {
      const float dx = e[0][j] - t[0], dy = e[1][j] - t[1], dz = e[2][j] - t[2];
      d[j] = dx * dx + dy * dy + dz * dz;
    }
    const float w2 = static_cast<float>(weight_ * weight_);
    if (task == IkTask::Pose) {
      for (std::size_t j = 0; j < m; ++j) {
        const float dot = e[3][j] * t[3] + e[4][j] * t[4] + e[5][j] * t[5] + e[6][j] * t[6];
        d[j] -= 4.0f * w2 * dot * dot;
      }
    } else if (task == IkTask::PositionAxis) {
      for (std::size_t j = 0; j < m; ++j) d[j] -= 2.0f * w2 * (e[7][j] * t[7] + e[8][j] * t[8] + e[9][j] * t[9]);
    }
  }

  /// Inserts entry k at distance dk into the sorted best `count` (best[0] nearest).
  static void insert(float dk, std::size_t k, int count, std::array<float, kMaxSeeds>& best,
                     std::array<std::size_t, kMaxSeeds>& out) {
    int j = count - 1;  // dk < best[count - 1] (the caller's test)
    for (; j > 0 && dk < best[static_cast<std::size_t>(j - 1)]; --j) {
      best[static_cast<std::size_t>(j)] = best[static_cast<std::size_t>(j - 1)];
      out[static_cast<std::size_t>(j)] = out[static_cast<std::size_t>(j - 1)];
    }
    best[static_cast<std::size_t>(j)] = dk;
    out[static_cast<std::size_t>(j)] = k;
  }

  /// `r` with the cached attempts' iterations and attempts added.
  static Result counted(Result r, int iterations, int attempts) {
    r.iterations += iterations;
    r.attempts += attempts;
    return r;
  }

  Model model_;
  double weight_;
  int seeds_;
  std::vector<JointVector> q_;
  std::array<std::vector<float>, kFeatures> feature_;  // of each entry's tool pose (features())
};

}  // namespace mobmanip
