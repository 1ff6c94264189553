#pragma once
// Internal to the model loader: which URDF joints and links play which part of a rocker-bogie rover, from
// the URDF's <mobmanip_rover> element (docs/robot.md, "Roles"), or the conventional names when it has none.

#include <array>
#include <string>
#include <vector>

#include "mobmanip/rocker_bogie_geometry.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "urdf_source.hpp"

namespace tinyxml2 {
class XMLElement;
}

namespace mobmanip::sim::urdf_detail {

/// A joint or link name and the line of the element that gave it the role (0: a conventional name).
struct Role {
  std::string name;
  int line = 0;
};

/// The parts of the rover by role; wheel arrays use Table 2 numbering - 1.
struct RoverRoles {
  int line = 0;                         ///< of <mobmanip_rover>; 0 when the URDF has none
  std::array<Role, kWheelCount> wheel;  ///< the continuous drive joints
  std::array<Role, kWheelCount> steer;  ///< the steering joints; empty names for the middle wheels
  std::array<Role, 2> rocker, bogie;    ///< left, right
  Role differential;                    ///< the rocker joint that carries the <mimic> of the other
  bool has_arm = true;
  Role arm_base, tool;           ///< the arm's frame 0 link and its tool link
  std::vector<Role> arm_joints;  ///< base to tip, at most kMaxArmRoleJoints
  /// rad/s, <drive no_load_speed>: the drive motors' torque falls linearly from the wheel joints' effort
  /// (the stall torque) to 0 at this rate; 0 (no <drive>): a constant torque limit
  double no_load_speed = 0.0;
  int drive_line = 0;  ///< of <drive>; 0 when there is none
  /// <sensors>: the sensors the rover carries, each spec's `file` the URDF's; none without it
  SensorsSpec sensors;
  int sensors_line = 0;  ///< of <sensors>; 0 when there is none
};

/// The most joints an arm may have.
inline constexpr int kMaxArmRoleJoints = 7;

/// The names a rover URDF without <mobmanip_rover> uses: wheel_N_joint, steer_N_joint (N = 1, 3, 4, 6),
/// rocker_left_joint / rocker_right_joint (the right one the differential's mimic), bogie_left_joint /
/// bogie_right_joint, arm_joint_1 .. arm_joint_5 from link 'arm_base' to link 'tool'.
RoverRoles conventional_roles();

/// \brief The roles under `robot`'s <mobmanip_rover> child, or conventional_roles() when there is none.
/// \throws InputError through `src`: a second <mobmanip_rover>, a version other than 1, an unknown element
///         or attribute, a missing or empty name, a wheel number outside 1..6 or given twice, a missing
///         wheel, a steer joint on a middle wheel or missing on a corner wheel, a side other than left or
///         right or given twice, a differential that names neither rocker joint, an arm of more than
///         kMaxArmRoleJoints joints or without base or tool, one joint in two roles, a second <drive> or
///         one whose no_load_speed is not a positive finite number, a second <sensors> or one the world
///         file's <sensors> would reject (docs/world-format.md; its rates are checked against the world's
///         physics rate when a simulation is built).
RoverRoles read_rover_roles(const Source& src, const tinyxml2::XMLElement* robot);

}  // namespace mobmanip::sim::urdf_detail
