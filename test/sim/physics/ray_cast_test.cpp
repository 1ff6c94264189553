// The lidars' ray cast (closed forms for planes and boxes, bounding volumes before ODE's collider) against
// ODE's ray collider on every geom, in a world with every kind of obstacle.

#include "physics/ray_cast.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "../sim_test_util.hpp"
#include "mobmanip/detail/random.hpp"
#include "physics/terrain_builder.hpp"
#include "physics_test_util.hpp"

namespace mobmanip::sim::physics::test {
namespace {

using sim::test::rover_line;
using sim::test::world_from_text;

// ground, a heightfield beside it, stairs, a ramp, static and pushable boxes, convex and trimesh rocks
const char* kEverything =
    "<ground height=\"0\"/>"
    "<heightfield size=\"6 6\" samples=\"31 31\" position=\"-6 0 0.1\" amplitude=\"0.6\" feature=\"1.5\" "
    "octaves=\"2\" seed=\"3\" flat_radius=\"0\"/>"
    "<stairs position=\"1 -3 0\" yaw_deg=\"20\" steps=\"3\" rise=\"0.16\" run=\"0.5\" width=\"1.5\" landing=\"1\"/>"
    "<ramp position=\"1 3 0\" yaw_deg=\"-30\" length=\"2\" width=\"1\" height=\"0.4\"/>"
    "<box position=\"3 0 0.4\" size=\"0.5 0.8 0.8\" rpy_deg=\"10 20 30\"/>"
    "<box position=\"2 1 0.2\" size=\"0.4 0.4 0.4\" mass=\"3\"/>"
    "<rocks count=\"25\" seed=\"3\" size=\"0.1 0.4\" region=\"-2 -2 5 2\" shape=\"convex\"/>"
    "<rocks count=\"15\" seed=\"4\" size=\"0.1 0.4\" region=\"-2 -2 5 2\" shape=\"trimesh\"/>";

// 4000 rays from random points above the ground and the heightfield in random directions (half of them downwards, where
// they hit): the fast cast and ODE's agree within 1e-9 m, hit or miss alike, also with a range_min.
TEST(RayCaster, AgreesWithOdesRayColliderOnEveryKindOfGeom) {
  const WorldDescription world = world_from_text(rover_line("position=\"40 40 0\"") + kEverything);
  WorldHandle ode = make_ode_world();
  SceneDescription scene;
  Terrain terrain(world, ode.get(), scene, 0);
  RayCaster caster(terrain);
  mobmanip::detail::SplitMix64 rng(17);
  int hits = 0, misses = 0;
  for (int origin = 0; origin < 200; ++origin) {
    Eigen::Vector3d o(rng.uniform(-8.0, 5.0), rng.uniform(-3.5, 3.5), rng.uniform(0.2, 1.5));
    o.z() += terrain.height(o.x(), o.y());  // above the heightfield (a sensor inside the terrain sees nothing sure)
    const double range_max = rng.uniform(1.0, 8.0), range_min = origin % 2 ? 0.0 : rng.uniform(0.0, 0.5);
    caster.prepare(o, range_max);
    for (int k = 0; k < 20; ++k) {
      const double z = rng.uniform(-1.0, k % 2 ? 0.0 : 1.0), phi = rng.uniform(0.0, 6.283185307179586);
      const Eigen::Vector3d d(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
      const double fast = caster.cast(d, range_min, range_max);
      const double want = caster.cast_ode(o, d, range_min, range_max);
      if (std::isinf(want)) {
        EXPECT_TRUE(std::isinf(fast)) << o.transpose() << " / " << d.transpose() << ": " << fast;
        ++misses;
      } else {
        EXPECT_NEAR(fast, want, 1e-9) << o.transpose() << " / " << d.transpose();
        EXPECT_GE(fast, range_min);
        EXPECT_LE(fast, range_max);
        ++hits;
      }
    }
  }
  EXPECT_GT(hits, 1500);
  EXPECT_GT(misses, 300);
}

// The heightfield march alone, on a finer grid (0.1 m cells, hills of 0.5 m): 1500 grazing rays (up to
// 17 deg below the horizon, up to 6 m) from points 0.05 .. 0.6 m above the surface cross many cells
// before they hit; the march and ODE's collider agree within 1e-9 m.
TEST(RayCaster, MarchesThroughAHeightfieldAsOdeCollidesWithIt) {
  const WorldDescription world = world_from_text(
      rover_line("position=\"40 40 0\"") +
      "<heightfield size=\"6 5\" samples=\"61 51\" position=\"0.5 -0.2 0.3\" amplitude=\"0.5\" feature=\"1\" "
      "octaves=\"3\" seed=\"8\" flat_radius=\"0\"/>");
  WorldHandle ode = make_ode_world();
  SceneDescription scene;
  Terrain terrain(world, ode.get(), scene, 0);
  RayCaster caster(terrain);
  mobmanip::detail::SplitMix64 rng(5);
  int hits = 0;
  for (int origin = 0; origin < 60; ++origin) {
    Eigen::Vector3d o(rng.uniform(-2.4, 3.4), rng.uniform(-2.6, 2.2), rng.uniform(0.05, 0.6));
    o.z() += terrain.height(o.x(), o.y());
    caster.prepare(o, 6.0);
    for (int k = 0; k < 25; ++k) {
      const double z = rng.uniform(-0.3, 0.0), phi = rng.uniform(0.0, 6.283185307179586);
      const Eigen::Vector3d d(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
      const double fast = caster.cast(d, 0.0, 6.0), want = caster.cast_ode(o, d, 0.0, 6.0);
      if (std::isinf(want)) {
        EXPECT_TRUE(std::isinf(fast)) << o.transpose() << " / " << d.transpose() << ": " << fast;
      } else {
        EXPECT_NEAR(fast, want, 1e-9) << o.transpose() << " / " << d.transpose();
        ++hits;
      }
    }
  }
  EXPECT_GT(hits, 600);
}

}  // namespace
}  // namespace mobmanip::sim::physics::test
