// Tests of cartesian_line_search.hpp: on random segments, the planner finds a path whenever an exhaustive
// search written here finds one, the path is on the line and within the limits, and no path is a failure
// with a reason.
#include "mobmanip/cartesian_line_search.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <map>

#include "line_test_util.hpp"
#include "mobmanip/analytic_ik.hpp"
#include "mobmanip/paper_arm.hpp"
#include "test_util.hpp"

namespace {

using Eigen::Vector3d;
using mobmanip::CartesianLineOptions;
using mobmanip::CartesianLineStatus;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;
using mobmanip::test::line_start_configuration;

// The exhaustive reference: at every sample, every closed-form solution on a fine grid of approach pitches
// (kFinePitches over the circle, from 0), q5 at the start's; a sample's configuration is reachable when
// some reachable configuration of the sample before is within max_step on every joint. Pairs are found
// through a grid of cells max_step wide on (q1, q4): two configurations in cells that are not neighbours
// differ by more than max_step on q1 or q4.
constexpr int kFinePitches = 720;

struct Exhaustive {
  bool every_sample_solvable = true;
  bool path = false;
  int stopped_at = -1;  // the first sample with no reachable configuration
};

std::vector<Q> fine_solutions(const PaperArm& arm, const Vector3d& p, double roll) {
  std::vector<Q> out;
  for (int i = 0; i < kFinePitches; ++i) {
    const auto s = mobmanip::solve_position_pitch(arm, p, 2.0 * mobmanip::kPi * i / kFinePitches, roll, 0.0);
    for (int c = 0; c < s.count; ++c) {
      Q q = s.q[static_cast<std::size_t>(c)];
      q[4] = roll;
      out.push_back(q);
    }
  }
  return out;
}

Exhaustive exhaustive_search(const PaperArm& arm, const Q& q0, const Vector3d& goal, int intervals, double max_step) {
  const Vector3d p0 = arm.tool_position(q0);
  std::vector<Q> reached{q0};
  Exhaustive e;
  for (int k = 1; k <= intervals; ++k) {
    const std::vector<Q> all = fine_solutions(arm, p0 + double(k) / intervals * (goal - p0), q0[4]);
    if (all.empty()) e.every_sample_solvable = false;
    std::map<std::pair<int, int>, std::vector<const Q*>> cells;
    const auto cell = [&](const Q& q) {
      return std::make_pair(int(std::floor(q[0] / max_step)), int(std::floor(q[3] / max_step)));
    };
    for (const Q& q : reached) cells[cell(q)].push_back(&q);
    std::vector<Q> next;
    for (const Q& q : all) {
      const auto c = cell(q);
      bool linked = false;
      for (int a = -1; a <= 1 && !linked; ++a) {
        for (int b = -1; b <= 1 && !linked; ++b) {
          const auto it = cells.find({c.first + a, c.second + b});
          if (it == cells.end()) continue;
          for (const Q* r : it->second) {
            if ((q - *r).cwiseAbs().maxCoeff() <= max_step) {
              linked = true;
              break;
            }
          }
        }
      }
      if (linked) next.push_back(q);
    }
    if (next.empty() && e.stopped_at < 0) e.stopped_at = k;
    reached = next.empty() ? reached : next;  // keep going to learn whether every sample is solvable
    if (e.stopped_at > 0 && !e.every_sample_solvable) break;
  }
  e.path = e.stopped_at < 0;
  return e;
}

// Largest distance of the tool from the segment at the planned samples (FK here, not the planner's).
double deviation(const PaperArm& arm, const mobmanip::CartesianLine<5>& line, const Vector3d& p0,
                 const Vector3d& goal) {
  double worst = line.samples.empty() ? HUGE_VAL : 0.0;
  for (const auto& s : line.samples) {
    worst = std::max(worst, mobmanip::distance_to_segment(arm.tool_position(s.q), p0, goal));
  }
  return worst;
}

// What the planner did on a set of segments, against the exhaustive reference.
struct Tally {
  int drawn = 0;  // segments drawn, solvable or not
  int segments = 0, with_path = 0, planned = 0, old_planned = 0, near_axis = 0, by_midpoints = 0;
  std::map<std::string, int> reasons;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

// One segment from q0's tool point to `goal`: false (nothing counted) when a sample has no in-limits
// solution; else the planner must plan it exactly when the reference finds a path, on the line, within the
// limits and the velocity limits, and otherwise fail with the sample and joint that stop it.
bool check_segment(const PaperArm& arm, const Q& q0, const Vector3d& goal, Tally& t) {
  const CartesianLineOptions o;
  const Q vmax(1.5, 1.5, 1.5, 2.0, 2.0);
  const Vector3d p0 = arm.tool_position(q0);
  const int intervals = mobmanip::detail::line_intervals((goal - p0).norm(), o.spacing);
  Exhaustive e = exhaustive_search(arm, q0, goal, intervals, o.max_joint_jump);
  if (!e.every_sample_solvable) return false;
  const Vector3d flat0(p0.x(), p0.y(), 0.0), flat1(goal.x(), goal.y(), 0.0);
  t.near_axis += mobmanip::distance_to_segment(Vector3d::Zero(), flat0, flat1) < 0.01 ? 1 : 0;
  if (e.path) {
    // the tool follows the line between the samples too: the same search through the midpoints as well
    // (near the base axis a step within max_joint_jump can join the front and back shoulders while the
    // tool, between the samples, leaves the line; through the midpoint the arm plane must turn with it)
    const Exhaustive fine = exhaustive_search(arm, q0, goal, 2 * intervals, o.max_joint_jump);
    if (!fine.path) {
      e.path = false;
      e.stopped_at = (fine.stopped_at + 1) / 2;
      ++t.by_midpoints;
    }
  }
  const int segment = ++t.segments;
  const auto line = mobmanip::plan_cartesian_line_search(arm, q0, goal, vmax, o);
  t.old_planned += mobmanip::plan_cartesian_line(arm, q0, goal, vmax, o).ok() ? 1 : 0;
  if (!e.path) {
    // no path at the sampling resolution: a failure, with the sample and the joint that stopped it
    EXPECT_FALSE(line.ok()) << "segment " << segment << ": a path the exhaustive search did not find";
    EXPECT_TRUE(line.status == CartesianLineStatus::NoPath || line.status == CartesianLineStatus::OutOfLimits)
        << to_string(line.status);
    EXPECT_GE(line.failed_sample, 1);
    EXPECT_LE(line.failed_sample, e.stopped_at) << "stopped later than the exhaustive search";
    EXPECT_GE(line.failed_joint, 0);
    EXPECT_LT(line.failed_joint, 5);
    ++t.reasons[to_string(line.status)];
    return true;
  }
  ++t.with_path;
  EXPECT_TRUE(line.ok()) << "segment " << segment << ": " << to_string(line.status) << " at sample "
                         << line.failed_sample << " of " << intervals << ", joint " << line.failed_joint;
  if (!line.ok()) return true;
  ++t.planned;
  EXPECT_LT((line.samples.front().q - q0).norm(), 1e-15);
  EXPECT_LT((line.samples.back().actual - goal).norm(), 1e-8);
  EXPECT_LE(deviation(arm, line, p0, goal), 1e-5) << "segment " << segment;
  CartesianLineOptions fine = o;  // the same path at four times the output rate: points between the samples
  fine.dt = o.dt / 4;
  EXPECT_LE(deviation(arm, mobmanip::plan_cartesian_line_search(arm, q0, goal, vmax, fine), p0, goal), 1e-5)
      << "segment " << segment << " between samples";
  for (std::size_t n = 0; n < line.samples.size(); ++n) {
    EXPECT_TRUE(arm.within_limits(line.samples[n].q, 1e-12)) << "segment " << segment;
    if (n + 1 == line.samples.size()) break;
    const double h = line.samples[n + 1].time - line.samples[n].time;
    const Q rate = (line.samples[n + 1].q - line.samples[n].q) / h;
    EXPECT_TRUE((rate.cwiseAbs().array() <= vmax.array() * (1 + 1e-9)).all()) << "segment " << segment;
  }
  return true;
}

void print(const char* what, const Tally& t) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t.start).count();
  std::printf(
      "%s: %d segments (%d drawn, %d within 1 cm of the base axis): %d with a path (exhaustive search; %d more "
      "without one through the midpoints), planned %d (continuation: %d); no path: %d no_path, %d out_of_limits; "
      "%.1f s\n",
      what, t.segments, t.drawn, t.near_axis, t.with_path, t.by_midpoints, t.planned, t.old_planned,
      t.reasons.count("no_path") ? t.reasons.at("no_path") : 0,
      t.reasons.count("out_of_limits") ? t.reasons.at("out_of_limits") : 0, seconds);
}

