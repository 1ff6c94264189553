// Ray casts against the obstacles: closed forms for planes and boxes, ODE's collider behind bounding
// volumes for the rest.

#include "ray_cast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom_tag.hpp"
#include "ode_convert.hpp"
#include "ray_heightfield.hpp"
#include "terrain_builder.hpp"

namespace mobmanip::sim::physics {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// The parameter interval [t_near, t_far] of the ray o + t d inside the slab |x_i| <= h_i of every axis
// (o, d, h in the box's own axes); false when the ray misses.
bool slab_interval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& h, double& t_near,
                   double& t_far) {
  t_near = -kInf;
  t_far = kInf;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::fabs(o[i]) > h[i]) return false;
      continue;
    }
    const double inv = 1.0 / d[i];
    double t1 = (-h[i] - o[i]) * inv, t2 = (h[i] - o[i]) * inv;
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
    if (t_near > t_far) return false;
  }
  return true;
}

// the first surface crossing of an interval [t_near, t_far] within [lo, hi]: the entry, or the exit when
// the ray starts inside; +inf for none
double first_crossing(double t_near, double t_far, double lo, double hi) {
  const double t = t_near >= lo ? t_near : t_far;
  return t >= lo && t <= hi ? t : kInf;
}

// false when the ray's stretch [lo, hi] stays clear of the sphere (c - o, r)
bool may_hit_sphere(const Eigen::Vector3d& oc, double r, const Eigen::Vector3d& dir, double lo, double hi) {
  const double tc = oc.dot(dir);
  if (tc < lo - r || tc > hi + r) return false;
  return oc.squaredNorm() - tc * tc <= r * r;
}

}  // namespace

RayCaster::RayCaster(const Terrain& terrain) : grids_(&terrain.height_grids()) {
  const int n = dSpaceGetNumGeoms(terrain.static_space());
  for (int i = 0; i < n; ++i) geoms_.push_back(dSpaceGetGeom(terrain.static_space(), i));
  for (const auto& d : terrain.dynamic_obstacles()) geoms_.push_back(d.geom);
  planes_.reserve(geoms_.size());
  boxes_.reserve(geoms_.size());
  others_.reserve(geoms_.size());
  sector_range_.reserve(geoms_.size());
  sector_start_.assign(kSectors + 1, 0);
  sector_fill_.assign(kSectors, 0);
  sector_items_.reserve(geoms_.size() * static_cast<std::size_t>(kSectors));
  ray_ = dCreateRay(nullptr, 1.0);
  dGeomRaySetFirstContact(ray_, 0);  // every contact
  dGeomRaySetBackfaceCull(ray_, 0);  // no back-face culling
  dGeomRaySetClosestHit(ray_, 1);    // trimeshes: the nearest triangle
}

RayCaster::~RayCaster() {
  dGeomDestroy(ray_);
}

void RayCaster::add_candidate(dGeomID g, double max_range) {
  const int cls = dGeomGetClass(g);
  if (cls == dHeightfieldClass) return;  // cast() marches through the terrain's samples
  if (cls == dPlaneClass) {
    dVector4 p;
    dGeomPlaneGetParams(g, p);
    planes_.push_back({Eigen::Vector3d(p[0], p[1], p[2]), p[3]});
    return;
  }
  const Eigen::Vector3d centre = to_eigen(dGeomGetPosition(g));
  if (cls == dBoxClass) {
    dVector3 lengths;
    dGeomBoxGetLengths(g, lengths);
    const Eigen::Vector3d half = 0.5 * to_eigen(lengths);
    if ((centre - origin_).norm() - half.norm() > max_range) return;
    boxes_.push_back({to_eigen_rotation(dGeomGetRotation(g)), centre, half, half.norm()});
    return;
  }
  Other o{g, centre, geom_bound(g), {}};
  dGeomGetAABB(g, o.aabb.data());
  // the distance from the origin to the box (0 inside)
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double e = std::max({o.aabb[2 * i] - origin_[i], 0.0, origin_[i] - o.aabb[2 * i + 1]});
    d2 += e * e;
  }
  if (d2 > max_range * max_range) return;
  others_.push_back(o);
}

void RayCaster::prepare(const Eigen::Vector3d& origin, double max_range) {
  origin_ = origin;
  planes_.clear();
  boxes_.clear();
  others_.clear();
  for (dGeomID g : geoms_) add_candidate(g, max_range);
  sort_into_sectors();
}

int RayCaster::sector_of(double azimuth) const {
  const double s = std::floor((azimuth + kPi) * (kSectors / (2.0 * kPi)));
  return static_cast<int>(std::clamp(s, 0.0, static_cast<double>(kSectors - 1)));
}

