#pragma once
/// \file
/// \brief The rover as loaded from urdf/rover.urdf: links, joints, inertias, meshes, and the semantic
/// parts the simulator and controllers need (wheels, steering, rockers, bogies, arm as a DH chain).
///
/// Frames: every link's frame as in the URDF; `Joint::origin` is the joint (child link) frame in the
/// parent link frame; the body frame is the root link `base_link` (x forward, y left, z up).
/// Units: m, rad, kg, kg m^2.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mobmanip/dh.hpp"
#include "mobmanip/joint_type.hpp"
#include "mobmanip/paper_arm.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"
#include "mobmanip/sim/arm_vector.hpp"
#include "mobmanip/sim/sensors.hpp"

namespace mobmanip::sim {

/// A triangle mesh (from assimp): vertices and normals in the mesh file's frame, scale applied.
struct Mesh {
  std::string path;  ///< absolute path of the file it came from
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;  ///< one per vertex
  std::vector<std::uint32_t> indices;    ///< three per triangle, counter-clockwise seen from outside
};

/// Mass properties of a link.
struct Inertial {
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< m, centre of mass in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m^2, about the com, link-frame axes
};

/// The shape of a visual or collision element.
enum class GeometryType { Box, Cylinder, Sphere, Mesh };

/// One visual or collision element of a link.
struct Geometry {
  GeometryType type = GeometryType::Box;
  Frame origin;                                        ///< element frame in the link frame
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< m, full extents (Box)
  double radius = 0.0;                                 ///< m (Cylinder: about its local z axis; Sphere)
  double length = 0.0;                                 ///< m (Cylinder, along local z)
  int mesh = -1;                                       ///< index into RoverModel::meshes (Mesh)
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};        ///< visual colour
};

struct Link {
  std::string name;
  Inertial inertial;
  std::vector<Geometry> visuals;
  std::vector<Geometry> collisions;
  int parent_joint = -1;  ///< index into RoverModel::joints; -1 for the root
};

/// The joint types of the URDF: the kinematics library's one enumeration (mobmanip/joint_type.hpp).
using mobmanip::JointType;

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Frame origin;                                     ///< joint frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the joint frame
  double lower = 0.0, upper = 0.0;                  ///< rad or m (Revolute, Prismatic)
  double effort = 0.0;                              ///< N m or N
  double velocity = 0.0;                            ///< rad/s or m/s
  int mimic_joint = -1;                             ///< URDF <mimic>: q = multiplier * q_mimic + offset
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
};

/// Side index for the left/right pairs below.
enum Side : int { kLeft = 0, kRight = 1 };

/// \brief The whole rover. Indices refer to `links` / `joints`; wheel arrays use Table 2 numbering - 1.
struct RoverModel {
  std::string urdf_path;
  std::vector<Link> links;  ///< links[0] is the root, base_link
  std::vector<Joint> joints;
  std::vector<Mesh> meshes;

  // The parts by role (docs/robot.md "Roles": the URDF's <mobmanip_rover>, or the conventional names).
  std::array<int, kWheelCount> wheel_joints{};  ///< the continuous drive joints (wheel_1_joint .. wheel_6_joint)
  std::array<int, kWheelCount> steer_joints{};  ///< the steering joints, -1 for the middle wheels 2 and 5
  std::array<int, 2> rocker_joints{};           ///< left, right rocker pivots
  std::array<int, 2> bogie_joints{};            ///< left, right bogie pivots
  int differential_joint = -1;                  ///< the rocker joint that mimics the other by -1
  std::vector<int> arm_joints;                  ///< the arm's joints, base to tip; empty: no arm
  int tool_link = -1;                           ///< the arm's tool link; -1 without an arm
  /// rad/s: the drive motors' torque-speed line (<mobmanip_rover><drive no_load_speed>): the torque a
  /// wheel motor can give falls linearly from its joint's effort (the stall torque) to 0 at this rate;
  /// 0: a constant limit, the effort at any rate
  double wheel_no_load_speed = 0.0;
  /// The sensors the rover carries (<mobmanip_rover><sensors>, docs/robot.md; each spec's `file` the
  /// URDF's path); none without it. A world's <sensors> overrides them (merge_sensors()).
  SensorsSpec sensors;

  DhChain<5> arm;  ///< Table 1 chain derived from the URDF arm joint origins (when arm_dof() == 5)
  /// The arm's lengths when it is of the paper's family (PaperArm::parameters_of(arm)): it then has the
  /// closed-form FK and IK of mobmanip::PaperArm; empty otherwise or without an arm
  std::optional<PaperArmParameters> arm_closed_form;
  Frame arm_base;                ///< arm DH frame 0 in the body frame
  RockerBogieGeometry geometry;  ///< a, b, c, wheel radii and steering limits derived from the URDF

  double total_mass = 0.0;                             ///< kg
  Eigen::Vector3d com_zero = Eigen::Vector3d::Zero();  ///< m, body frame, all joints at zero

  /// The arm's joint count: 0 (no arm) or 5 (an arm of Table 1's form, `arm`).
  int arm_dof() const { return static_cast<int>(arm_joints.size()); }
  bool has_arm() const { return !arm_joints.empty(); }

  /// Index of the link / joint with this name, or -1.
  int link_index(const std::string& name) const {
    for (std::size_t i = 0; i < links.size(); ++i)
      if (links[i].name == name) return static_cast<int>(i);
    return -1;
  }
  int joint_index(const std::string& name) const {
    for (std::size_t i = 0; i < joints.size(); ++i)
      if (joints[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace mobmanip::sim
