#pragma once
// What a geom is, packed into its ODE user data (internal): the builders tag their geoms, the contact
// stage reads the tags back.
//
// The user data of a geom packs its tag (low 8 bits, + 1) and the radius of a sphere about its origin
// that bounds it (micrometres, the bits above; 0 = unbounded: planes, heightfields). The broad phase
// tests bounding boxes; the spheres reject most of the pairs whose boxes overlap only by their corners
// before the (costly, for convex rocks: libccd) narrow phase runs.
// The radius is clamped to [0, kMaxBoundRadius] before the conversion (world limits keep real geoms far
// inside it), and the bits are packed unsigned: no overflow, no shift of a negative value.

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mobmanip/rocker_bogie_geometry.hpp"

namespace mobmanip::sim::physics {

/// The tags: wheel i is kTagWheel0 + i; the rover's other geoms, static obstacles, the ground (plane and
/// heightfields, static too) and dynamic obstacles.
enum GeomTag : std::intptr_t { kTagWheel0 = 0, kTagRover = 16, kTagStatic = 32, kTagGround = 40, kTagDynamic = 48 };

inline constexpr double kMaxBoundRadius = 1e9;  // m: 1e15 micrometres, well within 55 bits

/// The user data of a geom with `tag` bounded by a sphere of `bound_radius` (m, 0 = unbounded).
inline void* tag_ptr(std::intptr_t tag, double bound_radius = 0.0) {
  const double r_m = std::isfinite(bound_radius) ? std::clamp(bound_radius, 0.0, kMaxBoundRadius) : kMaxBoundRadius;
  const auto r = static_cast<std::uintptr_t>(std::llround(r_m * 1e6));
  return reinterpret_cast<void*>((r << 8) | static_cast<std::uintptr_t>(tag + 1));
}
/// The tag of a geom tagged by tag_ptr().
inline std::intptr_t geom_tag(dGeomID g) {
  return (reinterpret_cast<std::intptr_t>(dGeomGetData(g)) & 0xff) - 1;
}
/// The bounding sphere radius of a geom tagged by tag_ptr(), m (0 = unbounded).
inline double geom_bound(dGeomID g) {
  return static_cast<double>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g)) >> 8) * 1e-6;
}
/// The wheel (0 .. kWheelCount - 1) a tag names, or -1.
inline int wheel_of_tag(std::intptr_t tag) {
  return tag >= kTagWheel0 && tag < kTagWheel0 + kWheelCount ? static_cast<int>(tag - kTagWheel0) : -1;
}

}  // namespace mobmanip::sim::physics