// each geom of others_ into the sectors its xy shadow spans (all of them when the origin is inside the
// shadow, or for a heightfield), a counting pass, then the fill (compressed rows)
void RayCaster::sort_into_sectors() {
  sector_range_.clear();
  for (const Other& o : others_) {
    const double dx = o.centre.x() - origin_.x(), dy = o.centre.y() - origin_.y(), d = std::hypot(dx, dy);
    if (o.radius <= 0.0 || d <= o.radius) {
      sector_range_.push_back({0, kSectors - 1});
      continue;
    }
    const double centre = std::atan2(dy, dx), half = std::asin(o.radius / d) + 1e-9;
    const double lo = centre - half, hi = centre + half;  // within (-2 pi, 2 pi)
    sector_range_.push_back({sector_of(lo < -kPi ? lo + 2.0 * kPi : lo), sector_of(hi > kPi ? hi - 2.0 * kPi : hi)});
  }
  const auto for_each_sector = [](const std::array<int, 2>& r, auto f) {
    for (int s = r[0];; s = (s + 1) % kSectors) {
      f(s);
      if (s == r[1]) break;
    }
  };
  std::fill(sector_start_.begin(), sector_start_.end(), 0);
  for (const auto& r : sector_range_)
    for_each_sector(r, [&](int s) { ++sector_start_[static_cast<std::size_t>(s) + 1]; });
  for (int s = 0; s < kSectors; ++s)
    sector_start_[static_cast<std::size_t>(s) + 1] += sector_start_[static_cast<std::size_t>(s)];
  sector_items_.resize(static_cast<std::size_t>(sector_start_.back()));
  std::copy(sector_start_.begin(), sector_start_.end() - 1, sector_fill_.begin());
  for (std::size_t i = 0; i < sector_range_.size(); ++i)
    for_each_sector(sector_range_[i], [&](int s) {
      sector_items_[static_cast<std::size_t>(sector_fill_[static_cast<std::size_t>(s)]++)] = static_cast<int>(i);
    });
}

double RayCaster::cast(const Eigen::Vector3d& dir, double range_min, double range_max) {
  double best = kInf;
  for (const Plane& p : planes_) {
    const double along = p.n.dot(dir);
    if (along == 0.0) continue;
    const double t = (p.d - p.n.dot(origin_)) / along;
    if (t >= range_min && t <= range_max) best = std::min(best, t);
  }
  for (const Box& b : boxes_) {
    const Eigen::Vector3d oc = b.centre - origin_;
    if (!may_hit_sphere(oc, b.radius, dir, range_min, std::min(best, range_max))) continue;
    double t_near = 0.0, t_far = 0.0;
    if (slab_interval(b.axes.transpose() * -oc, b.axes.transpose() * dir, b.half, t_near, t_far))
      best = std::min(best, first_crossing(t_near, t_far, range_min, range_max));
  }
  for (const auto& grid : *grids_)
    best = std::min(best, ray_heightfield(grid, origin_, dir, range_min, std::min(best, range_max)));
  const int sector = sector_of(std::atan2(dir.y(), dir.x()));
  const int* item = sector_items_.data() + sector_start_[static_cast<std::size_t>(sector)];
  const int* end = sector_items_.data() + sector_start_[static_cast<std::size_t>(sector) + 1];
  for (; item != end; ++item) {
    const Other& o = others_[static_cast<std::size_t>(*item)];
    const double hi = std::min(best, range_max);
    if (o.radius > 0.0) {
      if (!may_hit_sphere(o.centre - origin_, o.radius, dir, range_min, hi)) continue;
    } else {
      const Eigen::Vector3d c(0.5 * (o.aabb[0] + o.aabb[1]), 0.5 * (o.aabb[2] + o.aabb[3]),
                              0.5 * (o.aabb[4] + o.aabb[5]));
      const Eigen::Vector3d h(0.5 * (o.aabb[1] - o.aabb[0]), 0.5 * (o.aabb[3] - o.aabb[2]),
                              0.5 * (o.aabb[5] - o.aabb[4]));
      double t_near = 0.0, t_far = 0.0;
      if (!slab_interval(origin_ - c, dir, h, t_near, t_far) || t_far < range_min || t_near > hi) continue;
    }
    best = std::min(best, ode_hit(o.geom, origin_, dir, range_min, hi));
  }
  return best;
}

double RayCaster::ode_hit(dGeomID geom, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double range_min,
                          double range_max) {
  if (!(range_max > range_min)) return kInf;
  const Eigen::Vector3d start = origin + range_min * dir;
  dGeomRaySet(ray_, start.x(), start.y(), start.z(), dir.x(), dir.y(), dir.z());
  dGeomRaySetLength(ray_, range_max - range_min);
  const int n = dCollide(ray_, geom, static_cast<int>(contacts_.size()), contacts_.data(), sizeof(dContactGeom));
  double best = kInf;
  for (int i = 0; i < n; ++i) best = std::min(best, static_cast<double>(contacts_[static_cast<std::size_t>(i)].depth));
  return range_min + best;
}

double RayCaster::cast_ode(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double range_min,
                           double range_max) {
  double best = kInf;
  for (dGeomID g : geoms_) best = std::min(best, ode_hit(g, origin, dir, range_min, range_max));
  return best;
}

}  // namespace mobmanip::sim::physics