TEST(CartesianLineSearch, PlansEveryRandomSegmentThatHasAPath) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(20261218);
  Tally t;
  while (t.segments < 200) {
    ++t.drawn;
    const Q q0 = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    Vector3d u(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    if (u.norm() < 0.1 || u.norm() > 1.0) continue;
    check_segment(arm, q0, arm.tool_position(q0) + rng.uniform(0.05, 0.4) * u.normalized(), t);
  }
  print("random", t);
  EXPECT_EQ(t.planned, t.with_path);
  EXPECT_GT(t.with_path, t.old_planned);  // not vacuous: the set holds segments continuation cannot plan
  EXPECT_LT(t.with_path, t.segments);     // and segments without a path
}

// Segments that pass the base axis (in plan view) at 0 to 1 cm, roughly level: there the arm plane turns
// by nearly pi within a few samples, and a path exists only where the turn fits the joint-step limit (or
// the line meets the axis); the planner plans exactly those.
TEST(CartesianLineSearch, PlansTheSegmentsPassingTheBaseAxisThatHaveAPath) {
  const PaperArm arm;
  mobmanip::detail::SplitMix64 rng(20261222);
  Tally t;
  while (t.segments < 40 && t.drawn < 4000) {
    ++t.drawn;
    const double miss = rng.uniform(0.0, 0.01), azimuth = rng.uniform(-mobmanip::kPi, mobmanip::kPi);
    const Vector3d radial(std::cos(azimuth), std::sin(azimuth), 0.0), along(-radial.y(), radial.x(), 0.0);
    const Vector3d closest = miss * radial + Vector3d(0.0, 0.0, rng.uniform(0.2, 0.6));
    const Vector3d dir = (along + Vector3d(0.0, 0.0, rng.uniform(-0.3, 0.3))).normalized();
    const Vector3d p0 = closest - rng.uniform(0.03, 0.2) * dir, goal = closest + rng.uniform(0.03, 0.2) * dir;
    // a start configuration at p0: a closed-form solution within the limits, at a random approach pitch
    const auto s = mobmanip::solve_position_pitch(arm, p0, rng.uniform(-mobmanip::kPi, mobmanip::kPi), 0.0, 0.0);
    if (s.count == 0) continue;
    check_segment(arm, s.q[static_cast<std::size_t>(rng.next() % static_cast<std::uint64_t>(s.count))], goal, t);
  }
  print("near the base axis", t);
  ASSERT_EQ(t.segments, 40);
  EXPECT_EQ(t.near_axis, t.segments);
  EXPECT_EQ(t.planned, t.with_path);
  EXPECT_GT(t.with_path, 0);           // not vacuous: some have a path
  EXPECT_LT(t.with_path, t.segments);  // and some have none
}

