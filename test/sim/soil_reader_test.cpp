// The soft-soil elements of a world file (src/sim/soil_reader.cpp): <wheel_bench> read into every field, a
// bench world's rules (no rover, one soil, nothing else but <physics>), and bad benches refused with one
// line at FILE:LINE.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/sim/wheel_bench.hpp"
#include "world_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

// a bench world: <physics> on line 2, <soil> on line 3, `bench` (the <wheel_bench> element) on line 4
std::string bench_world(const std::string& bench, const std::string& soil = "<soil type=\"dry_sand\"/>") {
  return "<world name=\"bench\">\n<physics dt=\"0.001\"/>\n" + soil + "\n" + bench + "\n</world>\n";
}

// Every attribute of <soil>, each not its preset's value, read into its field; the preset fills the rest.
TEST(SoilReader, ParsesEverySoilAttributeOverItsPreset) {
  const double deg = 3.14159265358979323846 / 180.0;
  const WorldDescription w =
      parse_world("<world>\n" + kRover +
                      "<ground/>\n<soil type=\"dry_sand\" region=\"-1 -2 3 4\" cell=\"0.03\" damping=\"250\" "
                      "rebound=\"0.2\" deform=\"false\" points=\"16\" v_min=\"0.04\" n=\"0.9\" k_c=\"2000\" "
                      "k_phi=\"1.2e6\" cohesion=\"900\" friction_deg=\"31\" shear_modulus=\"0.015\" "
                      "lateral_shear_modulus=\"0.012\" a0=\"0.35\" a1=\"0.2\" exit_ratio=\"0.1\"/>\n"
                      "<soil type=\"lunar_soil\" k_phi=\"9e5\"/>\n</world>",
                  source_path("worlds/soil.world"));
  ASSERT_EQ(w.soils.size(), 2u);
  SoilParameters sand, lunar;
  ASSERT_TRUE(soil_preset("dry_sand", sand) && soil_preset("lunar_soil", lunar));
  const SoilSpec d{}, &s = w.soils[0];
  const SoilParameters& q = s.params;
  EXPECT_EQ(s.line, 4);
  EXPECT_EQ(s.region, Eigen::Vector4d(-1, -2, 3, 4));
  EXPECT_FALSE(s.deform);
  const std::pair<double, double> got_want[] = {{s.cell, 0.03},           {s.damping, 250.0},
                                                {s.rebound, 0.2},         {double(s.points), 16.0},
                                                {s.v_min, 0.04},          {q.n, 0.9},
                                                {q.k_c, 2000.0},          {q.k_phi, 1.2e6},
                                                {q.cohesion, 900.0},      {q.friction_angle, 31 * deg},
                                                {q.shear_modulus, 0.015}, {q.lateral_shear_modulus, 0.012},
                                                {q.max_stress_a0, 0.35},  {q.max_stress_a1, 0.2},
                                                {q.exit_angle_ratio, 0.1}};
  const double before[] = {d.cell,
                           d.damping,
                           d.rebound,
                           double(d.points),
                           d.v_min,
                           sand.n,
                           sand.k_c,
                           sand.k_phi,
                           sand.cohesion,
                           sand.friction_angle,
                           sand.shear_modulus,
                           sand.lateral_shear_modulus,
                           sand.max_stress_a0,
                           sand.max_stress_a1,
                           sand.exit_angle_ratio};
  for (std::size_t i = 0; i < std::size(got_want); ++i) {
    EXPECT_NE(got_want[i].second, before[i]) << "field " << i << ": the test value must differ from the preset's";
    EXPECT_NEAR(got_want[i].first, got_want[i].second, 1e-12 * std::abs(got_want[i].second)) << "field " << i;
  }
  // the second patch: its preset, with the one parameter it gives
  const SoilParameters& l = w.soils[1].params;
  EXPECT_EQ(l.k_phi, 9e5);
  EXPECT_EQ(l.n, lunar.n);
  EXPECT_EQ(l.cohesion, lunar.cohesion);
  EXPECT_EQ(l.friction_angle, lunar.friction_angle);
  EXPECT_EQ(l.lateral_shear_modulus, lunar.lateral_shear_modulus);
}

