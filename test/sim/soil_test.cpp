// The rover on soft soil (<soil>, physics/soil.hpp): the soil carries the rover's weight (Newton), the
// wheels lose their rigid ground contacts there, they leave ruts the following wheels roll in (less
// sinkage below the rutted surface), the runs are deterministic, and bad <soil> elements are refused with
// FILE:LINE.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/telemetry.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

const std::string kSand = "<soil type=\"dry_sand\" region=\"-3 -2 6 2\"/>";

WorldDescription sand_world(const std::string& soil = kSand) {
  return world_from_text("<physics dt=\"0.001\"/>\n" + rover_line() + "\n<ground/>\n" + soil, "soil.world");
}

const RoverModel& model() {
  static const RoverModel m = load_rover_model(source_path("urdf/rover.urdf"));
  return m;
}

void settle(Simulation& sim, double seconds, const RoverCommand& command = RoverCommand{}) {
  FixedCommand c;
  c.command = command;
  c.command.arm_q = sim.state().arm_q;
  run_steps(sim, c, seconds, [](const RoverState&) {});
}

TEST(Soil, CarriesTheRoversWeightWithoutRigidGroundContacts) {
  Simulation sim(sand_world(), model());
  settle(sim, 2.0);
  // at rest the soil carries the weight (Newton): the mean of the summed normal forces over 1 s is m g
  double total = 0.0;
  FixedCommand stand;
  stand.command.arm_q = sim.state().arm_q;
  run_steps(sim, stand, 1.0, [&](const RoverState& st) {
    for (double f : st.wheel_soil_force) total += f;
  });
  const double mean = total / 1000.0;
  EXPECT_NEAR(mean, model().total_mass * 9.81, 0.01 * model().total_mass * 9.81);
  const RoverState& s = sim.state();
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    EXPECT_TRUE(s.wheel_on_soil[i]) << i;
    EXPECT_GT(s.wheel_sinkage[i], 0.005) << i;  // ~2 cm in dry sand under ~50 N
    EXPECT_LT(s.wheel_sinkage[i], 0.05) << i;
  }
  EXPECT_EQ(s.contacts, 0);                                     // the soil replaced every rigid wheel-ground contact
  for (bool touching : s.wheel_contact) EXPECT_TRUE(touching);  // the support polygon still has six wheels
}

TEST(Soil, RigidGroundBesideThePatch) {
  // the rover stands outside the patch: rigid contacts as without soil
  Simulation sim(sand_world("<soil type=\"dry_sand\" region=\"3 -2 6 2\"/>"), model());
  settle(sim, 1.0);
  EXPECT_GT(sim.state().contacts, 0);
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    EXPECT_FALSE(sim.state().wheel_on_soil[i]);
    EXPECT_EQ(sim.state().wheel_sinkage[i], 0.0);
  }
}

TEST(Soil, WheelsLeaveRutsThatFollowingWheelsRollIn) {
  Simulation sim(sand_world(), model());
  settle(sim, 1.0);
  RoverCommand drive;
  drive.wheel_rate.fill(2.0);
  settle(sim, 4.0, drive);
  const RoverState& s = sim.state();
  ASSERT_GT(s.body.translation.x(), 0.4);  // it drove forward
  // behind the rover, on each wheel's track the surface is pressed down; between the tracks it is not
  const double x = s.body.translation.x() - 0.5;
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    const double y = s.wheel_centre[i].y();
    EXPECT_LT(sim.soil_surface(x, y), sim.terrain_height(x, y) - 0.005) << "track of wheel " << i + 1;
  }
  EXPECT_EQ(sim.soil_surface(x, 0.0), sim.terrain_height(x, 0.0));
  // the front wheel of each side sinks into virgin soil, the ones behind it roll in its rut: they meet soil
  // already pressed down most of their own depth
  std::array<std::size_t, kWheelCount> order{};
  for (std::size_t i = 0; i < kWheelCount; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return s.wheel_centre[a].x() > s.wheel_centre[b].x(); });
  const std::size_t front = order[0], rear = order[kWheelCount - 1];
  EXPECT_LT(s.wheel_rut[front], 0.1 * s.wheel_sinkage[front]);
  EXPECT_GT(s.wheel_rut[rear], 0.5 * s.wheel_sinkage[rear]);
  EXPECT_GT(s.wheel_sinkage[rear], 0.8 * s.wheel_sinkage[front]);                      // and still sink about as deep
  for (std::size_t i = 0; i < kWheelCount; ++i) EXPECT_GT(s.wheel_slip[i], 0.0) << i;  // driving on sand slips
}

