#pragma once
/// \file
/// \brief The one joint-type enumeration of the project, shared by the DH chains and the rover model (URDF).

namespace mobmanip {

/// How a joint moves (the URDF joint types the project uses).
///
/// In a DhChain (dh.hpp): Revolute and Continuous turn about z_{i-1} (theta_i = q_i + theta), Continuous
/// without limits; Prismatic slides along z_{i-1} (d_i = q_i + d); Fixed has no joint variable (theta and d
/// are constant and q_i is ignored).
enum class JointType {
  Fixed,       ///< no motion
  Revolute,    ///< rotation about the joint axis within [lower, upper]
  Continuous,  ///< rotation about the joint axis, unlimited
  Prismatic,   ///< translation along the joint axis within [lower, upper]
};

/// Human-readable name of a joint type (the URDF spelling).
inline const char* to_string(JointType t) {
  switch (t) {
    case JointType::Fixed: return "fixed";
    case JointType::Revolute: return "revolute";
    case JointType::Continuous: return "continuous";
    case JointType::Prismatic: return "prismatic";
  }
  return "unknown";
}

/// True for the joint types that rotate (Revolute, Continuous).
constexpr bool is_rotational(JointType t) {
  return t == JointType::Revolute || t == JointType::Continuous;
}

}  // namespace mobmanip
