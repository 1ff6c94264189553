// The terrain stage: its height queries give the generator's heights, and ODE collides with the same
// heights (the heightfield's rows land where the world file puts them).

#include "physics/terrain_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "../sim_test_util.hpp"
#include "physics_test_util.hpp"

namespace mobmanip::sim::physics::test {
namespace {

using sim::test::rover_line;
using sim::test::world_from_text;

// a 4 m x 3 m heightfield of 9 x 7 samples (0.5 m cells), its level 0 at z = 0.3, centred at (1, -2),
// with no flat patch around the spawn (which is far away anyway), and a ground plane at z = 0.1
const char* kHeightfield =
    "<ground height=\"0.1\"/><heightfield size=\"4 3\" samples=\"9 7\" position=\"1 -2 0.3\" amplitude=\"0.6\" "
    "feature=\"1.5\" octaves=\"2\" seed=\"3\" flat_radius=\"0\"/>";

class TerrainHeight : public ::testing::Test {
 protected:
  void SetUp() override {
    world = world_from_text(rover_line("position=\"20 20 0\"") + kHeightfield);
    grid = detail::make_height_grid(world.heightfields[0], world.rover.position.head<2>(), world.path);
    terrain.emplace(world, ode.get(), scene, 0);
  }
  // the world position of sample (ix, iy): the grid spans its size about its centre
  Eigen::Vector2d sample_xy(int ix, int iy) const { return {-1.0 + 0.5 * ix, -3.5 + 0.5 * iy}; }
  double sample_z(int ix, int iy) const { return 0.3 + grid.heights[static_cast<std::size_t>(iy * 9 + ix)]; }

  WorldDescription world;
  detail::HeightGrid grid;
  WorldHandle ode = make_ode_world();
  SceneDescription scene;
  std::optional<Terrain> terrain;
};

TEST_F(TerrainHeight, AtTheSamplesIsTheGeneratorsHeightOrTheGroundAboveIt) {
  ASSERT_EQ(grid.nx, 9);
  ASSERT_EQ(grid.ny, 7);
  int below_ground = 0, above_ground = 0;
  for (int iy = 0; iy < 7; ++iy)
    for (int ix = 0; ix < 9; ++ix) {
      const Eigen::Vector2d p = sample_xy(ix, iy);
      EXPECT_NEAR(terrain->height(p.x(), p.y()), std::max(0.1, sample_z(ix, iy)), 1e-12) << ix << ", " << iy;
      (sample_z(ix, iy) < 0.1 ? below_ground : above_ground) += 1;
    }
  EXPECT_GT(above_ground, 10);  // not vacuous: the heights vary, some below the ground, most above it
  EXPECT_GT(below_ground, 0);
}

TEST_F(TerrainHeight, InsideACellIsTheBilinearMeanOfItsCorners) {
  for (int iy = 0; iy + 1 < 7; ++iy)
    for (int ix = 0; ix + 1 < 9; ++ix) {
      const double mean =
          0.25 * (sample_z(ix, iy) + sample_z(ix + 1, iy) + sample_z(ix, iy + 1) + sample_z(ix + 1, iy + 1));
      const Eigen::Vector2d p = sample_xy(ix, iy) + Eigen::Vector2d(0.25, 0.25);
      EXPECT_NEAR(terrain->height(p.x(), p.y()), std::max(0.1, mean), 1e-12) << ix << ", " << iy;
    }
}

TEST_F(TerrainHeight, OutsideTheHeightfieldIsTheGround) {
  EXPECT_DOUBLE_EQ(terrain->height(-1.01, -2.0), 0.1);
  EXPECT_DOUBLE_EQ(terrain->height(1.0, -0.49), 0.1);
  EXPECT_DOUBLE_EQ(terrain->height(100.0, 100.0), 0.1);
}

// A vertical ray cast from above each sample onto the static space: ODE's heightfield has the terrain's
// heights there (its rows in the world's order, not mirrored), and the ground plane is under it. A ray
// exactly on the grid's +x or -y edge misses ODE's last cells, so those samples are cast a micrometre
// inside, along the edge (where the surface is linear: the terrain's height there is exact).
TEST_F(TerrainHeight, OdeCollidesWithTheSameHeights) {
  dGeomID ray = dCreateRay(nullptr, 10.0);
  for (int iy = 0; iy < 7; ++iy)
    for (int ix = 0; ix < 9; ++ix) {
      const Eigen::Vector2d p = sample_xy(ix, iy) + Eigen::Vector2d(ix == 8 ? -1e-6 : 0.0, iy == 0 ? 1e-6 : 0.0);
      dGeomRaySet(ray, p.x(), p.y(), 5.0, 0.0, 0.0, -1.0);
      double top = -1e9;
      auto on_pair = [](void* data, dGeomID a, dGeomID b) {
        dContactGeom c[4];
        const int n = dCollide(a, b, 4, c, sizeof(dContactGeom));
        for (int i = 0; i < n; ++i) *static_cast<double*>(data) = std::max(*static_cast<double*>(data), c[i].pos[2]);
      };
      dSpaceCollide2(ray, reinterpret_cast<dGeomID>(terrain->static_space()), &top, on_pair);
      const double expected = ix == 8 || iy == 0 ? terrain->height(p.x(), p.y()) : std::max(0.1, sample_z(ix, iy));
      EXPECT_NEAR(top, expected, 1e-9) << ix << ", " << iy;
    }
  dGeomDestroy(ray);
}

}  // namespace
}  // namespace mobmanip::sim::physics::test
