#pragma once
// Conversions between ODE's arrays and Eigen / Frame (internal), and placing a body at a frame.

#include <ode/ode.h>

#include <Eigen/Geometry>

#include "mobmanip/dh.hpp"

namespace mobmanip::sim::physics {

/// An ODE 3-vector (dVector3, a position or a normal) as an Eigen vector.
inline Eigen::Vector3d to_eigen(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

/// An ODE rotation (dMatrix3: row-major 3x4) as an Eigen matrix.
inline Eigen::Matrix3d to_eigen_rotation(const dReal* r) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

/// An Eigen rotation as an ODE dMatrix3 (row-major 3x4, the fourth column 0).
inline void to_ode_rotation(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0.0;
  }
}

/// Places body `b` (its centre of mass) at `f`, world frame.
inline void set_body_pose(dBodyID b, const Frame& f) {
  dBodySetPosition(b, f.translation.x(), f.translation.y(), f.translation.z());
  dMatrix3 R;
  to_ode_rotation(f.rotation, R);
  dBodySetRotation(b, R);
}

}  // namespace mobmanip::sim::physics