// A custom soil: K_y is its K unless given.
TEST(SoilReader, ACustomSoilsLateralModulusIsItsShearModulus) {
  const std::string custom =
      "<soil type=\"custom\" n=\"0.8\" k_c=\"1e3\" k_phi=\"1e6\" cohesion=\"500\" friction_deg=\"30\" "
      "shear_modulus=\"0.02\"";
  const auto world = [&](const std::string& extra) {
    return parse_world("<world>\n" + kRover + "<ground/>\n" + custom + extra + "/>\n</world>",
                       source_path("worlds/soil.world"));
  };
  EXPECT_EQ(world("").soils[0].params.lateral_shear_modulus, 0.02);
  EXPECT_EQ(world(" lateral_shear_modulus=\"0.03\"").soils[0].params.lateral_shear_modulus, 0.03);
  expect_error_at("<world>\n" + kRover + "<ground/>\n" + custom + " a0=\"0.9\" a1=\"0.2\"/>\n</world>", 4,
                  "<soil>: max-stress a0 +- a1 must be in [0, 1)");
}

// Every attribute of <wheel_bench>, each not its default, read into its field.
TEST(SoilReader, ParsesEveryWheelBenchAttribute) {
  const WorldDescription w = parse_world(
      bench_world("<wheel_bench radius=\"0.15\" width=\"0.12\" wheel_mass=\"2.5\" load=\"80\" speed=\"0.07\" "
                  "settle=\"2\" measure=\"1.25\" slip_min=\"0.1\" slip_max=\"0.7\" slip_step=\"0.2\"/>"),
      source_path("worlds/bench.world"));
  const WheelBenchElement d{};
  const WheelBenchElement& b = w.wheel_bench;
  EXPECT_TRUE(b.enabled);
  EXPECT_EQ(b.line, 4);
  const std::pair<double, double> fields[] = {
      {b.wheel.radius, 0.15}, {b.wheel.width, 0.12}, {b.wheel_mass, 2.5}, {b.load, 80.0},    {b.speed, 0.07},
      {b.settle, 2.0},        {b.measure, 1.25},     {b.slip_min, 0.1},   {b.slip_max, 0.7}, {b.slip_step, 0.2}};
  const double defaults[] = {d.wheel.radius, d.wheel.width, d.wheel_mass, d.load,     d.speed,
                             d.settle,       d.measure,     d.slip_min,   d.slip_max, d.slip_step};
  for (std::size_t i = 0; i < std::size(fields); ++i) {
    EXPECT_NE(fields[i].second, defaults[i]) << "field " << i << ": the test value must differ from the default";
    EXPECT_EQ(fields[i].first, fields[i].second) << "field " << i;
  }
  EXPECT_TRUE(w.rover.urdf.empty());
  ASSERT_EQ(w.soils.size(), 1u);
  EXPECT_EQ(w.soils[0].type, "dry_sand");
  EXPECT_EQ(wheel_bench_slips(b), (std::vector<double>{0.1, 0.1 + 0.2, 0.1 + 2 * 0.2, 0.7}));  // ends on slip_max
}

// The defaults are the bench's of docs/terramechanics.md, and its spec takes the world's step, gravity and soil.
TEST(SoilReader, AWheelBenchOfDefaultsIsTheDocumentedBench) {
  const WorldDescription w = parse_world(
      "<world>\n<physics dt=\"0.0005\" gravity=\"0 0 -3.7\"/>\n<soil type=\"lunar_soil\" k_phi=\"900e3\"/>\n"
      "<wheel_bench/>\n</world>",
      source_path("worlds/bench.world"));
  const WheelBenchSpec spec = wheel_bench_spec(w);
  EXPECT_EQ(spec.wheel.radius, 0.1);
  EXPECT_EQ(spec.wheel.width, 0.08);
  EXPECT_EQ(spec.load, 50.0);
  EXPECT_EQ(spec.speed, 0.05);
  EXPECT_EQ(spec.settle, 1.5);
  EXPECT_EQ(spec.measure, 1.0);
  EXPECT_EQ(spec.dt, 0.0005);
  EXPECT_EQ(spec.gravity, 3.7);
  EXPECT_EQ(spec.soil.type, "lunar_soil");
  EXPECT_EQ(spec.soil.params.k_phi, 900e3);
  const std::vector<double> slips = wheel_bench_slips(w.wheel_bench);
  ASSERT_EQ(slips.size(), 16u);  // 0.05 .. 0.8 by 0.05, the last one landing on slip_max
  EXPECT_EQ(slips.front(), 0.05);
  EXPECT_EQ(slips.back(), 0.8);
}