TEST(Soil, SameWorldSameRun) {
  RoverCommand drive;
  drive.wheel_rate.fill(2.0);
  drive.steer = {0.2, 0.0, 0.1, 0.2, 0.0, 0.1};
  Simulation a(sand_world(), model()), b(sand_world(), model());
  settle(a, 2.0, drive);
  settle(b, 2.0, drive);
  EXPECT_EQ(a.state().body.translation, b.state().body.translation);
  EXPECT_EQ(a.state().wheel_sinkage, b.state().wheel_sinkage);
  EXPECT_EQ(a.soil_surface(0.3, 0.3), b.soil_surface(0.3, 0.3));
}

TEST(Soil, TelemetryAndSummaryReportTheWheelsInTheSoil) {
  RunOptions o;
  o.world_path = source_path("worlds/sand.world");
  o.duration = 6.0;
  o.telemetry_path = temp_file("sand.csv", "");
  const RunSummary sum = run_simulation(o);
  ASSERT_TRUE(sum.has_soil);
  EXPECT_GT(sum.soil_max_sinkage_m, 0.005);
  EXPECT_GT(sum.soil_mean_slip, 0.0);  // driving on sand slips
  EXPECT_LE(sum.soil_max_slip, 1.0);
  EXPECT_GT(sum.soil_max_normal_force_n, 0.0);
  std::ifstream in(o.telemetry_path);
  std::string header, row, last;
  std::getline(in, header);
  while (std::getline(in, row)) last = row;
  EXPECT_NE(header.find(",sinkage_1_m,"), std::string::npos) << header;
  EXPECT_NE(header.find(",slip_6,"), std::string::npos) << header;
  EXPECT_EQ(header.rfind(",soil_force_6_n"), header.size() - std::string(",soil_force_6_n").size()) << header;
  // the last row's sinkages: in the soil, within the summary's deepest
  std::vector<std::string> names, values;
  for (auto* list : {&names, &values}) {
    std::stringstream line(list == &names ? header : last);
    for (std::string cell; std::getline(line, cell, ',');) list->push_back(cell);
  }
  ASSERT_EQ(names.size(), values.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].rfind("sinkage_", 0) != 0) continue;
    EXPECT_GT(std::stod(values[i]), 0.0) << names[i];
    EXPECT_LE(std::stod(values[i]), sum.soil_max_sinkage_m + 1e-6) << names[i];
  }
  // a world without soil has no soil columns
  EXPECT_EQ(telemetry_header(5).find("sinkage"), std::string::npos);
}

std::string soil_error(const std::string& soil) {
  try {
    sand_world(soil);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Soil, BadElementsNameTheFileAndLine) {
  const std::string at = "soil.world:5: ";
  auto expect = [&](const std::string& soil, const std::string& needle) {
    const std::string msg = soil_error(soil);
    EXPECT_NE(msg.find(at), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  };
  expect("<soil type=\"quicksand\"/>", "unknown soil 'quicksand'");
  expect("<soil/>", "type");
  expect("<soil type=\"dry_sand\" colour=\"red\"/>", "unknown attribute 'colour'");
  expect("<soil type=\"custom\" n=\"1\" k_c=\"0\" k_phi=\"1e6\"/>", "needs attribute 'cohesion'");
  expect("<soil type=\"dry_sand\" friction_deg=\"85\"/>", "out of range");
  expect("<soil type=\"dry_sand\" n=\"nan\"/>", "bad number");
  expect("<soil type=\"dry_sand\" region=\"0 0 -1 1\"/>", "max > min");
  expect("<soil type=\"dry_sand\" region=\"-500 -500 500 500\"/>", "rut-grid nodes");
  expect("<soil type=\"dry_sand\" a0=\"0.9\" a1=\"0.2\"/>", "a0 +- a1 must be in [0, 1)");  // the cross check
  expect("<soil type=\"dry_sand\" points=\"1\"/>", "out of range");
  EXPECT_EQ(soil_error("<soil type=\"custom\" n=\"0.8\" k_c=\"1e3\" k_phi=\"1e6\" cohesion=\"500\" friction_deg=\"30\" "
                       "shear_modulus=\"0.02\"/>"),
            "");
}

}  // namespace
}  // namespace mobmanip::sim::test
