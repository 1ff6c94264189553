// The single-wheel soil bench (wheel_bench.hpp) against an independent integration of the Wong-Reece
// equations (test/terramechanics_reference.hpp): at each slip the wheel settles where the soil carries its
// load, and the drawbar pull, torque and sinkage measured through the bench's joints match the
// reference's at that load and slip.

#include "mobmanip/sim/wheel_bench.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <string>
#include <vector>

#include "../terramechanics_reference.hpp"
#include "mobmanip/sim/error.hpp"

namespace {

using mobmanip::sim::WheelBenchPoint;
using mobmanip::sim::WheelBenchSpec;

WheelBenchSpec bench(const char* soil) {
  WheelBenchSpec spec;
  EXPECT_TRUE(mobmanip::soil_preset(soil, spec.soil.params));
  spec.soil.type = soil;
  return spec;
}

void expect_matches_reference(const WheelBenchSpec& spec, const std::vector<double>& slips) {
  const std::vector<WheelBenchPoint> got = mobmanip::sim::run_wheel_bench(spec, slips);
  ASSERT_EQ(got.size(), slips.size());
  for (const WheelBenchPoint& p : got) {
    const double z = mobmanip::test::reference_sinkage(spec.soil.params, spec.wheel, spec.load, p.slip);
    const mobmanip::WheelSoilForces want =
        mobmanip::test::reference_forces(mobmanip::test::Reference{spec.soil.params, spec.wheel, z, p.slip, 0.0, 0.0});
    const std::string at = spec.soil.type + " slip " + std::to_string(p.slip);
    EXPECT_NEAR(p.normal, spec.load, 0.01 * spec.load) << at;  // settled: the soil carries the load
    EXPECT_NEAR(p.sinkage, z, 0.05 * z) << at;
    EXPECT_NEAR(p.drawbar_pull, want.drawbar_pull, 0.05 * std::abs(want.drawbar_pull)) << at;
    EXPECT_NEAR(p.torque, want.torque, 0.05 * std::abs(want.torque)) << at;
  }
}

TEST(WheelBench, DrySandMatchesTheWongReeceIntegration) {
  expect_matches_reference(bench("dry_sand"), {0.1, 0.2, 0.4, 0.6, 0.8});
}

TEST(WheelBench, LunarSoilMatchesTheWongReeceIntegration) {
  WheelBenchSpec spec = bench("lunar_soil");
  spec.load = 30.0;
  expect_matches_reference(spec, {0.1, 0.3, 0.6});
}

TEST(WheelBench, IsDeterministic) {
  const WheelBenchSpec spec = bench("sandy_loam");
  const auto a = mobmanip::sim::run_wheel_bench(spec, {0.2, 0.5});
  const auto b = mobmanip::sim::run_wheel_bench(spec, {0.2, 0.5});
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].drawbar_pull, b[i].drawbar_pull);
    EXPECT_EQ(a[i].sinkage, b[i].sinkage);
  }
}

TEST(WheelBench, RefusesBadSetUps) {
  WheelBenchSpec spec = bench("dry_sand");
  EXPECT_THROW(mobmanip::sim::run_wheel_bench(spec, {1.2}), mobmanip::sim::InputError);
  spec.load = 5.0;  // below the wheel's own weight
  EXPECT_THROW(mobmanip::sim::run_wheel_bench(spec, {0.2}), mobmanip::sim::InputError);
  spec = bench("dry_sand");
  spec.soil.params.k_phi = 0.0;
  EXPECT_THROW(mobmanip::sim::run_wheel_bench(spec, {0.2}), mobmanip::sim::InputError);
  spec = bench("dry_sand");
  spec.speed = std::nan("");
  EXPECT_THROW(mobmanip::sim::run_wheel_bench(spec, {0.2}), mobmanip::sim::InputError);
}

// The slips of a <wheel_bench> range: from slip_min by slip_step, slip_max included when a step lands on it.
TEST(WheelBench, SlipsOfARange) {
  mobmanip::sim::WheelBenchElement b;
  b.slip_min = 0.2;
  b.slip_max = 0.2;
  EXPECT_EQ(mobmanip::sim::wheel_bench_slips(b), std::vector<double>{0.2});
  b.slip_min = 0.0;
  b.slip_max = 0.25;
  b.slip_step = 0.1;
  EXPECT_EQ(mobmanip::sim::wheel_bench_slips(b), (std::vector<double>{0.0, 0.1, 0.2}));
  b.slip_max = 0.3;  // 3 x 0.1 is 0.30000000000000004: within 1e-9, so the point is slip_max itself
  EXPECT_EQ(mobmanip::sim::wheel_bench_slips(b), (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
}

// A bench stopped midway gives no point, and has taken fewer steps than a point's.
TEST(WheelBench, AStoppedPointGivesNothing) {
  mobmanip::sim::WheelBench rig(bench("dry_sand"), 2);
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(rig.run_point(0.2, &stop).has_value());
  EXPECT_EQ(rig.steps(), 0);
  ASSERT_TRUE(rig.run_point(0.2).has_value());
  EXPECT_EQ(rig.steps(), rig.steps_per_point());
  EXPECT_EQ(rig.steps_per_point(), 2500);  // 1.5 s + 1 s at 1 ms
}

}  // namespace
