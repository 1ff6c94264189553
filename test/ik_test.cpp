// Tests of ik.hpp: FK -> IK -> FK round trips for each task and method, statuses, weights, determinism.
#include "mobmanip/ik.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mobmanip/paper_arm.hpp"
#include "test_util.hpp"

namespace {

using Eigen::Vector3d;
using mobmanip::Frame;
using mobmanip::IkMethod;
using mobmanip::IkOptions;
using mobmanip::IkStatus;
using mobmanip::IkTask;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;

struct Case {
  IkTask task;
  IkMethod method;
  double min_success;  // fraction of reachable targets that must converge
};

class IkRoundTrip : public ::testing::TestWithParam<Case> {};

template <class Model>
void round_trip(const Model& model, const Case& c, int n, std::uint64_t seed) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(seed);
  IkOptions o;
  o.task = c.task;
  o.method = c.method;
  int ok = 0;
  for (int k = 0; k < n; ++k) {
    const Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const Frame target = arm.tool_pose(q);
    const auto r = mobmanip::solve_ik(model, target, Q::Zero(), o);
    if (!r.ok()) continue;
    ++ok;
    // the reported solution really is one: FK of it, checked independently of the solver's own errors
    const Frame f = arm.tool_pose(r.q);
    EXPECT_LT((f.translation - target.translation).norm(), 1e-6);
    if (c.task == IkTask::Pose) {
      EXPECT_LT(mobmanip::rotation_log(target.rotation * f.rotation.transpose()).norm(), 1e-6);
    }
    if (c.task == IkTask::PositionAxis) {
      EXPECT_LT(std::acos(std::min(1.0, f.rotation.col(2).dot(target.rotation.col(2)))), 2e-6);
    }
    EXPECT_TRUE(arm.within_limits(r.q, 1e-12));
    EXPECT_LE(r.position_error, 1e-6);
  }
  EXPECT_GE(static_cast<double>(ok) / n, c.min_success);
}

TEST_P(IkRoundTrip, PaperArmClosedFormModel) {
  round_trip(PaperArm(), GetParam(), 3000, 41);
}
TEST_P(IkRoundTrip, GeneralDhChainModel) {
  round_trip(PaperArm().chain(), GetParam(), 1000, 42);
}

INSTANTIATE_TEST_SUITE_P(Tasks, IkRoundTrip,
                         ::testing::Values(Case{IkTask::Position, IkMethod::LevenbergMarquardt, 1.0},
                                           Case{IkTask::PositionAxis, IkMethod::LevenbergMarquardt, 1.0},
                                           Case{IkTask::Pose, IkMethod::LevenbergMarquardt, 0.999},
                                           // plain Newton-Raphson with the pseudo-inverse, as in eq. 13
                                           // corrected: no damping, but restarts; less robust
                                           Case{IkTask::Position, IkMethod::NewtonRaphson, 0.95},
                                           Case{IkTask::Pose, IkMethod::NewtonRaphson, 0.9}));

// Configurations at or near the arm's singularities, each the source of one reachable target. The offset
// from the singular configuration is log-uniform in [1e-12, 1e-2] rad, and exactly 0 for every 7th.
enum class Singularity {
  Stretched,     // q3 = 0 and the last link (l4, l5) in line with the arm: the tool on its reach sphere
  ElbowOnly,     // q3 = 0: upper arm and forearm in line
  VerticalAxis,  // q2 + q3 + q4 = 0: the tool axis parallel to the base axis (roll and yaw aligned)
};

std::vector<Q> near_singular(const PaperArm& arm, Singularity kind, int n, std::uint64_t seed) {
  const auto& p = arm.parameters();
  mobmanip::detail::SplitMix64 rng(seed);
  std::vector<Q> out;
  while (static_cast<int>(out.size()) < n) {
    Q q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    const double d = out.size() % 7 == 0 ? 0.0 : std::pow(10.0, -rng.uniform(2.0, 12.0));
    switch (kind) {
      case Singularity::Stretched:
        q[2] = rng.uniform(-d, d);
        q[3] = -std::atan2(p.l5, p.l4) + rng.uniform(-d, d);  // l4 e(q234) + l5 e(q234 + pi/2) along e(q23)
        break;
      case Singularity::ElbowOnly: q[2] = rng.uniform(-d, d); break;
      case Singularity::VerticalAxis: q[3] = -q[1] - q[2] + rng.uniform(-d, d); break;
    }
    if (arm.within_limits(q)) out.push_back(q);
  }
  return out;
}

