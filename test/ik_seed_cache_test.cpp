// Tests of ik_seed_cache.hpp: cached solves reach random targets (a DhChain<5> and a JointChain), the
// statuses are solve_ik's, the answer is deterministic, an empty cache is plain solve_ik, and the lookup
// returns the nearest entries by the documented distance.
#include "mobmanip/ik_seed_cache.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mobmanip/joint_chain.hpp"
#include "mobmanip/paper_arm.hpp"
#include "test_util.hpp"

namespace {

using mobmanip::Frame;
using mobmanip::IkOptions;
using mobmanip::IkSeedCache;
using mobmanip::IkStatus;
using mobmanip::IkTask;
using mobmanip::JointChain;

using Dh5 = mobmanip::DhChain<5>;

const Dh5& paper_chain() {
  static const Dh5 chain = mobmanip::PaperArm{}.chain();
  return chain;
}

// A six-joint chain beyond DH: a tilted axis, offset origins, a prismatic joint and a fixed joint.
JointChain general_chain() {
  struct Row {
    mobmanip::JointType type;
    Eigen::Vector3d axis, offset;
  };
  const Row rows[] = {
      {mobmanip::JointType::Revolute, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.0, 0.0, 0.1)},
      {mobmanip::JointType::Revolute, Eigen::Vector3d::UnitY(), Eigen::Vector3d(0.0, 0.05, 0.3)},
      {mobmanip::JointType::Fixed, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.3, 0.0, 0.0)},
      {mobmanip::JointType::Revolute, Eigen::Vector3d::UnitY(), Eigen::Vector3d::Zero()},
      {mobmanip::JointType::Prismatic, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()},
      {mobmanip::JointType::Revolute, Eigen::Vector3d(0.0, 0.6, 0.8), Eigen::Vector3d(0.1, 0.0, 0.0)},
      {mobmanip::JointType::Revolute, Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero()},
  };
  std::vector<mobmanip::ChainJoint> joints;
  for (const Row& row : rows) {
    mobmanip::ChainJoint j;
    j.type = row.type;
    j.axis = row.axis;
    j.origin.translation = row.offset;
    j.lower = row.type == mobmanip::JointType::Prismatic ? 0.0 : -2.5;  // m, rad
    j.upper = row.type == mobmanip::JointType::Prismatic ? 0.2 : 2.5;
    joints.push_back(j);
  }
  Frame tool;
  tool.translation << 0.08, 0.0, 0.02;
  return JointChain(joints, Frame{}, tool);
}

// A uniformly random configuration within the model's limits.
template <class Model>
typename Model::JointVector random_configuration(const Model& model, mobmanip::detail::SplitMix64& rng) {
  const auto lo = model.lower_limits(), hi = model.upper_limits();
  typename Model::JointVector q(lo.size());
  for (Eigen::Index i = 0; i < lo.size(); ++i) q[i] = rng.uniform(lo[i], hi[i]);
  return q;
}

// FK of the answer against the target, independently of the solver's own errors (m and rad).
template <class Model>
void expect_reaches(const Model& model, const typename Model::JointVector& q, const Frame& target, double tol) {
  const Frame f = model.tool_pose(q);
  EXPECT_LE((f.translation - target.translation).norm(), tol);
  EXPECT_LE(mobmanip::rotation_log(target.rotation * f.rotation.transpose()).norm(), tol);
}

// Solves `n` reachable random pose targets through a cache and plainly, from q = 0: every converged answer
// reaches its target, and the cache converges at least as often as solve_ik (and on `min_success` of them).
template <class Model>
void cached_round_trip(const Model& model, int n, std::uint64_t seed, double min_success) {
  const IkSeedCache<Model> cache(model);
  mobmanip::detail::SplitMix64 rng(seed);
  const auto zero = Model::JointVector::Zero(model.lower_limits().size());
  IkOptions o;
  o.tolerance = 1e-8;
  int cached_ok = 0, plain_ok = 0;
  for (int k = 0; k < n; ++k) {
    const Frame target = model.tool_pose(random_configuration(model, rng));
    const auto r = cache.solve(target, zero, o);
    plain_ok += mobmanip::solve_ik(model, target, zero, o).ok();
    EXPECT_GE(r.attempts, 1);
    if (!r.ok()) continue;
    ++cached_ok;
    expect_reaches(model, r.q, target, 1e-8);
    EXPECT_TRUE((r.q.array() >= model.lower_limits().array()).all() &&
                (r.q.array() <= model.upper_limits().array()).all());
  }
  EXPECT_GE(cached_ok, plain_ok);
  EXPECT_GE(cached_ok, min_success * n);
}