TEST(CartesianLineSearch, Fig12LineAlongY) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
  const Vector3d p0 = arm.tool_position(q0), goal = p0 + Vector3d(0, 0.4, 0);
  const auto line = mobmanip::plan_cartesian_line_search(arm, q0, goal, Q::Constant(1.0));
  ASSERT_TRUE(line.ok()) << to_string(line.status);
  EXPECT_LT(line.max_deviation, 1e-5);
  EXPECT_LT((line.samples.back().actual - goal).norm(), 1e-8);
}

// The azimuth q1 limited to +-0.3 rad: a line along Y at x = 0.5 m turns the arm plane past the limit at
// y = 0.5 tan 0.3, and the back shoulder (q1 = azimuth - pi) is out of the limits all along, so the first
// sample beyond that point is OutOfLimits on joint 0.
TEST(CartesianLineSearch, ReportsTheSampleAndTheJointOfALimit) {
  mobmanip::PaperArmParameters prm;
  prm.lower[0] = -0.3;
  prm.upper[0] = 0.3;
  const PaperArm arm(prm);
  Q q0;
  q0 << 0.0, 0.6, -1.2, 0.3, 0.0;
  const Vector3d p0 = arm.tool_position(q0);
  ASSERT_NEAR(p0.y(), 0.0, 1e-12);
  const Vector3d goal = p0 + Vector3d(0, 0.4, 0);
  const CartesianLineOptions o;
  const int intervals = mobmanip::detail::line_intervals(0.4, o.spacing);
  int first = -1;  // predicted: the first sample whose azimuth exceeds 0.3 rad
  for (int k = 1; k <= intervals && first < 0; ++k) {
    if (std::atan2(0.4 * k / intervals, p0.x()) > 0.3) first = k;
  }
  ASSERT_GT(first, 1);
  const auto line = mobmanip::plan_cartesian_line_search(arm, q0, goal, Q::Constant(1.0), o);
  EXPECT_EQ(line.status, CartesianLineStatus::OutOfLimits) << to_string(line.status);
  EXPECT_STREQ(to_string(line.status), "out_of_limits");
  EXPECT_EQ(line.failed_sample, first);
  EXPECT_EQ(line.failed_joint, 0);
  EXPECT_DOUBLE_EQ(line.failed_at, (first - 1.0) / intervals);
  EXPECT_TRUE(line.samples.empty());
}

