#pragma once
// A ray against a heightfield's triangles (internal): a march through the cells the ray's xy projection
// crosses, in order, testing the two triangles of each cell the way ODE cuts them in this simulator
// (the diagonal from sample (ix, iy) to (ix + 1, iy + 1): docs/rendering.md, kMirrored).

#include <Eigen/Core>

#include "../terrain.hpp"

namespace mobmanip::sim::physics {

/// \brief The smallest t in [t_min, t_max] at which o + t d (d a unit vector) meets the surface of `grid`
/// (from above or below), or +inf. Nothing outside the grid's extent.
double ray_heightfield(const detail::HeightGrid& grid, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min,
                       double t_max);

}  // namespace mobmanip::sim::physics
