#pragma once
/// \file
/// \brief Step 2 of plan_cartesian_line_search() (cartesian_line_search.hpp): the dynamic programme that
/// links each sample's IK candidates to the cheapest allowed path from the start.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace mobmanip::detail {

/// \brief Step 2: the dynamic programme over the samples. Sample 0 is the start; add_sample() appends the
/// next sample's candidates and links each to the cheapest reachable candidate of the sample before that
/// is within max_step on every joint.
template <int N>
class LinePathSearch {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  LinePathSearch(const Vec& q_start, double max_step) : max_step_(max_step) {
    q_.push_back(q_start);
    cost_.push_back(0.0);
    parent_.push_back(-1);
    first_ = {0, 1};
  }

  /// Number of samples so far (the start included).
  int samples() const { return static_cast<int>(first_.size()) - 1; }

  /// The candidates of the last sample that are reachable from the start, cheapest first.
  std::vector<Vec> reachable_last() const {
    std::vector<int> idx;
    for (int c = first_[first_.size() - 2]; c < first_.back(); ++c) {
      if (std::isfinite(cost_[static_cast<std::size_t>(c)])) idx.push_back(c);
    }
    std::sort(idx.begin(), idx.end(),
              [&](int a, int b) { return cost_[static_cast<std::size_t>(a)] < cost_[static_cast<std::size_t>(b)]; });
    std::vector<Vec> out;
    for (int c : idx) out.push_back(q_[static_cast<std::size_t>(c)]);
    return out;
  }

  /// \brief Appends a sample's candidates (rad or m). False when none is reachable; then blocking_joint()
  /// is the joint that moves most on the closest step (largest joint change smallest) to this sample.
  bool add_sample(const std::vector<Vec>& candidates) {
    q_.insert(q_.end(), candidates.begin(), candidates.end());
    cost_.resize(q_.size());
    parent_.resize(q_.size());
    first_.push_back(static_cast<int>(q_.size()));
    return link(samples() - 1);
  }

  /// Forbids the step from the candidate before `c` on the current best path to `c` (a step the tool
  /// cannot follow on the line); search_again() takes it into account.
  void forbid_step_to(int c) { forbidden_.emplace_back(parent_[static_cast<std::size_t>(c)], c); }

  /// The search again over every sample; false when no path is left, with the sample where it stopped in
  /// failed_sample() and the joint in blocking_joint().
  bool search_again() {
    for (int k = 1; k < samples(); ++k) {
      if (!link(k)) {
        failed_sample_ = k;
        return false;
      }
    }
    return true;
  }

  /// The sample search_again() stopped at.
  int failed_sample() const { return failed_sample_; }

  /// The joint of the closest step to the sample add_sample() failed on (-1 when it had no candidates).
  int blocking_joint() const { return blocking_joint_; }

  /// \brief The path from the start to the cheapest reachable candidate of the last sample (one
  /// configuration per sample); `index` gets each one's candidate number (for forbid_step_to()).
  std::vector<Vec> best_path(std::vector<int>& index) const {
    int best = -1;
    for (int c = first_[first_.size() - 2]; c < first_.back(); ++c) {
      if (std::isfinite(cost_[static_cast<std::size_t>(c)]) &&
          (best < 0 || cost_[static_cast<std::size_t>(c)] < cost_[static_cast<std::size_t>(best)])) {
        best = c;
      }
    }
    index.clear();
    for (int c = best; c >= 0; c = parent_[static_cast<std::size_t>(c)]) index.push_back(c);
    std::reverse(index.begin(), index.end());
    std::vector<Vec> path;
    for (int c : index) path.push_back(q_[static_cast<std::size_t>(c)]);
    return path;
  }

 private:
  // links each candidate of sample k to the cheapest allowed step from a reachable one of sample k - 1
  bool link(int k) {
    const int a0 = first_[static_cast<std::size_t>(k) - 1], a1 = first_[static_cast<std::size_t>(k)];
    order_.clear();
    for (int a = a0; a < a1; ++a) {
      if (std::isfinite(cost_[static_cast<std::size_t>(a)])) order_.push_back(a);
    }
    // a necessary condition on one joint prunes the pairs: sort the previous sample by its widest joint
    Vec lo = Vec::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int a : order_) {
      lo = lo.cwiseMin(q_[static_cast<std::size_t>(a)]);
      hi = hi.cwiseMax(q_[static_cast<std::size_t>(a)]);
    }
    int j = 0;
    if (!order_.empty()) (hi - lo).maxCoeff(&j);
    std::sort(order_.begin(), order_.end(),
              [&](int a, int b) { return q_[static_cast<std::size_t>(a)][j] < q_[static_cast<std::size_t>(b)][j]; });
    bool any = false;
    for (int b = a1; b < first_[static_cast<std::size_t>(k) + 1]; ++b) {
      const Vec& qb = q_[static_cast<std::size_t>(b)];
      double best = std::numeric_limits<double>::infinity();
      int parent = -1;
      const auto start = std::lower_bound(order_.begin(), order_.end(), qb[j] - max_step_,
                                          [&](int a, double x) { return q_[static_cast<std::size_t>(a)][j] < x; });
      for (auto it = start; it != order_.end() && q_[static_cast<std::size_t>(*it)][j] <= qb[j] + max_step_; ++it) {
        const Vec d = qb - q_[static_cast<std::size_t>(*it)];
        if (d.cwiseAbs().maxCoeff() > max_step_) continue;
        const double c = cost_[static_cast<std::size_t>(*it)] + d.squaredNorm();
        if (c < best && !is_forbidden(*it, b)) {
          best = c;
          parent = *it;
        }
      }
      any = any || parent >= 0;
      cost_[static_cast<std::size_t>(b)] = best;
      parent_[static_cast<std::size_t>(b)] = parent;
    }
    if (!any) find_blocking_joint(a0, a1);
    return any;
  }

  bool is_forbidden(int a, int b) const {
    return std::find(forbidden_.begin(), forbidden_.end(), std::make_pair(a, b)) != forbidden_.end();
  }

  void find_blocking_joint(int a0, int a1) {
    double closest = std::numeric_limits<double>::infinity();
    blocking_joint_ = -1;
    for (int b = a1; b < first_.back(); ++b) {
      for (int a = a0; a < a1; ++a) {
        if (!std::isfinite(cost_[static_cast<std::size_t>(a)])) continue;
        int joint = 0;
        const double step =
            (q_[static_cast<std::size_t>(b)] - q_[static_cast<std::size_t>(a)]).cwiseAbs().maxCoeff(&joint);
        if (step < closest) {
          closest = step;
          blocking_joint_ = joint;
        }
      }
    }
  }

  double max_step_;
  std::vector<Vec> q_;
  std::vector<double> cost_;  // least total joint motion from the start (inf: not reachable)
  std::vector<int> parent_;
  std::vector<int> first_;                      // sample k's candidates are [first_[k], first_[k + 1])
  std::vector<int> order_;                      // scratch: the previous sample's reachable candidates, sorted
  std::vector<std::pair<int, int>> forbidden_;  // steps (from, to) the tool cannot follow on the line
  int blocking_joint_ = -1;
  int failed_sample_ = -1;
};

}  // namespace mobmanip::detail
