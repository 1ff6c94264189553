#pragma once
/// \file
/// \brief The rover in an ODE world: build it from a RoverModel and a WorldDescription, command its
/// actuators, step it, read its state. No ODE type appears here (pimpl).
///
/// Physics (docs/simulator.md): every moving URDF joint is an ODE hinge (slider for prismatic) with its
/// limits; links joined by fixed joints are merged into one rigid body. Wheels are velocity motors and
/// steering / arm joints position servos, both ODE joint motors bounded by the URDF effort. The rocker
/// differential is a real linkage: a bar hinged to the body about the body x axis, tied to a lever on
/// each rocker by a massless rod (dJointDBall), so the two rockers turn by opposite angles relative to
/// the body, i.e. body pitch = mean of the rockers' world pitch angles.
/// World frame: x forward at spawn, y left, z up. Units: m, s, rad, kg, N, N m.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/dh.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"
#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/sensor_images.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim {

/// What the controller asks of the actuators; held until the next command.
struct RoverCommand {
  std::array<double, kWheelCount> wheel_rate{};  ///< rad/s, wheel spin about its axle (positive drives forward)
  std::array<double, kWheelCount> steer{};       ///< rad, steering angle targets (ignored for fixed wheels)
  /// rad, arm joint targets: one per arm joint (RoverModel::arm_dof()), or empty: the arm keeps the
  /// targets it had (a wheels-only controller need not know the arm)
  ArmVector arm_q;
  /// rad/s, feed-forward rates: as many as arm_q, or empty for none
  ArmVector arm_qd;
};

/// \brief The structural joints whose loads the state reports (RoverState::joint_loads), by role: the
/// rocker and bogie pivots, the differential's bar hinge, the steering joints of wheels 1, 3, 4, 6 and
/// the arm joints base to tip.
enum class LoadJoint : int {
  RockerLeft,
  RockerRight,
  BogieLeft,
  BogieRight,
  Differential,
  Steer1,
  Steer3,
  Steer4,
  Steer6,
  Arm1,  ///< Arm1 + k: arm joint k + 1 (k < kMaxArmJoints)
};
/// How many LoadJoint slots there are (the arm's kMaxArmJoints included).
inline constexpr int kLoadJointCount = static_cast<int>(LoadJoint::Arm1) + kMaxArmJoints;
/// The name of load joint `index` in telemetry columns and the summary: rocker_left, rocker_right,
/// bogie_left, bogie_right, differential, steer_1, steer_3, steer_4, steer_6, arm_1 .. arm_7.
const char* load_joint_name(int index);

/// \brief The reaction a joint transmits: the force and torque the joint applies to its child body, at the
/// joint's anchor, in the child link's frame (URDF: the joint frame). At rest it carries the weight of
/// everything beyond the joint: the force points up and the torque is that weight's moment about the anchor.
struct JointLoad {
  bool present = false;                              ///< the rover has this joint and it moves (not merged)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< N, child link frame
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< N m, about the anchor, child link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< the joint axis, child link frame (unit)
  /// N m, the torque about the axis: the motor's (or the limit's) torque on the child
  double axial_torque() const { return torque.dot(axis); }
  /// N m, |the torque perpendicular to the axis|: the bending moment the bearings carry
  double moment() const { return (torque - axial_torque() * axis).norm(); }
};