TEST(SoilReader, ABenchWorldHoldsNoRoverAndOneSoil) {
  const std::string bench = "<wheel_bench/>";
  // a rover beside the bench, wherever it stands; anything else a bench has no use for
  expect_error_at("<world>\n" + kRover + "<soil type=\"dry_sand\"/>\n" + bench + "\n</world>", 2,
                  "<rover> has no place in a wheel bench world: <wheel_bench> (line 4) takes only <physics> and one "
                  "<soil>");
  EXPECT_EQ(parse_error(bench_world(bench)), "");
  expect_error_at("<world>\n<soil type=\"dry_sand\"/>\n" + bench + "\n" + kRover + "</world>", 4,
                  "<rover> has no place in a wheel bench world");
  expect_error_at(bench_world(bench, "<soil type=\"dry_sand\"/>\n<ground/>"), 4, "<ground> has no place");
  expect_error_at(bench_world(bench, "<soil type=\"dry_sand\"/><mission><wait duration=\"1\"/></mission>"), 3,
                  "<mission> has no place");
  // no soil, two soils, a run length of its own
  expect_error_at("<world>\n<physics/>\n\n" + bench + "\n</world>", 4, "<wheel_bench> needs a <soil> to run on");
  expect_error_at(bench_world(bench, "<soil type=\"dry_sand\"/>\n<soil type=\"lunar_soil\"/>"), 4,
                  "a wheel bench world takes one <soil> (<wheel_bench> (line 5) runs on the first, line 3)");
  expect_error_at("<world duration=\"5\">\n<soil type=\"dry_sand\"/>\n" + bench + "\n</world>", 1,
                  "attribute 'duration' of <world>: a wheel bench world runs until its last slip point");
  expect_error_at(bench_world(bench + "\n<wheel_bench/>"), 5, "<wheel_bench> may appear only once");
}

TEST(SoilReader, BadWheelBenchesNameTheirLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"<wheel_bench grousers=\"12\"/>", "unknown attribute 'grousers' of <wheel_bench> (allowed: load, measure, "},
      {"<wheel_bench load=\"heavy\"/>", "attribute 'load' of <wheel_bench>: bad number 'heavy'"},
      {"<wheel_bench radius=\"nan\"/>", "attribute 'radius' of <wheel_bench>: bad number 'nan'"},
      {"<wheel_bench speed=\"0\"/>", "attribute 'speed' of <wheel_bench>: 0 is out of range [0.001, 5]"},
      {"<wheel_bench slip_max=\"0.99\"/>", "attribute 'slip_max' of <wheel_bench>: 0.99 is out of range [0, 0.95]"},
      {"<wheel_bench slip_step=\"0\"/>", "attribute 'slip_step' of <wheel_bench>: 0 is out of range [0.001, 0.95]"},
      {"<wheel_bench load=\"1 2\"/>", "attribute 'load' of <wheel_bench>: expected 1 numbers, got 2"},
      // the cross checks
      {"<wheel_bench slip_min=\"0.5\" slip_max=\"0.4\"/>", "<wheel_bench>: slip_max 0.4 is below slip_min 0.5"},
      {"<wheel_bench load=\"9\" wheel_mass=\"1\"/>",
       "<wheel_bench>: the load of 9 N does not exceed the wheel's own weight of 9.81 N"},
      {"<wheel_bench speed=\"5\" settle=\"1000\" measure=\"1000\"/>", "rut-grid nodes of 0.02 m, more than 16000000"},
      {"<wheel_bench><x/></wheel_bench>", "unknown element <x> inside <wheel_bench>"},
  };
  for (const auto& [bench, needle] : cases) expect_error_at(bench_world(bench), 4, needle);
  expect_error_at("<world>\n<physics gravity=\"1 0 -9.81\"/>\n<soil type=\"dry_sand\"/>\n<wheel_bench/>\n</world>", 4,
                  "<wheel_bench>: the bench needs gravity straight down (0 0 -g), not 1 0 -9.81");
}

// --set reaches the bench's numbers, is refused on a world without one, and the cross checks hold after it.
TEST(SoilReader, SetKeysReachTheBench) {
  WorldDescription w = parse_world(bench_world("<wheel_bench/>"), source_path("worlds/bench.world"));
  apply_world_override(w, "bench.load", "70");
  apply_world_override(w, "bench.slip_step", "0.25");
  EXPECT_EQ(w.wheel_bench.load, 70.0);
  EXPECT_EQ(wheel_bench_slips(w.wheel_bench).size(), 4u);  // 0.05, 0.3, 0.55, 0.8
  apply_world_override(w, "bench.wheel_mass", "8");
  try {
    wheel_bench_spec(w);
    ADD_FAILURE() << "a load below the wheel's weight was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bench.world:4: <wheel_bench>: the load of 70 N"), std::string::npos)
        << e.what();
  }
  WorldDescription flat = load_world(source_path("worlds/flat.world"));
  EXPECT_THROW(apply_world_override(flat, "bench.load", "70"), InputError);
}

}  // namespace
}  // namespace mobmanip::sim::test