// The default Levenberg-Marquardt reaches a tight tolerance on targets whose solution is (near) singular,
// where the Jacobian's smallest singular value vanishes with the distance to the singular configuration.
TEST(IkSingularTest, LevenbergMarquardtReachesATightToleranceNearSingularities) {
  const PaperArm arm;
  constexpr double kTol = 1e-10;
  // FK of the answer is evaluated by the general DH chain, which agrees with the solver's closed form to
  // 1e-14 (rounding); that much is added to the solver's tolerance in the independent check
  constexpr double kFkAgreement = 1e-14;
  const IkTask tasks[] = {IkTask::Position, IkTask::PositionAxis, IkTask::Pose};
  const Singularity kinds[] = {Singularity::Stretched, Singularity::ElbowOnly, Singularity::VerticalAxis};
  for (const IkTask task : tasks) {
    for (const Singularity kind : kinds) {
      IkOptions o;
      o.task = task;
      o.tolerance = kTol;
      const std::vector<Q> qs = near_singular(arm, kind, 300, 61 + static_cast<std::uint64_t>(kind));
      int ok = 0;
      for (const Q& q : qs) {
        const Frame target = arm.tool_pose(q);
        const auto r = mobmanip::solve_ik(arm, target, Q::Zero(), o);
        if (!r.ok()) continue;
        const Frame f = arm.chain().tool_pose(r.q);
        const bool position_ok = (f.translation - target.translation).norm() <= kTol + kFkAgreement;
        double angle = 0.0;
        if (task == IkTask::PositionAxis) {
          angle = std::atan2(f.rotation.col(2).cross(target.rotation.col(2)).norm(),
                             f.rotation.col(2).dot(target.rotation.col(2)));
        } else if (task == IkTask::Pose) {
          angle = Eigen::AngleAxisd(target.rotation * f.rotation.transpose()).angle();
        }
        EXPECT_TRUE(position_ok && angle <= kTol + kFkAgreement) << q.transpose();
        ok += position_ok && angle <= kTol + kFkAgreement && arm.within_limits(r.q);
      }
      EXPECT_GE(static_cast<double>(ok) / static_cast<double>(qs.size()), 0.99)
          << "task " << static_cast<int>(task) << ", singularity " << static_cast<int>(kind);
    }
  }
}

TEST(IkStatusTest, BeyondTheReachSphereIsUnreachable) {
  const PaperArm arm;
  IkOptions o;
  o.task = IkTask::Position;
  const auto r = mobmanip::solve_ik(arm, mobmanip::position_target(Vector3d(1.5, 0.0, 0.2)), Q::Zero(), o);
  EXPECT_EQ(r.status, IkStatus::Unreachable);
  EXPECT_STREQ(mobmanip::to_string(r.status), "unreachable");
  EXPECT_GT(r.position_error, 0.4);
}

// Inside the reach sphere, but with the tool axis tilted out of the arm plane: no 5-DOF arm reaches it.
Frame inconsistent_pose(const PaperArm& arm) {
  Q q;
  q << 0.2, 0.5, -0.8, 0.4, 0.1;
  Frame t = arm.tool_pose(q);
  t.rotation = Eigen::AngleAxisd(0.5, t.rotation.col(0)).toRotationMatrix() * t.rotation;
  return t;
}

TEST(IkStatusTest, BelowTheBaseBeyondTheShoulderSphereIsUnreachable) {
  // (0, 0, -0.85) is within 1 m of the base but 1.0 m from the shoulder, beyond l2 + l3 + |(l4, l5)|
  const PaperArm arm;
  IkOptions o;
  o.task = IkTask::Position;
  const auto r = mobmanip::solve_ik(arm, mobmanip::position_target(Vector3d(0, 0, -0.85)), Q::Zero(), o);
  EXPECT_EQ(r.status, IkStatus::Unreachable);
  EXPECT_EQ(r.attempts, 0);
}

