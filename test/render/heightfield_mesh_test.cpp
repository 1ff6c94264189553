#include "mobmanip/render/heightfield_mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

ms::SceneHeightfield random_field(int nx, int ny, std::uint32_t seed) {
  ms::SceneHeightfield hf;
  hf.samples_x = nx;
  hf.samples_y = ny;
  hf.size_x = 0.5 * (nx - 1);
  hf.size_y = 0.25 * (ny - 1);
  hf.centre = Eigen::Vector3d(1.0, -2.0, 0.3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> h(-0.4f, 0.4f);
  for (int i = 0; i < nx * ny; ++i) hf.heights.push_back(h(rng));
  return hf;
}

// ODE's rule, written from its description: in sample units (u, v) of cell (x, z) the surface is the plane
// through (x, z), (x+1, z), (x, z+1) when du + dv < 1, else the one through (x+1, z+1), (x+1, z), (x, z+1).
double ode_height(const ms::SceneHeightfield& hf, double u, double v) {
  const int x = std::min(static_cast<int>(std::floor(u)), hf.samples_x - 2);
  const int z = std::min(static_cast<int>(std::floor(v)), hf.samples_y - 2);
  const double du = u - x, dv = v - z;
  auto H = [&](int i, int j) {
    return static_cast<double>(hf.heights[static_cast<std::size_t>(j * hf.samples_x + i)]);
  };
  if (du + dv < 1.0) return H(x, z) + (H(x + 1, z) - H(x, z)) * du + (H(x, z + 1) - H(x, z)) * dv;
  return H(x + 1, z + 1) + (H(x + 1, z) - H(x + 1, z + 1)) * (1.0 - dv) + (H(x, z + 1) - H(x + 1, z + 1)) * (1.0 - du);
}

// Height of the triangle list under world (x, y): barycentric interpolation on the triangle containing it.
bool mesh_height(const ms::SceneHeightfield& hf, const std::vector<std::uint32_t>& indices, double x, double y,
                 double* z) {
  for (std::size_t i = 0; i < indices.size(); i += 3) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) {
      const auto id = static_cast<int>(indices[i + static_cast<std::size_t>(k)]);
      p[k] = mr::heightfield_sample(hf, id % hf.samples_x, id / hf.samples_x).cast<double>();
    }
    const Eigen::Vector2d a = p[0].head<2>(), b = p[1].head<2>(), c = p[2].head<2>(), q(x, y);
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    const double l1 = ((q - a).x() * (c - a).y() - (q - a).y() * (c - a).x()) / det;
    const double l2 = ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / det;
    if (l1 >= -1e-9 && l2 >= -1e-9 && l1 + l2 <= 1 + 1e-9) {
      *z = p[0].z() + l1 * (p[1].z() - p[0].z()) + l2 * (p[2].z() - p[0].z());
      return true;
    }
  }
  return false;
}

