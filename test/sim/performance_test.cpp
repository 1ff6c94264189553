// Performance contracts of the simulator (docs/performance-sim.md), measured in CPU time of the running
// thread so that other processes on the machine do not count: real-time factor >= 20 at dt = 1 ms on
// rocks.world and terrain.world, and 1000 rocks cost at most twice the step time of 10 in the same area.
// The real-time factor is only asserted in optimised builds without sanitizers; elsewhere that test is
// skipped (reported as skipped, with the reason), never passed without its check.

#include <gtest/gtest.h>

#include "sim_test_util.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOBMANIP_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define MOBMANIP_SANITIZED 1
#endif
#endif
#ifndef MOBMANIP_SANITIZED
#define MOBMANIP_SANITIZED 0
#endif

namespace mobmanip::sim::test {
namespace {

RunSummary timed_run(const std::string& world, double seconds,
                     std::vector<std::pair<std::string, std::string>> sets = {}) {
  RunOptions o;
  o.world_path = source_path("worlds/" + world);
  o.duration = seconds;
  o.dt = 0.001;
  o.overrides = std::move(sets);
  return run_simulation(o);
}

constexpr bool kOptimised =
#ifdef NDEBUG
    !MOBMANIP_SANITIZED;
#else
    false;
#endif

TEST(Performance, RealTimeFactorAtLeast20OnRocksAndTerrain) {
  if (!kOptimised) {
    GTEST_SKIP() << "the real-time factor is a contract of optimised builds (NDEBUG, no sanitizers); this build is "
                 << (MOBMANIP_SANITIZED ? "sanitized" : "not optimised (NDEBUG unset)");
  }
  for (const char* world : {"rocks.world", "terrain.world"}) {
    const RunSummary s = timed_run(world, 8.0);
    std::printf("%s: real-time factor %.1f (cpu), %.1f (wall), %.1f us per step\n", world, s.cpu_real_time_factor,
                s.real_time_factor, s.mean_step_us);
    EXPECT_EQ(s.steps, 8000);
    EXPECT_GE(s.cpu_real_time_factor, 20.0) << world;
  }
}

TEST(Performance, ThousandRocksCostAtMostTwiceTen) {
  const RunSummary few = timed_run("rocks.world", 8.0, {{"rocks.count", "10"}});
  const RunSummary many = timed_run("rocks.world", 8.0, {{"rocks.count", "1000"}});
  const double ratio = many.cpu_time_s / few.cpu_time_s;
  std::printf("10 rocks: %.3f s cpu, 1000 rocks: %.3f s cpu, ratio %.2f (collide %.1f vs %.1f us per step)\n",
              few.cpu_time_s, many.cpu_time_s, ratio, few.mean_collide_us, many.mean_collide_us);
  EXPECT_LE(ratio, 2.0);
}

}  // namespace
}  // namespace mobmanip::sim::test