/// \brief The simulator's own state of the rover (exact: ground truth). What a real rover could measure
/// of it is in `sensors` (the world's <sensors>, noisy and sampled at their rates).
struct RoverState {
  double time = 0.0;                                           ///< s since the start
  Frame body;                                                  ///< base_link in the world
  double roll = 0.0, pitch = 0.0, yaw = 0.0;                   ///< rad, Z-Y-X Euler angles of `body`
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   ///< m/s, base_link origin, world frame
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s, world frame
  std::array<double, kWheelCount> wheel_rate{};                ///< rad/s, measured
  std::array<double, kWheelCount> wheel_angle{};               ///< rad, accumulated spin
  std::array<double, kWheelCount> steer{};                     ///< rad, measured (0 for fixed wheels)
  std::array<double, 2> rocker{};                              ///< rad, rocker joint angles (left, right)
  std::array<double, 2> bogie{};                               ///< rad, bogie joint angles (left, right)
  ArmVector arm_q;                                             ///< rad, one per arm joint
  Eigen::Vector3d tool = Eigen::Vector3d::Zero();              ///< m, tool point in the world
  std::array<Eigen::Vector3d, kWheelCount> wheel_centre{};     ///< m, world
  std::array<bool, kWheelCount> wheel_contact{};               ///< the wheel touched something in the last 0.1 s
  std::array<Eigen::Vector3d, kWheelCount> wheel_ground{};     ///< m, world: last contact point (or below the centre)
  // soft soil (<soil>, docs/terramechanics.md); all false / 0 in a world without soil, but wheel_slip
  bool has_soil = false;                            ///< the world has soil (its telemetry has the soil's columns)
  std::array<bool, kWheelCount> wheel_on_soil{};    ///< the wheel's centre is over a soil patch
  std::array<double, kWheelCount> wheel_sinkage{};  ///< m, below the undisturbed soil surface (0: not touching it)
  std::array<double, kWheelCount> wheel_rut{};      ///< m, the depth of the rut the wheel rolls in (pre-sinkage)
  /// longitudinal slip (r w - v) / max(|r w|, |v|), v the wheel centre's speed along its rolling
  /// direction: the soil model's on soil (-1 .. 1); on rigid ground while the wheel touches (0 in the air or
  /// when both speeds are below 2 cm/s), -1 .. 1 while rim and centre move the same way and up to +-2 when
  /// they move opposite ways (a wheel driven forward while it slides back off a rock)
  std::array<double, kWheelCount> wheel_slip{};
  std::array<double, kWheelCount> wheel_soil_force{};  ///< N, the soil's normal force on the wheel
  // loads (docs/simulator.md, "Loads"): from the joints' and contacts' reaction forces of the last step
  /// N m, the drive motor's torque on the wheel about its axle (positive drives forward)
  std::array<double, kWheelCount> wheel_motor_torque{};
  /// N, world: the ground's and obstacles' force on the wheel (rigid contacts, and the soil's on soil)
  std::array<Eigen::Vector3d, kWheelCount> wheel_contact_force{};
  /// N, the normal forces of the wheel's contacts summed (each along its own normal; the soil's normal
  /// force on soil); 0 in the air
  std::array<double, kWheelCount> wheel_normal_force{};
  std::array<JointLoad, kLoadJointCount> joint_loads{};  ///< indexed by LoadJoint
  bool log_loads = false;                         ///< the world's telemetry has the loads' columns (<telemetry loads>)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< m, whole-rover centre of mass, world
  int contacts = 0;                               ///< contact points this step
  /// The sensor readings after this step (Simulation::sensors(); never null once a Simulation filled the
  /// state): each group with the time of its last sample, `present` false for a sensor the world lacks.
  /// It points into the Simulation, so a copy of the state sees later readings.
  const SensorReadings* sensors = nullptr;
};

/// Where the step time goes (wall clock, accumulated over all steps so far).
struct StepTiming {
  double collide_s = 0.0;  ///< s, actuators and collision detection (contact joints created)
  double solve_s = 0.0;    ///< s, dWorldQuickStep
  double state_s = 0.0;    ///< s, reading the state back and sampling the sensors
  long contacts = 0;       ///< contact points, summed over the steps
};

/// \brief The simulated world. Construction builds everything; step() advances by dt; never allocates
/// on the step path once the contact buffers have grown to their working size.
class Simulation {
 public:
  /// The sensors simulated are the rover's (`model.sensors`, from its URDF) with the world's over them
  /// (merge_sensors()); world() has them merged.
  /// \throws InputError when the model and the world cannot be combined (e.g. a missing wheel joint), or
  /// the world or the rover has cameras (they need the constructor below).
  Simulation(const WorldDescription& world, const RoverModel& model);
  /// \brief With the renderer of the world's cameras (`<camera>` in `<sensors>`; may be null in a world
  /// without them): begun here, then called on each step a camera is due. It must outlive the Simulation.
  /// \throws InputError as above, or from `cameras->begin()`.
  Simulation(const WorldDescription& world, const RoverModel& model, SensorImageRenderer* cameras);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Sets the actuator targets used from the next step on.
  /// \throws std::invalid_argument when arm_q is neither empty nor one value per arm joint
  ///         (RoverModel::arm_dof()), or arm_qd neither as many as arm_q nor none.
  void set_command(const RoverCommand& command);
  /// Advances the world by one step of `dt()`.
  void step();

  const RoverState& state() const;
  /// The sensors' last readings (also state().sensors).
  const SensorReadings& sensors() const;
  const RoverModel& model() const;
  /// The world as simulated: the one given, its `sensors` merged with the rover's (merge_sensors()).
  const WorldDescription& world() const;
  double dt() const;
  long steps() const;
  /// True while every body's pose and velocity is finite.
  bool finite() const;
  /// Largest |linear velocity| (m/s) and |angular velocity| (rad/s) over the rover's bodies.
  void max_speeds(double& linear, double& angular) const;

  /// Accumulated step timing.
  const StepTiming& timing() const;

  /// Angle (rad or m) and rate of any moving model joint (index into model().joints).
  double joint_position(int joint) const;
  double joint_rate(int joint) const;
  /// World pose of any model link.
  Frame link_pose(int link) const;
  /// Height of the terrain (ground plane, heightfields; not obstacles) below (x, y), m.
  double terrain_height(double x, double y) const;
  /// The surface of the soil at (x, y): the terrain's height minus the ruts pressed into it there, m.
  double soil_surface(double x, double y) const;

  /// The static scene for a renderer (links are the bodies, in model link order).
  const SceneDescription& scene() const;
  /// The current pose of every scene body.
  void scene_poses(ScenePoses& poses) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Z-Y-X Euler angles (roll, pitch, yaw) of a rotation, rad.
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& r);
/// The rotation of Z-Y-X Euler angles (roll, pitch, yaw), rad.
Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

}  // namespace mobmanip::sim
