// A ray through a heightfield's cells (a 2D digital differential analyser) against their two triangles.

#include "ray_heightfield.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mobmanip::sim::physics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// the ray in grid units: x and y in cells from the grid's first sample, z in metres above its centre
struct GridRay {
  Eigen::Vector3d o, d;
};

// where the ray meets the plane through three surface points, if it lies in the triangle `inside` accepts
// (its cell coordinates u, v in [0, 1]) and within [lo, hi]
template <class Inside>
double triangle_hit(const GridRay& r, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                    double lo, double hi, int i, int j, Inside inside) {
  const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
  const double along = n.dot(r.d);
  if (along == 0.0) return kInf;
  const double t = n.dot(p0 - r.o) / along;
  if (!(t >= lo && t <= hi)) return kInf;
  const double u = r.o.x() + t * r.d.x() - i, v = r.o.y() + t * r.d.y() - j;
  return inside(u, v) ? t : kInf;
}

// the nearer hit of cell (i, j)'s two triangles within [lo, hi]
double cell_hit(const detail::HeightGrid& g, const GridRay& r, int i, int j, double lo, double hi) {
  const auto h = [&](int a, int b) { return g.heights[static_cast<std::size_t>(b * g.nx + a)]; };
  const double h00 = h(i, j), h10 = h(i + 1, j), h01 = h(i, j + 1), h11 = h(i + 1, j + 1);
  const double z0 = r.o.z() + lo * r.d.z(), z1 = r.o.z() + hi * r.d.z();
  if (std::min(z0, z1) > std::max({h00, h10, h01, h11}) || std::max(z0, z1) < std::min({h00, h10, h01, h11}))
    return kInf;
  const Eigen::Vector3d p00(i, j, h00), p10(i + 1, j, h10), p01(i, j + 1, h01), p11(i + 1, j + 1, h11);
  constexpr double e = 1e-12;  // shared edges belong to both triangles
  const double a = triangle_hit(r, p00, p10, p11, lo, hi, i, j,
                                [](double u, double v) { return v >= -e && u <= 1.0 + e && v <= u + e; });
  const double b = triangle_hit(r, p00, p11, p01, lo, hi, i, j,
                                [](double u, double v) { return u >= -e && v <= 1.0 + e && u <= v + e; });
  return std::min(a, b);
}

// clips [lo, hi] to the slab lo_x <= o + t d <= hi_x of one axis; false when nothing is left
bool clip(double o, double d, double lo_x, double hi_x, double& lo, double& hi) {
  if (d == 0.0) return o >= lo_x && o <= hi_x;
  double t1 = (lo_x - o) / d, t2 = (hi_x - o) / d;
  if (t1 > t2) std::swap(t1, t2);
  lo = std::max(lo, t1);
  hi = std::min(hi, t2);
  return lo <= hi;
}

}  // namespace

double ray_heightfield(const detail::HeightGrid& g, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_min,
                       double t_max) {
  if (g.nx < 2 || g.ny < 2) return kInf;
  const double cx = g.size_x / (g.nx - 1), cy = g.size_y / (g.ny - 1);  // m per cell
  // grid units: t is unchanged (the ray is o + t d in both), only the axes are scaled
  const GridRay r{Eigen::Vector3d((o.x() - g.centre.x() + 0.5 * g.size_x) / cx,
                                  (o.y() - g.centre.y() + 0.5 * g.size_y) / cy, o.z() - g.centre.z()),
                  Eigen::Vector3d(d.x() / cx, d.y() / cy, d.z())};
  double lo = t_min, hi = t_max;
  if (!clip(r.o.x(), r.d.x(), 0.0, g.nx - 1.0, lo, hi) || !clip(r.o.y(), r.d.y(), 0.0, g.ny - 1.0, lo, hi) ||
      !clip(r.o.z(), r.d.z(), g.min_height, g.max_height, lo, hi))
    return kInf;
  // the first cell, then one cell boundary at a time in the order the ray crosses them
  const double x = r.o.x() + lo * r.d.x(), y = r.o.y() + lo * r.d.y();
  int i = std::clamp(static_cast<int>(std::floor(x)), 0, g.nx - 2),
      j = std::clamp(static_cast<int>(std::floor(y)), 0, g.ny - 2);
  const int si = r.d.x() > 0.0 ? 1 : -1, sj = r.d.y() > 0.0 ? 1 : -1;
  const double dtx = r.d.x() != 0.0 ? std::fabs(1.0 / r.d.x()) : kInf,
               dty = r.d.y() != 0.0 ? std::fabs(1.0 / r.d.y()) : kInf;
  double next_x = r.d.x() != 0.0 ? ((si > 0 ? i + 1 : i) - r.o.x()) / r.d.x() : kInf;
  double next_y = r.d.y() != 0.0 ? ((sj > 0 ? j + 1 : j) - r.o.y()) / r.d.y() : kInf;
  double t0 = lo;
  for (;;) {
    const double t1 = std::min({next_x, next_y, hi});
    // a hit on a cell boundary may round to either side of it: each cell is tested a little beyond its ends
    const double t = cell_hit(g, r, i, j, std::max(t_min, t0 - 1e-9), std::min(t_max, t1 + 1e-9));
    if (t < kInf) return t;
    if (t1 >= hi) return kInf;
    if (next_x <= next_y) {
      i += si;
      next_x += dtx;
    } else {
      j += sj;
      next_y += dty;
    }
    if (i < 0 || j < 0 || i > g.nx - 2 || j > g.ny - 2) return kInf;
    t0 = t1;
  }
}

}  // namespace mobmanip::sim::physics