// The line x = 3 cm passes the base axis: the arm plane's azimuth q1 is the tool's (or that + pi on the
// back shoulder), whatever the pitch or elbow, so it turns by the azimuth step between samples, which
// the geometry gives. With max_joint_jump 0.03 rad no path exists from the first sample whose azimuth
// step exceeds it: NoPath there, on joint 0; with the default 0.25 rad the line plans.
TEST(CartesianLineSearch, ReportsTheSampleAndTheJointOfATooLargeStep) {
  const PaperArm arm;
  Q q_start;
  q_start << 0.0, 1.9, -1.2, -0.6, 0.0;  // raised and bent: the tool in front of the base axis
  const double r = arm.tool_position(q_start).x(), x0 = 0.03;
  q_start[0] = -std::acos(x0 / r);  // turned so that the tool is at (x0, -sqrt(r^2 - x0^2))
  const Vector3d start = arm.tool_position(q_start);
  ASSERT_NEAR(start.x(), x0, 1e-12);
  const Vector3d goal(x0, -start.y(), start.z());
  CartesianLineOptions o;
  o.max_joint_jump = 0.03;
  const int intervals = mobmanip::detail::line_intervals((goal - start).norm(), o.spacing);
  double margin = HUGE_VAL;
  const int first = mobmanip::test::first_azimuth_step_over(start, goal, intervals, o.max_joint_jump, margin);
  ASSERT_GT(first, 1);
  ASSERT_GT(margin, 1e-4);
  const auto line = mobmanip::plan_cartesian_line_search(arm, q_start, goal, Q::Constant(1.0), o);
  EXPECT_EQ(line.status, CartesianLineStatus::NoPath) << to_string(line.status);
  EXPECT_STREQ(to_string(line.status), "no_path");
  EXPECT_EQ(line.failed_sample, first);
  EXPECT_EQ(line.failed_joint, 0);
  const auto ok = mobmanip::plan_cartesian_line_search(arm, q_start, goal, Q::Constant(1.0));
  ASSERT_TRUE(ok.ok()) << to_string(ok.status);
  EXPECT_LE(ok.max_deviation, 1e-5);
}

TEST(CartesianLineSearch, UnreachableGoalStopsWhereTheWorkspaceEnds) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
  const Vector3d p0 = arm.tool_position(q0), goal = p0 + Vector3d(0, 3.0, 0);
  const CartesianLineOptions o;
  const auto line = mobmanip::plan_cartesian_line_search(arm, q0, goal, Q::Constant(1.0), o);
  EXPECT_EQ(line.status, CartesianLineStatus::IkFailed) << to_string(line.status);
  const int intervals = mobmanip::detail::line_intervals(3.0, o.spacing);
  ASSERT_GT(line.failed_sample, 1);
  // the sample it stopped at is beyond the reach sphere (to within the 5 deg pitch grid), the one before
  // within it
  const auto at = [&](int k) { return p0 + double(k) / intervals * (goal - p0); };
  EXPECT_GT((at(line.failed_sample) - arm.reach_centre()).norm(), arm.reach_bound() - 0.01);
  EXPECT_LE((at(line.failed_sample - 1) - arm.reach_centre()).norm(), arm.reach_bound());
  EXPECT_EQ(line.failed_joint, -1);
}

