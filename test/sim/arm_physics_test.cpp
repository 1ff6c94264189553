// The arm in physics: the paper's straight-line move along Y (Fig. 12) and reach.world's target.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "mobmanip/sim/error.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

// Records the measured tool point while a MissionController runs (the independent observer).
class Recorder : public Controller {
 public:
  MissionController mission;
  std::vector<RoverState> states;
  void start(const RoverModel& model, const WorldDescription& world) override {
    mission.start(model, world);
    model_ = model;
  }
  void update(const RoverState& s, RoverCommand& c) override {
    mission.update(s, c);
    states.push_back(s);
  }
  bool finished() const override { return mission.finished(); }
  bool driving() const override { return mission.driving(); }
  Eigen::Vector3d tool_target() const override { return mission.tool_target(); }
  std::vector<GoalReport> goals() const override { return mission.goals(); }
  Eigen::Vector3d tool_in_arm(const RoverState& s) const {
    const Frame b = s.body * model_.arm_base;
    return b.rotation.transpose() * (s.tool - b.translation);
  }

 private:
  RoverModel model_;
};

// Fig. 12: the tool moves along the arm frame's Y axis; the measured tool point stays within 5 mm of the
// segment (distance measured here, from the simulated link poses, not by the controller).
TEST(ArmInPhysics, StraightLineAlongYDeviatesAtMost5mm) {
  const Eigen::Vector3d from(0.45, -0.2, 0.05), to(0.45, 0.25, 0.05);
  RunOptions o;
  o.world_path = temp_file(
      "arm_line.world",
      "<world name=\"arm_line\" duration=\"20\"><rover urdf=\"" + source_path("urdf/rover.urdf") +
          "\"/><ground/><mission>"
          "<arm_line name=\"fig12\" from=\"0.45 -0.2 0.05\" to=\"0.45 0.25 0.05\" frame=\"arm\" speed=\"0.06\"/>"
          "</mission></world>");
  Recorder rec;
  o.controller = &rec;
  const RunSummary s = run_simulation(o);
  EXPECT_EQ(s.outcome, Outcome::Completed);
  ASSERT_EQ(s.goals.size(), 1u);
  // the part of the run on the line: from the first sample within 2 mm of the start onwards
  const Eigen::Vector3d d = (to - from).normalized();
  double worst = 0.0, end_error = 0.0;
  bool on_line = false;
  int samples = 0;
  for (const RoverState& st : rec.states) {
    const Eigen::Vector3d p = rec.tool_in_arm(st);
    if (!on_line && (p - from).norm() < 0.002) on_line = true;
    if (!on_line) continue;
    const Eigen::Vector3d a = p - from;
    const double along = std::clamp(a.dot(d), 0.0, (to - from).norm());
    worst = std::max(worst, (a - along * d).norm());
    end_error = (p - to).norm();
    ++samples;
  }
  ASSERT_TRUE(on_line) << "the tool never reached the start of the line";
  EXPECT_GT(samples, 300);
  EXPECT_LE(worst, 0.005);
  EXPECT_LT(end_error, 0.005);
  EXPECT_TRUE(s.goals[0].reached);
  std::printf("arm line along Y: %d samples, largest deviation %.2f mm, end error %.2f mm\n", samples, 1e3 * worst,
              1e3 * end_error);
}

// reach.world: drive to the target and reach it within 1 cm.
TEST(ArmInPhysics, ReachWorldTargetWithin1cm) {
  const WorldDescription world = load_world(source_path("worlds/reach.world"));
  ASSERT_FALSE(world.mission.empty());
  ASSERT_EQ(world.mission[0].type, MissionTask::Type::Reach);
  const Eigen::Vector3d target = world.mission[0].point;
  RunOptions o;
  o.world_path = source_path("worlds/reach.world");
  Recorder rec;
  o.controller = &rec;
  const RunSummary s = run_simulation(o);
  EXPECT_EQ(s.outcome, Outcome::Completed);
  ASSERT_FALSE(rec.states.empty());
  // the tool at the end of the hold that follows the reach
  const double err = (rec.states.back().tool - target).norm();
  EXPECT_LT(err, 0.01);
  // the base really drove there (the target starts out of reach)
  EXPECT_GT(s.distance_m, 1.5);
  ASSERT_GE(s.goals.size(), 1u);
  EXPECT_TRUE(s.goals[0].reached);
  std::printf("reach: final tool error %.2f mm after driving %.2f m\n", 1e3 * err, s.distance_m);
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// --set arm.q=...: the arm starts at those joint angles (telemetry's first row) and the servos hold them.
TEST(SetKeys, ArmQSetsTheInitialArmJoints) {
  const double q[5] = {0.4, 0.7, -1.1, 0.25, -0.3};
  RunOptions o;
  o.world_path =
      temp_file("armq.world", "<world name=\"armq\" duration=\"2\"><rover urdf=\"" + source_path("urdf/rover.urdf") +
                                  "\"/><ground/><mission><wait duration=\"2\"/></mission></world>");
  o.overrides = {{"arm.q", "0.4,0.7,-1.1,0.25,-0.3"}};
  o.telemetry_path = temp_file("armq.csv", "");
  run_simulation(o);
  std::ifstream in(o.telemetry_path);
  std::string header, first, line, last;
  std::getline(in, header);
  std::getline(in, first);
  while (std::getline(in, line)) last = line;
  auto column = [&](const std::string& row, const std::string& name) {
    std::stringstream h(header), r(row);
    std::string hn, v;
    while (std::getline(h, hn, ',')) {
      std::getline(r, v, ',');
      if (hn == name) return std::stod(v);
    }
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  };
  for (int i = 0; i < 5; ++i) {
    const std::string col = "arm_q" + std::to_string(i + 1) + "_rad";
    EXPECT_NEAR(column(first, col), q[i], 1e-6) << col;
    EXPECT_NEAR(column(last, col), q[i], 0.01) << col << " held after 2 s";
  }
  // the tool is where forward kinematics puts it for that q (not the zero pose)
  WorldDescription world = load_world(o.world_path);
  apply_world_override(world, "arm.q", "0.4,0.7,-1.1,0.25,-0.3");
  const RoverModel model = load_rover_model(world.rover.urdf);
  Simulation sim(world, model);
  Eigen::Matrix<double, 5, 1> qv;
  for (int i = 0; i < 5; ++i) qv[i] = q[i];
  const Frame expected = sim.state().body * model.arm_base * model.arm.tool_pose(qv);
  EXPECT_LT((sim.state().tool - expected.translation).norm(), 1e-3);
  // bad values: not five numbers, or outside the joint limits (+-2.6 rad)
  EXPECT_THROW(apply_world_override(world, "arm.q", "0.1,0.2"), InputError);
  EXPECT_THROW(apply_world_override(world, "arm.q", "0.1,0.2,x,0,0"), InputError);
  apply_world_override(world, "arm.q", "0,3.0,0,0,0");
  EXPECT_THROW(Simulation(world, model), InputError);
}

}  // namespace
}  // namespace mobmanip::sim::test
