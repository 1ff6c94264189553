#pragma once
// Terrain and shape generation for the simulator (internal; no ODE types): heightfield samples from
// seeded value noise or a PNG, convex rock hulls, and triangle meshes of primitives for the renderer.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "mobmanip/detail/random.hpp"
#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim::detail {

/// Heightfield samples in world order: heights[iy * nx + ix] at x = x0 + ix * dx, y = y0 + iy * dy.
struct HeightGrid {
  int nx = 0, ny = 0;
  double size_x = 0.0, size_y = 0.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::vector<double> heights;  ///< m, relative to centre.z()
  double min_height = 0.0, max_height = 0.0;
  /// Height (world z) at (x, y) by bilinear interpolation; -inf outside the grid.
  double height_at(double x, double y) const;
};

/// \brief Builds the grid of a <heightfield>: value noise (fading to 0 within flat_radius of `spawn_xy`)
/// or a PNG. \throws InputError for an unreadable PNG (message "FILE:LINE: ...", `world_path` and spec.line).
HeightGrid make_height_grid(const HeightfieldSpec& spec, const Eigen::Vector2d& spawn_xy,
                            const std::string& world_path);

/// A convex polyhedron: points, outward triangle faces and their planes (n . p = d, |n| = 1).
struct ConvexShape {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> faces;
  std::vector<Eigen::Vector4d> planes;
  double volume = 0.0;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< of the axis-aligned bounding box
};

/// Convex hull of a small point set in general position (brute force over triples, fine for n < 40).
ConvexShape convex_hull(const std::vector<Eigen::Vector3d>& points);

/// A rock of diameter about `size`: 14 points on a random flattened ellipsoid, hulled.
ConvexShape make_rock(mobmanip::detail::SplitMix64& rng, double size);

SceneMesh box_mesh(const Eigen::Vector3d& size);
SceneMesh cylinder_mesh(double radius, double length, int segments = 24);
SceneMesh sphere_mesh(double radius, int rings = 10, int segments = 16);
SceneMesh convex_mesh(const ConvexShape& shape);

}  // namespace mobmanip::sim::detail