TEST(CartesianLineSearch, KeepsTheToolAxisWithPositionAxisTask) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
  const mobmanip::Frame f0 = arm.tool_pose(q0);
  CartesianLineOptions o;
  o.task = mobmanip::IkTask::PositionAxis;
  // along the radial direction, where a fixed tool axis is reachable
  const Vector3d radial = Vector3d(f0.translation.x(), f0.translation.y(), 0).normalized();
  const Vector3d goal = f0.translation + 0.1 * radial;
  const auto line = mobmanip::plan_cartesian_line_search(arm, q0, goal, Q::Constant(1.0), o);
  ASSERT_TRUE(line.ok()) << to_string(line.status);
  for (const auto& s : line.samples) {
    EXPECT_GT(arm.tool_pose(s.q).rotation.col(2).dot(f0.rotation.col(2)), 1 - 1e-8);
    EXPECT_LE(mobmanip::distance_to_segment(arm.tool_position(s.q), f0.translation, goal), 1e-5);
  }
  // across the radial direction the arm plane turns, so the fixed axis leaves it at the first sample
  const auto across = mobmanip::plan_cartesian_line_search(
      arm, q0, f0.translation + 0.1 * Vector3d(-radial.y(), radial.x(), 0), Q::Constant(1.0), o);
  EXPECT_EQ(across.status, CartesianLineStatus::IkFailed);
  EXPECT_EQ(across.failed_sample, 1);
}

TEST(CartesianLineSearch, InvalidInputs) {
  const PaperArm arm;
  const Q q0 = line_start_configuration();
  const Vector3d goal = arm.tool_position(q0) + Vector3d(0, 0.1, 0);
  mobmanip::LineSearchOptions s;
  s.pitch_grid = 2;
  EXPECT_EQ(mobmanip::plan_cartesian_line_search(arm, q0, goal, Q::Constant(1.0), {}, s).status,
            CartesianLineStatus::InvalidInput);
  s = {};
  s.max_deviation = NAN;
  EXPECT_EQ(mobmanip::plan_cartesian_line_search(arm, q0, goal, Q::Constant(1.0), {}, s).status,
            CartesianLineStatus::InvalidInput);
  EXPECT_EQ(mobmanip::plan_cartesian_line_search(arm, q0, Vector3d(NAN, 0, 0), Q::Constant(1.0)).status,
            CartesianLineStatus::InvalidInput);
  Q bad = q0;
  bad[1] = 3.0;  // outside the +-2.6 limits
  EXPECT_EQ(mobmanip::plan_cartesian_line_search(arm, bad, goal, Q::Constant(1.0)).status,
            CartesianLineStatus::InvalidInput);
  EXPECT_EQ(mobmanip::plan_cartesian_line_search(arm.chain(), q0, goal, Q::Zero()).status,
            CartesianLineStatus::InvalidInput);
}