TEST(IkStatusTest, InconsistentPoseIsNotConverged) {
  const PaperArm arm;
  const Frame t = inconsistent_pose(arm);
  IkOptions o;
  o.max_attempts = 10;
  const auto r = mobmanip::solve_ik(arm, t, Q::Zero(), o);
  // every attempt stops in a local minimum long before its 30-iteration budget
  EXPECT_EQ(r.status, IkStatus::Stalled) << to_string(r.status);
  EXPECT_LT(r.iterations, 10 * o.max_iterations);
  EXPECT_GT(r.orientation_error, 0.1);
  EXPECT_TRUE(r.q.allFinite());
  EXPECT_EQ(r.attempts, 10);
}

TEST(IkStatusTest, NonFiniteInputIsInvalid) {
  const PaperArm arm;
  const Frame good = arm.tool_pose(Q::Constant(0.3));
  Frame nan_target = good;
  nan_target.translation.x() = NAN;
  EXPECT_EQ(mobmanip::solve_ik(arm, nan_target, Q::Zero()).status, IkStatus::InvalidInput);
  Frame inf_rot = good;
  inf_rot.rotation(1, 1) = INFINITY;
  EXPECT_EQ(mobmanip::solve_ik(arm, inf_rot, Q::Zero()).status, IkStatus::InvalidInput);
  Q seed = Q::Zero();
  seed[2] = NAN;
  EXPECT_EQ(mobmanip::solve_ik(arm, good, seed).status, IkStatus::InvalidInput);
  IkOptions o;
  o.tolerance = -1;
  EXPECT_EQ(mobmanip::solve_ik(arm, good, Q::Zero(), o).status, IkStatus::InvalidInput);
  o = IkOptions{};
  o.weights[2] = NAN;
  EXPECT_EQ(mobmanip::solve_ik(arm, good, Q::Zero(), o).status, IkStatus::InvalidInput);
  for (const double bad : {-0.1, 1.5, double(NAN)}) {
    o = IkOptions{};
    o.early_abandon = bad;
    EXPECT_EQ(mobmanip::solve_ik(arm, good, Q::Zero(), o).status, IkStatus::InvalidInput) << bad;
  }
  // a target whose rotation is not a rotation
  Frame skew = good;
  skew.rotation(0, 1) += 0.1;
  EXPECT_EQ(mobmanip::solve_ik(arm, skew, Q::Zero()).status, IkStatus::InvalidInput);
  Frame mirror = good;
  mirror.rotation.col(2) *= -1.0;
  EXPECT_EQ(mobmanip::solve_ik(arm, mirror, Q::Zero()).status, IkStatus::InvalidInput);
  Frame scaled = good;
  scaled.rotation *= 3.0;
  EXPECT_EQ(mobmanip::solve_ik(arm, scaled, Q::Zero()).status, IkStatus::InvalidInput);
  // nothing weighted: nothing to solve
  o = IkOptions{};
  o.weights.setZero();
  EXPECT_EQ(mobmanip::solve_ik(arm, good, Q::Zero(), o).status, IkStatus::InvalidInput);
  o = IkOptions{};
  o.task = IkTask::Position;
  o.weights << 0, 0, 0, 1, 1, 1;  // the position task ignores the orientation rows: none left
  EXPECT_EQ(mobmanip::solve_ik(arm, good, Q::Zero(), o).status, IkStatus::InvalidInput);
  // an infinite rotation is irrelevant to the position task
  o = IkOptions{};
  o.task = IkTask::Position;
  EXPECT_EQ(mobmanip::solve_ik(arm, inf_rot, Q::Zero(), o).status, IkStatus::Converged);
}

TEST(IkStatusTest, TimeBudgetEndsTheSearch) {
  const PaperArm arm;
  const Frame t = inconsistent_pose(arm);
  IkOptions o;
  o.max_attempts = 1000000;
  o.time_budget_s = 0.02;
  const auto r = mobmanip::solve_ik(arm, t, Q::Zero(), o);
  EXPECT_EQ(r.status, IkStatus::Timeout);
  EXPECT_LT(r.attempts, 1000000);
}