TEST(IkSeedCache, ReachesRandomTargetsOfADhChain) {
  cached_round_trip(paper_chain(), 300, 101, 1.0);
}

TEST(IkSeedCache, ReachesRandomTargetsOfAJointChain) {
  cached_round_trip(general_chain(), 300, 102, 0.99);
}

TEST(IkSeedCache, FewerIterationsThanFromAFixedSeed) {
  // the point of the cache: from the nearest cached configurations the same targets take fewer iterations
  const Dh5& chain = paper_chain();
  const IkSeedCache<Dh5> cache(chain);
  mobmanip::detail::SplitMix64 rng(103);
  long cached = 0, plain = 0;
  for (int k = 0; k < 300; ++k) {
    const Frame target = chain.tool_pose(random_configuration(chain, rng));
    cached += cache.solve(target, Dh5::JointVector::Zero()).iterations;
    plain += mobmanip::solve_ik(chain, target, Dh5::JointVector::Zero()).iterations;
  }
  EXPECT_LT(cached, plain);
}

TEST(IkSeedCache, UnreachableTargetsHaveSolveIksStatus) {
  const Dh5& chain = paper_chain();
  const IkSeedCache<Dh5> cache(chain);
  // beyond the reach sphere
  Frame far;
  far.translation << 1.5, 0.0, 0.2;
  EXPECT_EQ(cache.solve(far, Dh5::JointVector::Zero()).status, IkStatus::Unreachable);
  // inside it, but the tool axis tilted out of the arm plane: no 5-DOF arm of this family reaches it
  Dh5::JointVector q;
  q << 0.2, 0.5, -0.8, 0.4, 0.1;
  Frame tilted = chain.tool_pose(q);
  tilted.rotation = Eigen::AngleAxisd(0.5, tilted.rotation.col(0)).toRotationMatrix() * tilted.rotation;
  IkOptions o;
  o.max_attempts = 10;
  const auto plain = mobmanip::solve_ik(chain, tilted, Dh5::JointVector::Zero(), o);
  const auto cached = cache.solve(tilted, Dh5::JointVector::Zero(), o);
  EXPECT_EQ(plain.status, IkStatus::Stalled);
  EXPECT_EQ(cached.status, plain.status);
  EXPECT_GT(cached.orientation_error, 0.1);
  EXPECT_EQ(cached.attempts, plain.attempts + IkSeedCache<Dh5>::kMaxSeeds);  // every cached seed, then the fallback
}

TEST(IkSeedCache, SameCacheSameAnswer) {
  const JointChain chain = general_chain();
  const IkSeedCache<JointChain> a(chain), b(chain);
  mobmanip::detail::SplitMix64 rng(104);
  const auto zero = JointChain::JointVector::Zero(chain.dof());
  for (int k = 0; k < 20; ++k) {
    const Frame target = chain.tool_pose(random_configuration(chain, rng));
    const auto r1 = a.solve(target, zero), r2 = a.solve(target, zero), r3 = b.solve(target, zero);
    EXPECT_EQ(r1.q, r2.q);
    EXPECT_EQ(r1.q, r3.q);
    EXPECT_EQ(r1.iterations, r3.iterations);
  }
}