// A UR5-like 6-DOF arm (its published standard DH table), every joint limited to +-pi.
mobmanip::DhChain<6> ur5() {
  const double d[6] = {0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  const double alpha[6] = {mobmanip::kPi / 2, 0.0, 0.0, mobmanip::kPi / 2, -mobmanip::kPi / 2, 0.0};
  std::array<mobmanip::DhJoint, 6> j{};
  for (std::size_t i = 0; i < 6; ++i) {
    j[i].d = d[i];
    j[i].a = a[i];
    j[i].alpha = alpha[i];
    j[i].lower = -mobmanip::kPi;
    j[i].upper = mobmanip::kPi;
  }
  return mobmanip::DhChain<6>(j);
}

// The reference for a general chain, separately and simply: every sample's solutions from 24 random
// starts of solve_ik and from each configuration reached at the sample before; reachable when within
// max_step on every joint of a reachable one. True when the last sample is reached.
bool reference_path(const mobmanip::DhChain<6>& arm, const mobmanip::DhChain<6>::JointVector& q0, const Vector3d& goal,
                    const CartesianLineOptions& o, mobmanip::detail::SplitMix64& rng) {
  using Q6 = mobmanip::DhChain<6>::JointVector;
  mobmanip::IkOptions ik;
  ik.task = o.task;
  ik.tolerance = 1e-10;
  ik.max_attempts = 1;
  ik.max_iterations = 100;
  const mobmanip::Frame f0 = arm.tool_pose(q0);
  const int intervals = mobmanip::detail::line_intervals((goal - f0.translation).norm(), o.spacing);
  std::vector<Q6> reached{q0};
  for (int k = 1; k <= intervals; ++k) {
    mobmanip::Frame target = f0;
    target.translation = f0.translation + double(k) / intervals * (goal - f0.translation);
    std::vector<Q6> seeds = reached;
    for (int r = 0; r < 24; ++r)
      seeds.push_back(mobmanip::test::random_in<6>(rng, arm.lower_limits(), arm.upper_limits()));
    std::vector<Q6> next;
    for (const Q6& seed : seeds) {
      const auto s = mobmanip::solve_ik(arm, target, seed, ik);
      if (!s.ok()) continue;
      for (const Q6& r : reached) {
        if ((s.q - r).cwiseAbs().maxCoeff() <= o.max_joint_jump) {
          next.push_back(s.q);
          break;
        }
      }
    }
    if (next.empty()) return false;
    reached = next;
  }
  return true;
}

// A general chain through the iterative IK: 20 random segments of a UR5-like arm, the position task (three
// redundant joints) and the pose task holding the start's tool orientation (up to eight branches).
void expect_general_chain_plans(mobmanip::IkTask task, std::uint64_t seed) {
  using Q6 = mobmanip::DhChain<6>::JointVector;
  const mobmanip::DhChain<6> arm = ur5();
  CartesianLineOptions o;
  o.task = task;
  const Q6 vmax = Q6::Constant(1.0);
  mobmanip::detail::SplitMix64 rng(seed), ref_rng(seed + 1);
  int with_path = 0, planned = 0, old_planned = 0;
  for (int n = 0; n < 20; ++n) {
    const Q6 q0 = mobmanip::test::random_in<6>(rng, arm.lower_limits(), arm.upper_limits());
    const mobmanip::Frame f0 = arm.tool_pose(q0);
    const Vector3d u = Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const Vector3d goal = f0.translation + rng.uniform(0.05, 0.3) * u;
    const bool path = reference_path(arm, q0, goal, o, ref_rng);
    const auto line = mobmanip::plan_cartesian_line_search(arm, q0, goal, vmax, o);
    old_planned += mobmanip::plan_cartesian_line(arm, q0, goal, vmax, o).ok() ? 1 : 0;
    with_path += path ? 1 : 0;
    if (!line.ok()) {
      EXPECT_FALSE(path) << "segment " << n << ": " << to_string(line.status) << " at " << line.failed_sample;
      EXPECT_GE(line.failed_sample, 1) << to_string(line.status);
      continue;
    }
    ++planned;
    for (const auto& s : line.samples) {
      const mobmanip::Frame f = arm.tool_pose(s.q);
      ASSERT_TRUE(arm.within_limits(s.q, 1e-12));
      EXPECT_LE(mobmanip::distance_to_segment(f.translation, f0.translation, goal), 1e-5) << "segment " << n;
      if (task == mobmanip::IkTask::Pose) {
        EXPECT_LE((f.rotation - f0.rotation).norm(), 1e-5) << "segment " << n;
      }
    }
  }
  std::printf("UR5-like, %s task: %d of 20 segments with a path (reference), planned %d (continuation: %d)\n",
              task == mobmanip::IkTask::Pose ? "pose" : "position", with_path, planned, old_planned);
  EXPECT_GE(planned, with_path);
  EXPECT_GE(planned, old_planned);
}

TEST(CartesianLineSearch, GeneralChainPositionTask) {
  expect_general_chain_plans(mobmanip::IkTask::Position, 61);
}

TEST(CartesianLineSearch, GeneralChainPoseTask) {
  expect_general_chain_plans(mobmanip::IkTask::Pose, 63);
}

}  // namespace