TEST(HeightfieldMesh, TrianglesMatchOdesCellSplit) {
  const auto hf = random_field(7, 5, 3);
  std::vector<std::uint32_t> indices;
  mr::triangulate_heightfield(hf, &indices);
  ASSERT_EQ(indices.size(), 6u * 4u * 2u * 3u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double x0 = hf.centre.x() - hf.size_x / 2, y0 = hf.centre.y() - hf.size_y / 2;
  const double dx = hf.size_x / (hf.samples_x - 1), dy = hf.size_y / (hf.samples_y - 1);
  for (int trial = 0; trial < 500; ++trial) {
    const double u = u01(rng) * (hf.samples_x - 1), v = u01(rng) * (hf.samples_y - 1);
    double z_mesh = 0.0, z_fn = 0.0;
    ASSERT_TRUE(mesh_height(hf, indices, x0 + u * dx, y0 + v * dy, &z_mesh));
    ASSERT_TRUE(mr::heightfield_height_at(hf, x0 + u * dx, y0 + v * dy, &z_fn));
    const double z_ode = hf.centre.z() + ode_height(hf, u, v);
    EXPECT_NEAR(z_mesh, z_ode, 1e-5) << "u " << u << " v " << v;
    EXPECT_NEAR(z_fn, z_ode, 1e-9);
  }
}

TEST(HeightfieldMesh, TrianglesAreCounterClockwiseFromAbove) {
  for (auto diagonal : {ms::HeightfieldDiagonal::kOde, ms::HeightfieldDiagonal::kMirrored}) {
    auto hf = random_field(4, 4, 5);
    hf.diagonal = diagonal;
    std::vector<std::uint32_t> indices;
    mr::triangulate_heightfield(hf, &indices);
    for (std::size_t i = 0; i < indices.size(); i += 3) {
      auto p = [&](std::size_t k) {
        const auto id = static_cast<int>(indices[i + k]);
        return mr::heightfield_sample(hf, id % hf.samples_x, id / hf.samples_x);
      };
      EXPECT_GT((p(1) - p(0)).cross(p(2) - p(0)).z(), 0.0f);
    }
  }
}

TEST(HeightfieldMesh, MirroredDiagonalCutsTheOtherWay) {
  ms::SceneHeightfield hf;
  hf.samples_x = hf.samples_y = 2;
  hf.size_x = hf.size_y = 1.0;
  hf.heights = {0.0f, 0.0f, 0.0f, 1.0f};  // only (1, 1) raised
  double z = 0.0;
  // at the cell centre: the ODE cut (1,0)-(0,1) is flat there, the mirrored cut (0,0)-(1,1) is at 0.5
  ASSERT_TRUE(mr::heightfield_height_at(hf, 0.0, 0.0, &z));
  EXPECT_NEAR(z, 0.0, 1e-12);
  hf.diagonal = ms::HeightfieldDiagonal::kMirrored;
  ASSERT_TRUE(mr::heightfield_height_at(hf, 0.0, 0.0, &z));
  EXPECT_NEAR(z, 0.5, 1e-12);
  EXPECT_FALSE(mr::heightfield_height_at(hf, 0.6, 0.0, &z));
}

TEST(HeightfieldMesh, FullResolutionTilesCoverTheGridExactly) {
  const auto hf = random_field(21, 13, 9);  // 20 x 12 cells: partial tiles at the far edges
  const mr::TerrainMesh mesh = mr::build_terrain_mesh(hf, 8, 3);
  ASSERT_EQ(mesh.tiles.size(), 3u * 2u);
  ASSERT_EQ(mesh.positions.size(), 2u * 21u * 13u);
  // level 0, surface part only (skirt triangles use the lowered copies, index >= n)
  const auto n = static_cast<std::uint32_t>(21 * 13);
  std::vector<std::uint32_t> surface;
  for (const auto& tile : mesh.tiles) {
    ASSERT_EQ(tile.first.size(), 3u);
    for (std::uint32_t i = tile.first[0]; i < tile.first[0] + tile.count[0]; i += 3) {
      const bool skirt = mesh.indices[i] >= n || mesh.indices[i + 1] >= n || mesh.indices[i + 2] >= n;
      if (!skirt) surface.insert(surface.end(), {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]});
    }
    EXPECT_LE(tile.box_min.z(), tile.box_max.z());
  }
  std::vector<std::uint32_t> reference;
  mr::triangulate_heightfield(hf, &reference);
  EXPECT_EQ(surface.size(), reference.size());
  // same set of triangles (as sorted triples of vertex ids)
  auto canonical = [](std::vector<std::uint32_t> v) {
    std::vector<std::array<std::uint32_t, 3>> t;
    for (std::size_t i = 0; i < v.size(); i += 3) {
      std::array<std::uint32_t, 3> a = {v[i], v[i + 1], v[i + 2]};
      std::sort(a.begin(), a.end());
      t.push_back(a);
    }
    std::sort(t.begin(), t.end());
    return t;
  };
  EXPECT_EQ(canonical(surface), canonical(reference));
}

TEST(HeightfieldMesh, CoarserLevelsHaveFewerTriangles) {
  const auto hf = random_field(65, 65, 2);
  const mr::TerrainMesh mesh = mr::build_terrain_mesh(hf, 32, 4);
  for (const auto& tile : mesh.tiles) {
    for (std::size_t l = 1; l < tile.count.size(); ++l) EXPECT_LT(tile.count[l], tile.count[l - 1]);
  }
  // normals of a plane are its normal
  ms::SceneHeightfield slope;
  slope.samples_x = slope.samples_y = 5;
  slope.size_x = slope.size_y = 4.0;
  for (int iy = 0; iy < 5; ++iy)
    for (int ix = 0; ix < 5; ++ix) slope.heights.push_back(0.5f * static_cast<float>(ix));
  const mr::TerrainMesh sm = mr::build_terrain_mesh(slope, 4, 1);
  const Eigen::Vector3f expected = Eigen::Vector3f(-0.5f, 0.0f, 1.0f).normalized();
  for (std::size_t i = 0; i < 25; ++i) EXPECT_LT((sm.normals[i] - expected).norm(), 1e-5f);
}

}  // namespace
