// The step loop does not allocate once warmed up: physics step, contacts, state read-out and the mission
// controller (drive, arm line, reach). malloc is interposed in this executable and counted while stepping;
// allocations made on purpose in the counted region show that the counter sees them.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>

#include "mobmanip/sim/sensor_images.hpp"
#include "sim_test_util.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MOBMANIP_SIM_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define MOBMANIP_SIM_COUNT_MALLOC 0
#endif
#endif
#ifndef MOBMANIP_SIM_COUNT_MALLOC
#define MOBMANIP_SIM_COUNT_MALLOC 1
#endif

namespace {
std::atomic<long> g_mallocs{0};
std::atomic<bool> g_counting{false};
}  // namespace

#if MOBMANIP_SIM_COUNT_MALLOC
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
#endif

namespace mobmanip::sim::test {
namespace {

// every sensor of <sensors> at the physics rate, with noise (a camera at 100 Hz)
void add_every_sensor(WorldDescription& world) {
  SensorsSpec& s = world.sensors;
  for (AngleSensorSpec* a : {&s.steering, &s.suspension, &s.arm_encoders}) {
    a->enabled = true;
    a->rate_hz = 1.0 / world.physics.dt;
    a->noise = 1e-3;
    a->resolution = 1e-3;
  }
  s.imu.enabled = s.encoders.enabled = true;
  s.imu.rate_hz = s.encoders.rate_hz = 1.0 / world.physics.dt;
  s.imu.accel_noise_density = s.imu.gyro_noise_density = 1e-3;
  s.imu.accel_bias_random_walk = s.imu.gyro_bias_random_walk = 1e-4;
  LidarSpec& l = s.lidars.emplace_back();  // a small 3D lidar: its scan casts into buffers made up front
  l.name = "lidar";
  l.rate_hz = 1.0 / world.physics.dt;
  l.channels = 4;
  l.beams = 64;
  l.elevation_min = -0.5;
  l.noise = 0.01;
  CameraSensorSpec& c = s.cameras.emplace_back();  // a camera at 100 Hz drawn by FlatImages
  c.name = "camera";
  c.rate_hz = 100.0;
  c.width = 32;
  c.height = 24;
  c.depth_noise = 0.01;
}

// A renderer that draws a grey image 2 m deep, allocating nothing.
class FlatImages : public SensorImageRenderer {
 public:
  void begin(const SceneDescription&, const std::vector<CameraSensorSpec>&, const std::string&) override {}
  void render(std::size_t, const ScenePoses&, CameraImage& image) override {
    std::fill(image.rgb.begin(), image.rgb.end(), std::uint8_t{128});
    std::fill(image.depth.begin(), image.depth.end(), 2.0f);
  }
};

// mallocs counted while stepping `counted_steps` after `warm_steps`; with `allocate_on_purpose` the counted
// region also makes one malloc and one operator new of its own, in the middle of the stepping; with
// `sensors` every sensor samples every step.
long mallocs_while_stepping(const std::string& world_file, int warm_steps, int counted_steps,
                            bool allocate_on_purpose = false, bool sensors = false) {
  WorldDescription world = load_world(source_path("worlds/" + world_file));
  if (sensors) add_every_sensor(world);
  FlatImages images;
  Simulation sim(world, load_rover_model(world.rover.urdf), &images);
  MissionController ctl;
  ctl.start(sim.model(), sim.world());
  RoverCommand c;
  c.arm_q = sim.state().arm_q;
  for (int i = 0; i < warm_steps + counted_steps; ++i) {
    if (i == warm_steps) {
      g_mallocs = 0;
      g_counting = true;
    }
    if (i % 10 == 0) {
      ctl.update(sim.state(), c);
      sim.set_command(c);
    }
    sim.step();
    if (allocate_on_purpose && i == warm_steps + counted_steps / 2) {
      void* volatile block = std::malloc(64);  // volatile: the pair cannot be optimised away
      std::free(block);
      int* volatile object = new int(7);
      delete object;
    }
  }
  g_counting = false;
  return g_mallocs.load();
}

TEST(SimNoAllocation, StepLoopDoesNotAllocateOnceWarm) {
  if (!MOBMANIP_SIM_COUNT_MALLOC) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  EXPECT_EQ(mallocs_while_stepping("rocks.world", 3000, 4000), 0) << "rocks: driving among rocks";
  EXPECT_EQ(mallocs_while_stepping("reach.world", 3000, 9000), 0) << "reach: driving, turning, arm IK";
  EXPECT_EQ(mallocs_while_stepping("stairs.world", 3000, 4000), 0) << "stairs";
  EXPECT_EQ(mallocs_while_stepping("rocks.world", 3000, 4000, false, true), 0) << "rocks, every sensor";
}

// The counter counts: the same counted region with two allocations made in it on purpose (a malloc, and
// an operator new, which allocates through malloc) reports exactly those two.
TEST(SimNoAllocation, CounterSeesAllocationsMadeInTheCountedRegion) {
  if (!MOBMANIP_SIM_COUNT_MALLOC) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  EXPECT_EQ(mallocs_while_stepping("rocks.world", 3000, 1000, true), 2);
}

}  // namespace
}  // namespace mobmanip::sim::test
