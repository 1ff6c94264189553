#pragma once
// Merging the contact points of one wheel against one geom (internal; plain data, no ODE).
//
// A wheel is a point contact in the kinematic model (and a tyre's patch is short): the points ODE puts on
// a cylinder's two rim edges are merged into one on the wheel's mid-plane when their normals agree within
// ~15 deg (flat ground, a step's tread); points on different faces stay apart (a step's edge and its
// tread). The merged point is the mean position at the largest depth.

#include <Eigen/Core>

namespace mobmanip::sim::physics {

/// One contact point as the narrow phase reports it.
struct ContactPoint {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();      ///< m, world
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, world
  double depth = 0.0;                                 ///< m, penetration
};

/// Two points merge when the dot product of their normals exceeds this (cos 15 deg).
inline constexpr double kMergeNormalCosine = 0.966;

/// \brief Merges `points[0 .. n)` in place, in order: each point joins the first merged point before it
/// whose normal agrees within kMergeNormalCosine, else starts a new one. A merged point's position is
/// the mean of its members' positions; its depth and normal are those of its deepest member (the first
/// of equal depths). `merge_count` (n entries, scratch) ends with each merged point's member count.
/// \return the number of merged points, now in points[0 .. return).
int merge_wheel_contacts(ContactPoint* points, int* merge_count, int n);

}  // namespace mobmanip::sim::physics
