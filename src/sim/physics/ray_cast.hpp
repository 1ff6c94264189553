#pragma once
// Ray casts against the world outside the rover (internal): the lidars' rays. The rover's own geoms live
// in its own space and are never candidates, so a ray never returns the rover.
//
// cast() is the fast path: the ground plane and boxes (stairs, ramps, boxes) are intersected in closed
// form, heightfields by a march through their cells (ray_heightfield.hpp: ODE's ray against a heightfield
// tests every cell of the ray's bounding box, hours for a 3D scan of a 301 x 301 field); every other geom
// (rocks: convex or trimesh) is first rejected by its bounding sphere (geom_tag.hpp) and only then handed
// to ODE's own ray collider (dCollide with a dRay).
// prepare() also sorts those geoms into azimuth sectors about the origin: the xy projection of a ray is a
// half-line at the ray's azimuth, which meets the xy shadow of a sphere (a disc of radius r at distance
// d) only within asin(r / d) of the disc's azimuth, so a ray looks only at the geoms of its sector.
// cast_ode() is the reference: ODE's ray against every geom, no shortcut (the tests compare the two).

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>
#include <deque>
#include <vector>

#include "../terrain.hpp"
#include "ode_handles.hpp"

namespace mobmanip::sim::physics {

class Terrain;

/// \brief The nearest surface along a ray, among the static and dynamic obstacles of a Terrain.
/// No allocation after construction.
class RayCaster {
 public:
  /// The geoms of `terrain` (the static space's and the dynamic obstacles'); the terrain must outlive it.
  explicit RayCaster(const Terrain& terrain);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /// \brief Selects what rays from `origin` (m, world) reaching `max_range` (m) can hit, with the dynamic
  /// obstacles where they are now. Call before cast() whenever the origin or the obstacles moved.
  void prepare(const Eigen::Vector3d& origin, double max_range);
  /// \brief The distance (m) from the prepared origin along the unit vector `dir` to the nearest surface
  /// crossing in [range_min, range_max] (range_max at most prepare()'s), or +inf when there is none.
  double cast(const Eigen::Vector3d& dir, double range_min, double range_max);
  /// The same answer from ODE's ray collider against every geom (the reference; slow).
  double cast_ode(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double range_min, double range_max);

 private:
  struct Plane {  // n . p = d
    Eigen::Vector3d n;
    double d;
  };
  struct Box {  // axes: the columns of `axes`; centre, half extents
    Eigen::Matrix3d axes;
    Eigen::Vector3d centre, half;
    double radius;
  };
  struct Other {  // a geom for ODE's collider, behind its bounding sphere (radius > 0) or box
    dGeomID geom;
    Eigen::Vector3d centre;
    double radius;
    std::array<dReal, 6> aabb;
  };

  static constexpr int kSectors = 256;  // azimuth sectors of 2 pi / kSectors

  void sort_into_sectors();
  int sector_of(double azimuth) const;
  double ode_hit(dGeomID geom, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double range_min,
                 double range_max);
  void add_candidate(dGeomID g, double max_range);

  const std::deque<detail::HeightGrid>* grids_;  // the terrain's heightfields
  std::vector<dGeomID> geoms_;                   // static, then dynamic
  std::vector<Plane> planes_;
  std::vector<Box> boxes_;
  std::vector<Other> others_;
  std::vector<int> sector_start_;  // the geoms of sector s: others_[sector_items_[sector_start_[s] ..]]
  std::vector<int> sector_items_;
  std::vector<int> sector_fill_;                  // the fill pass's next slot per sector
  std::vector<std::array<int, 2>> sector_range_;  // per geom of others_: first and last sector (wrapping)
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  dGeomID ray_ = nullptr;  // not in any space
  std::array<dContactGeom, 16> contacts_{};
};

}  // namespace mobmanip::sim::physics