TEST(IkSeedCache, NonFiniteInputIsInvalid) {
  const Dh5& chain = paper_chain();
  const IkSeedCache<Dh5> cache(chain);
  const Frame good = chain.tool_pose(Dh5::JointVector::Constant(0.3));
  Frame nan_target = good;
  nan_target.translation.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cache.solve(nan_target, Dh5::JointVector::Zero()).status, IkStatus::InvalidInput);
  Frame nan_rotation = good;
  nan_rotation.rotation(0, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(cache.solve(nan_rotation, Dh5::JointVector::Zero()).status, IkStatus::InvalidInput);
  Dh5::JointVector seed = Dh5::JointVector::Zero();
  seed[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(cache.solve(good, seed).status, IkStatus::InvalidInput);
  // a position task ignores the rotation, NaN or not
  IkOptions o;
  o.task = IkTask::Position;
  EXPECT_EQ(cache.solve(nan_rotation, Dh5::JointVector::Zero(), o).status, IkStatus::Converged);
}

TEST(IkSeedCache, EmptyCacheIsPlainSolveIk) {
  const JointChain chain = general_chain();
  const IkSeedCache<JointChain> empty(chain, 0);
  EXPECT_EQ(empty.size(), 0u);
  mobmanip::detail::SplitMix64 rng(105);
  const auto zero = JointChain::JointVector::Zero(chain.dof());
  for (int k = 0; k < 20; ++k) {
    const Frame target = chain.tool_pose(random_configuration(chain, rng));
    const auto cached = empty.solve(target, zero), plain = mobmanip::solve_ik(chain, target, zero);
    EXPECT_EQ(cached.status, plain.status);
    EXPECT_EQ(cached.q, plain.q);
    EXPECT_EQ(cached.iterations, plain.iterations);
    EXPECT_EQ(cached.attempts, plain.attempts);
  }
}

// The documented distance, from the rotation angle: |p - p_i|^2 + (w 2 sin(theta / 2))^2.
double pose_distance(const Frame& a, const Frame& b, double w) {
  const double theta = mobmanip::rotation_log(a.rotation * b.rotation.transpose()).norm();
  const double chord = 2.0 * w * std::sin(0.5 * theta);
  return (a.translation - b.translation).squaredNorm() + chord * chord;
}

TEST(IkSeedCache, NearestAreTheNearestByTheDocumentedDistance) {
  const Dh5& chain = paper_chain();
  const IkSeedCache<Dh5> cache(chain, 200, 0.3);
  mobmanip::detail::SplitMix64 rng(106);
  for (int k = 0; k < 50; ++k) {
    const Frame target = chain.tool_pose(random_configuration(chain, rng));
    std::vector<double> all;
    for (std::size_t i = 0; i < cache.size(); ++i) {
      all.push_back(pose_distance(target, chain.tool_pose(cache.configuration(i)), 0.3));
    }
    std::vector<double> sorted = all;
    std::sort(sorted.begin(), sorted.end());
    std::array<std::size_t, IkSeedCache<Dh5>::kMaxSeeds> index;
    ASSERT_EQ(cache.nearest(target, IkTask::Pose, 5, index), 5);
    for (int j = 0; j < 5; ++j) {
      // single precision inside the lookup: the distances agree to its rounding
      EXPECT_NEAR(all[index[static_cast<std::size_t>(j)]], sorted[static_cast<std::size_t>(j)], 1e-6) << j;
    }
  }
}

TEST(IkSeedCache, ConfigurationsSpreadEvenlyOverTheLimits) {
  // 256 points of a low-discrepancy sequence: in each joint's range, every eighth holds 32 of them to within
  // 4 (random draws would be off by about 5.3 in a typical eighth)
  const JointChain chain = general_chain();
  const IkSeedCache<JointChain> cache(chain, 256);
  ASSERT_EQ(cache.size(), 256u);
  const auto lo = chain.lower_limits(), hi = chain.upper_limits();
  for (int i = 0; i < chain.dof(); ++i) {
    int bins[8] = {};
    for (std::size_t k = 0; k < cache.size(); ++k) {
      const double u = (cache.configuration(k)[i] - lo[i]) / (hi[i] - lo[i]);
      ASSERT_TRUE(u >= 0.0 && u <= 1.0) << i;
      ++bins[std::min(7, static_cast<int>(8.0 * u))];
    }
    for (int b = 0; b < 8; ++b) EXPECT_NEAR(bins[b], 32, 4) << "joint " << i << " eighth " << b;
  }
}

}  // namespace
