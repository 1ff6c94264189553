#pragma once
// The benchmark protocol of DESIGN.md: the reference chain (Table 1, l = 0.15 0.35 0.30 0.08 0.12 m,
// limits +-2.6 rad), 10,000 random configurations within the limits (fixed seed), their FK poses as
// targets, each solved from q = 0 with tolerance 1e-6. Shared by our benchmarks and KDL's.

#include <vector>

#include "mobmanip/detail/random.hpp"
#include "mobmanip/paper_arm.hpp"

namespace mobmanip::bench {

inline constexpr int kTargetCount = 10000;
inline constexpr double kTolerance = 1e-6;

struct TargetSet {
  PaperArm arm;
  std::vector<PaperArm::JointVector> q;  // the configurations
  std::vector<Frame> pose;               // FK of each: reachable 6D targets
};

inline const TargetSet& targets() {
  static const TargetSet set = [] {
    TargetSet s;
    detail::SplitMix64 rng(20261213);
    const auto lo = s.arm.lower_limits(), hi = s.arm.upper_limits();
    for (int k = 0; k < kTargetCount; ++k) {
      PaperArm::JointVector q;
      for (int i = 0; i < 5; ++i) q[i] = rng.uniform(lo[i], hi[i]);
      s.q.push_back(q);
      s.pose.push_back(s.arm.tool_pose(q));
    }
    return s;
  }();
  return set;
}

/// Independent success check used for every solver (ours and KDL's): FK of the answer within 1e-5 of
/// the target position and, when `orientation`, 1e-5 rad of its orientation.
inline bool reaches(const PaperArm& arm, const PaperArm::JointVector& q, const Frame& target, bool orientation) {
  const Frame f = arm.tool_pose(q);
  if ((f.translation - target.translation).norm() > 1e-5) return false;
  if (!orientation) return true;
  const Eigen::Matrix3d d = target.rotation * f.rotation.transpose();
  return std::acos(std::min(1.0, 0.5 * (d.trace() - 1.0))) <= 1e-5;
}

}  // namespace mobmanip::bench