TEST(IkOptionsTest, LimitsCanBeLifted) {
  // a target reachable only with q2 beyond its 2.6 rad limit (arm folded back over itself)
  const PaperArm arm;
  Q q;
  q << 0.0, 2.9, -0.4, 0.2, 0.0;
  IkOptions o;
  o.task = IkTask::Pose;
  o.max_attempts = 20;
  const Frame t = arm.tool_pose(q);
  const auto limited = mobmanip::solve_ik(arm, t, q, o);
  EXPECT_TRUE(arm.within_limits(limited.q));
  o.enforce_limits = false;
  const auto free = mobmanip::solve_ik(arm, t, q, o);
  ASSERT_TRUE(free.ok());
  EXPECT_LT((free.q - q).norm(), 1e-6);  // seeded at the answer, it stays there
}

TEST(IkOptionsTest, ZeroWeightRowsAreIgnored) {
  // weight 0 on z: any z is accepted, x and y are matched
  const PaperArm arm;
  IkOptions o;
  o.task = IkTask::Position;
  o.weights << 1, 1, 0, 0, 0, 0;
  const Vector3d target(0.4, 0.2, 5.0);  // z far out of reach, x-y reachable
  const Frame t = mobmanip::position_target(target);
  // the reach check uses the full point only when every position row is weighted
  const auto r = mobmanip::solve_ik(arm, t, Q::Zero(), o);
  ASSERT_EQ(r.status, IkStatus::Converged) << to_string(r.status);
  const Vector3d p = arm.tool_position(r.q);
  EXPECT_NEAR(p.x(), 0.4, 1e-6);
  EXPECT_NEAR(p.y(), 0.2, 1e-6);
}

TEST(IkOptionsTest, SameSeedSameAnswer) {
  const PaperArm arm;
  Q q;
  q << -2.0, 2.2, -2.4, 1.9, 0.0;
  const Frame t = arm.tool_pose(q);
  IkOptions o;
  const auto a = mobmanip::solve_ik(arm, t, Q::Zero(), o), b = mobmanip::solve_ik(arm, t, Q::Zero(), o);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ((a.q - b.q).norm(), 0.0);
}

TEST(IkOptionsTest, StepLimitBoundsEveryIteration) {
  // with one attempt of one iteration, no joint moves more than max_step
  const PaperArm arm;
  Q q;
  q << 1.5, 1.0, -1.5, 1.0, 0.5;
  IkOptions o;
  o.max_step = 0.05;
  o.max_iterations = 1;
  o.max_attempts = 1;
  const auto r = mobmanip::solve_ik(arm, arm.tool_pose(q), Q::Zero(), o);
  EXPECT_LE(r.q.cwiseAbs().maxCoeff(), 0.05 + 1e-15);
}

TEST(IkOptionsTest, EarlyAbandonEndsAnAttemptThatIsSlowAfterThreeIterations) {
  // from the stretched arm the first attempt to this target takes more than 3 iterations; its cost after 3 is
  // well above 1e-12 of its start, so with early_abandon = 1e-12 the attempt ends there, stalled, with the
  // best of its 3 iterations; with early_abandon = 1 (the cost must not have risen) or 0 (off) it goes on
  const PaperArm arm;
  Q q;
  q << 1.5, 1.0, -1.5, 1.0, 0.5;
  const Frame target = arm.tool_pose(q);
  IkOptions o;
  o.max_attempts = 1;
  const auto full = mobmanip::solve_ik(arm, target, Q::Zero(), o);
  ASSERT_GT(full.iterations, 3);
  o.early_abandon = 1e-12;
  const auto cut = mobmanip::solve_ik(arm, target, Q::Zero(), o);
  EXPECT_EQ(cut.status, IkStatus::Stalled);
  EXPECT_EQ(cut.iterations, 3);
  EXPECT_GT(cut.position_error, o.tolerance);
  o.early_abandon = 1.0;
  const auto kept = mobmanip::solve_ik(arm, target, Q::Zero(), o);
  EXPECT_EQ(kept.iterations, full.iterations);
  EXPECT_EQ(kept.status, full.status);
}

}  // namespace
