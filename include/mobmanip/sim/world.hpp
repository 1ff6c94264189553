#pragma once
/// \file
/// \brief The contents of a world file (docs/world-format.md): physics settings, the rover, terrain,
/// obstacles and the mission, validated and with every path made absolute.
///
/// World frame: x forward at spawn, y left, z up. Units in this struct: m, s, kg, rad (the XML file
/// writes angles in degrees, in attributes whose names end in `_deg`; the loader converts them).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mobmanip/sim/arm_vector.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "mobmanip/terramechanics.hpp"

namespace mobmanip::sim {

/// \name Limits of a world file (docs/world-format.md, "Limits"): what ODE and the step loop can take.
/// Values beyond them are input errors, never an abort inside ODE or a run that cannot finish.
///@{
inline constexpr double kMaxCoordinate = 1e5;        ///< m, every coordinate of a position (100 km from the origin)
inline constexpr double kMinExtent = 1e-3;           ///< m, the smallest size of a box, step, ramp or rock
inline constexpr double kMaxExtent = 1e4;            ///< m, the largest size of a box, ramp or heightfield
inline constexpr double kMinHeightfieldCell = 1e-3;  ///< m, the smallest heightfield cell
inline constexpr double kMinDt = 1e-5;               ///< s, the smallest physics step
/// s, the largest physics step: what the validation tests cover (flat ground stays within 0.5 deg of
/// level at it; 0.01 s tilts the rover by 47 deg)
inline constexpr double kMaxDt = 0.002;
inline constexpr int kMaxStaticRocks = 100000;  ///< rocks of one static field
inline constexpr int kMaxDynamicRocks = 1000;   ///< rocks of one dynamic field (each is a body with contacts)
inline constexpr int kMaxMarkers = 10000;       ///< markers of a world
inline constexpr double kMaxGravity = 1000.0;   ///< m/s^2, the largest gravity component
///@}

/// The broad phase of moving geoms against the static world (<physics space>).
enum class BroadPhase {
  Grid,      ///< "grid": the project's uniform grid (static_grid.hpp), the default
  QuadTree,  ///< "quadtree": ODE's quadtree space
  Hash,      ///< "hash": ODE's hash space
};
/// The shape ODE collides a rock as (<rocks shape>).
enum class RockShape {
  Convex,   ///< "convex": a convex hull, through libccd (the default)
  TriMesh,  ///< "trimesh": a triangle mesh
};
/// The frame of an arm line's end points (<arm_line frame>).
enum class TaskFrame {
  Arm,    ///< "arm": DH frame 0 of the arm (the default)
  Body,   ///< "body": the rover body (base_link)
  World,  ///< "world": fixed in the world while the rover may move
};
/// The word a world file uses for each value.
const char* to_string(BroadPhase value);
const char* to_string(RockShape value);
const char* to_string(TaskFrame value);

/// Rigid-body solver settings (<physics>).
struct PhysicsSettings {
  double dt = 0.001;                         ///< s, the fixed step of dWorldQuickStep
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< m/s^2
  int iterations = 10;                       ///< quickstep SOR-LCP iterations
  double sor = 1.3;                          ///< over-relaxation of quickstep
  double erp = 0.2;                          ///< joint error reduction (world ERP)
  double cfm = 1e-7;                         ///< joint constraint force mixing (world CFM)
  BroadPhase space = BroadPhase::Grid;       ///< static broad phase
  /// rad, `--set slope_deg`: the ground stands for a uniform slope this steep: gravity is tilted by it
  /// (see slope_rotation()), and the reported roll and pitch are measured against the tilted gravity
  double slope = 0.0;
  double slope_dir = 0.0;  ///< rad, `--set slope_dir_deg`: the uphill direction, from world +x towards +y
};

/// \brief The rotation from the simulated frame (ground level, z up) to the level frame of a slope of
/// `p.slope` rising towards `p.slope_dir`: Rz(dir) Ry(-slope) Rz(-dir). Identity when slope = 0.
Eigen::Matrix3d slope_rotation(const PhysicsSettings& p);
/// The gravity the simulation applies: `p.gravity` (level frame) turned into the simulated frame,
/// slope_rotation(p)^T * gravity.
Eigen::Vector3d effective_gravity(const PhysicsSettings& p);

/// Contact model (<contact>): friction pyramid (dContactApprox1) with the rolling direction as fdir1.
struct ContactSettings {
  double mu = 1.0;                  ///< wheel friction along the rolling direction (fdir1)
  double mu2 = 0.9;                 ///< wheel friction along the axle (lateral)
  double slip1 = 0.0;               ///< force-dependent slip along fdir1 (m/s per N), 0 = none
  double slip2 = 0.0;               ///< force-dependent lateral slip (m/s per N)
  double stiffness = 2e5;           ///< N/m, normal contact stiffness; with damping and dt gives the soft ERP/CFM
  double damping = 2e3;             ///< N s/m, normal contact damping (ERP = dt k/(dt k + c), CFM = 1/(dt k + c))
  double obstacle_mu = 0.8;         ///< friction of every non-wheel contact (body, arm against the world)
  int max_per_pair = 4;             ///< contact points kept per geom pair
  double surface_layer = 0.001;     ///< m, allowed penetration before correction
  double max_correcting_vel = 0.5;  ///< m/s, cap on the velocity contacts use to remove penetration
};

/// The rover (<rover>).
struct RoverSpawn {
  std::string urdf;                                    ///< absolute path of the URDF
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, body (base_link) origin; z is added to the ground
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       ///< rad, roll pitch yaw of the body at spawn
  double clearance = 0.01;         ///< m, height of the wheels' bottom above the terrain below them at spawn
  double speed = 0.3;              ///< m/s, default cruise speed of drive tasks
  double wheel_radius = 0.0;       ///< m, overrides every wheel's radius when > 0
  double wheel_torque = 0.0;       ///< N m, overrides the wheel motors' torque limit (the stall torque) when > 0
  double no_load_speed = 0.0;      ///< rad/s, overrides the wheel motors' no-load speed (RoverModel) when > 0
  double steer_gain = 20.0;        ///< 1/s, steering servo proportional gain
  double arm_gain = 20.0;          ///< 1/s, arm servo proportional gain
  double brake_gain = 20.0;        ///< 1/s, a wheel commanded to 0 rad/s holds its angle with this servo gain (0: off)
  double passive_friction = 0.2;   ///< N m, Coulomb friction of the passive rocker and bogie hinges
  double control_rate = 100.0;     ///< Hz, how often the controller runs
  bool suspension_locked = false;  ///< `--set suspension.locked=1`: rockers and bogies held rigid at spawn
  bool has_arm_q = false;          ///< `--set arm.q=...` given: the arm starts at arm_q
  ArmVector arm_q;                 ///< rad, initial arm joints (one per arm joint, checked at build)
};

/// An infinite ground plane (<ground>).
struct GroundPlane {
  bool enabled = false;
  double height = 0.0;  ///< m
};

/// A heightfield (<heightfield>): procedural value noise, or a grey PNG.
struct HeightfieldSpec {
  int line = 0;                                        ///< line in the world file, for messages
  std::string png;                                     ///< absolute path, empty = procedural
  Eigen::Vector2d size{20.0, 20.0};                    ///< m, extent along x and y
  int samples_x = 201, samples_y = 201;                ///< grid samples (PNG: its width and height)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, centre of the grid; z = height of value 0
  double amplitude = 0.2;                              ///< m, peak-to-peak height (noise), or height of white (PNG)
  double feature = 2.0;                                ///< m, wavelength of the coarsest noise octave
  int octaves = 3;                                     ///< noise octaves, each half the wavelength and amplitude
  std::uint64_t seed = 1;                              ///< noise seed
  double flat_radius = 1.5;                            ///< m, around the rover spawn the noise fades to 0
};

/// Rocks scattered at random (<rocks>).
struct RockField {
  int line = 0;
  int count = 10;
  std::uint64_t seed = 1;
  double size_min = 0.05, size_max = 0.15;      ///< m, range of the rocks' diameter (uniform)
  Eigen::Vector4d region{2.0, -1.5, 8.0, 1.5};  ///< m, x_min y_min x_max y_max
  double density = 2600.0;                      ///< kg/m^3 (rocks with density 0 are static)
  bool dynamic = false;                         ///< rocks move when pushed (else static obstacles)
  RockShape shape = RockShape::Convex;
  double embed = 0.3;  ///< fraction of a rock's height sunk into the ground
};

/// A straight flight of steps (<stairs>).
struct StairsSpec {
  int line = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, centre of the foot of the first step
  double yaw = 0.0;                                    ///< rad, climbing direction
  int steps = 3;
  double rise = 0.16;    ///< m per step
  double run = 0.6;      ///< m per step (tread depth)
  double width = 1.8;    ///< m
  double landing = 2.0;  ///< m, the top platform length
};

/// A ramp (<ramp>): a tilted box whose top face rises from the ground to `height` over `length`.
struct RampSpec {
  int line = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, centre of the ramp's foot edge on the ground
  double yaw = 0.0;                                    ///< rad, uphill direction
  double length = 2.0;                                 ///< m, horizontal length
  double width = 1.5;                                  ///< m
  double height = 0.3;                                 ///< m, rise at the top edge
};

/// A box (<box>), static unless it has a mass.
struct BoxSpec {
  int line = 0;
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, centre
  Eigen::Vector3d size{0.2, 0.2, 0.2};                 ///< m, full extents
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       ///< rad
  double mass = 0.0;                                   ///< kg, 0 = static
  Eigen::Vector4f rgba{0.6f, 0.6f, 0.65f, 1.0f};
};

/// A visual-only marker sphere (<marker>), e.g. the point to reach.
struct MarkerSpec {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius = 0.02;
  Eigen::Vector4f rgba{0.9f, 0.2f, 0.1f, 1.0f};
};

/// \brief A patch of soft soil (<soil>, docs/terramechanics.md): over its region the wheels meet the soil's
/// terramechanics model (terramechanics.hpp) instead of the rigid contact with the ground plane or
/// heightfields; obstacles (rocks, stairs, ramps, boxes) keep their rigid contacts. The soil lies on the
/// terrain's surface and deforms: the wheels leave ruts on a grid that later wheels feel.
struct SoilSpec {
  int line = 0;
  std::string type;                                  ///< the preset it starts from (soil_preset), or "custom"
  SoilParameters params;                             ///< the preset's values with the element's overrides
  Eigen::Vector4d region{-10.0, -10.0, 10.0, 10.0};  ///< m, x_min y_min x_max y_max
  double cell = 0.02;                                ///< m, spacing of the rut grid
  double damping = 400.0;                            ///< N s/m, per wheel along the surface normal
  double rebound = 0.0;  ///< fraction of a rut's depth the soil recovers once a wheel has passed, 0..1
  bool deform = true;    ///< wheels leave ruts (false: the soil keeps its surface)
  int points = 12;       ///< quadrature nodes on each side of the max-stress angle
  double v_min = 0.05;   ///< m/s, the speed below which slip is regularised (wheel_slip; see docs/terramechanics.md)
};

/// The most rut-grid nodes of one <soil> (4 bytes each).
inline constexpr double kMaxSoilNodes = 16e6;

/// \brief The rig of the single-wheel soil bench (docs/terramechanics.md, section 3): the wheel, the vertical
/// load it carries and the carriage's speed, and how long each slip point settles and is measured.
/// `<wheel_bench>` sets it in a world; run_wheel_bench() (wheel_bench.hpp) runs it.
struct WheelBenchRig {
  WheelShape wheel{0.1, 0.08};  ///< m, radius and width
  double wheel_mass = 1.0;      ///< kg (the load includes it)
  double load = 50.0;           ///< N, the vertical load on the wheel (the wheel and its sled weigh load / g)
  double speed = 0.05;          ///< m/s, the carriage's forward speed
  double settle = 1.5;          ///< s at each slip before measuring
  double measure = 1.0;         ///< s of averaging at each slip
};

/// \brief A single-wheel bench world's `<wheel_bench>`: the rig and the slips it is driven at, slip_min,
/// slip_min + slip_step, ... up to slip_max (wheel_bench_slips()). A world with one has no rover: it
/// takes only `<physics>` and one `<soil>` besides (docs/world-format.md).
struct WheelBenchElement : WheelBenchRig {
  bool enabled = false;
  int line = 0;            ///< of the element, for messages
  double slip_min = 0.05;  ///< the first slip
  double slip_max = 0.8;   ///< the last slip (at least slip_min)
  double slip_step = 0.05;
};

/// A fixed camera (<camera>), selected with `rover_sim --camera NAME`; visual only.
struct CameraSpec {
  int line = 0;
  std::string name;
  Eigen::Vector3d eye{-4.0, -4.0, 3.0};              ///< m, world
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< m, world
  double fov_deg = 50.0;                             ///< vertical field of view (deg)
};

/// One step of the mission (children of <mission>).
struct MissionTask {
  enum class Type { DriveTo, TurnInPlace, ArmLine, ArmJoints, Reach, Wait, Teleop };
  Type type = Type::Wait;
  int line = 0;
  std::string name;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< DriveTo: goal (x, y); Reach: world point; ArmLine: end
  Eigen::Vector3d from = Eigen::Vector3d::Zero();   ///< ArmLine: start (when has_from)
  bool has_from = false;
  TaskFrame frame = TaskFrame::Arm;  ///< ArmLine: frame of from/to
  double speed = 0.0;                ///< m/s (DriveTo, ArmLine); 0 = default
  double rate = 0.4;                 ///< rad/s (TurnInPlace)
  double heading = 0.0;              ///< rad (TurnInPlace: absolute world yaw to reach)
  double tolerance = 0.05;           ///< m (DriveTo, Reach) or rad (TurnInPlace)
  double duration = 0.0;             ///< s (Wait; ArmJoints: move time)
  double timeout = 0.0;              ///< s, the task fails when it takes longer; 0 = none
  Eigen::Matrix<double, 5, 1> q = Eigen::Matrix<double, 5, 1>::Zero();  ///< rad (ArmJoints)
  std::string device = "auto";                                          ///< Teleop: auto | joystick | keyboard | none
};

/// When the run ends early (<outcome>).
struct OutcomeSettings {
  double tip_angle = 1.0472;         ///< rad, |roll| or |pitch| beyond this is tipped_over (60 deg)
  double stuck_time = 8.0;           ///< s, driving without moving stuck_distance in this time is stuck
  double stuck_distance = 0.05;      ///< m
  double max_linear_speed = 20.0;    ///< m/s, a body faster than this has diverged
  double max_angular_speed = 400.0;  ///< rad/s
};

/// A whole world file.
struct WorldDescription {
  std::string path;              ///< absolute path of the world file
  std::string name;              ///< <world name>, or the file stem
  double duration = 30.0;        ///< s, default run length
  std::uint64_t seed = 1;        ///< base seed; each random element mixes in its own seed
  double telemetry_rate = 50.0;  ///< Hz
  bool telemetry_loads = false;  ///< <telemetry loads>: the loads' columns (motor torques, joint reactions)
  PhysicsSettings physics;
  ContactSettings contact;
  RoverSpawn rover;
  GroundPlane ground;
  std::vector<HeightfieldSpec> heightfields;
  std::vector<RockField> rocks;
  std::vector<StairsSpec> stairs;
  std::vector<RampSpec> ramps;
  std::vector<BoxSpec> boxes;
  std::vector<SoilSpec> soils;  ///< <soil> patches, the first containing a wheel applies
  std::vector<MarkerSpec> markers;
  std::vector<CameraSpec> cameras;
  std::vector<MissionTask> mission;
  OutcomeSettings outcome;
  SensorsSpec sensors;  ///< <sensors>: none unless declared
  /// <wheel_bench>: the world is the single-wheel soil bench, not a rover (`rover` stays empty)
  WheelBenchElement wheel_bench;
};

/// \brief Reads and validates a world file.
/// \throws InputError "FILE:LINE: message" on a syntax error, an unknown element or attribute, a bad or
///         non-finite number, a value out of range, or a missing referenced file.
WorldDescription load_world(const std::string& path);

/// \brief Parses a world from XML text (`path` names it in messages and anchors relative paths).
WorldDescription parse_world(const std::string& xml, const std::string& path);

/// The kind of value a parameter takes.
enum class ParameterType { Number, Integer, Boolean, List };
/// "number", "integer", "boolean" or "list".
const char* to_string(ParameterType type);

/// \brief One parameter a run can override with `--set KEY=VALUE`: one row of the parameter schema
/// (`rover_sim --set help [--json]`, docs/simulator.md).
struct ParameterInfo {
  std::string key;  ///< `physics.dt`, `friction`, `arm.q`, ...; "" for an attribute `--set` does not reach
  ParameterType type = ParameterType::Number;
  std::string unit;             ///< "s", "m", "deg", "N m", ... ("" for none)
  double min = 0.0, max = 0.0;  ///< the accepted range (a list: of each element)
  bool has_default = true;      ///< false: the default comes from the rover's URDF or the world's elements
  double default_value = 0.0;   ///< the value a world file that says nothing gets (a list: of each element)
  int count = 1;                ///< values of a List (comma-separated)
  std::string applies_to;       ///< the world element the key changes ("stairs", "rocks", ...), "" = always there
  std::string help;             ///< one line
  /// The world-file element and attribute of the value (`physics` and `dt`), "" when it is not one
  /// attribute (`friction`, `arm.q`); the file writes it in `unit` and within [min, max] as `--set` does.
  std::string element, attribute;
};

/// The parameter schema: every key apply_world_override() accepts, in a fixed order.
const std::vector<ParameterInfo>& world_parameters();

/// \brief The schema's world-file attributes: every numeric attribute of <world>, <physics>, <contact>,
/// <rover>, <ground>, <heightfield>, <soil>, <rocks>, <stairs>, <ramp>, <box>, <marker>, <camera>, <outcome>,
/// <telemetry>, <wheel_bench>, the mission tasks and the single sensors of <sensors> (<imu> .. <force_torque>)
/// that is one number, with
/// its `--set` key where it has one ("" otherwise). load_world() reads and range-checks them from these
/// rows, so an attribute and its key accept the same values.
const std::vector<ParameterInfo>& world_file_parameters();

/// \brief Applies one `--set KEY=VALUE` override.
/// \throws InputError "option --set: ..." for an unknown key, a bad or out-of-range value, or a key whose
///         element the world does not have (`rocks.count` on a world without <rocks>).
void apply_world_override(WorldDescription& world, const std::string& key, const std::string& value);

/// The schema as text, one line per key: key, type, unit, default, range, help.
std::string world_parameters_text();
/// \brief The schema as one JSON object: {"parameters": [{"key", "type", "unit", "default", "min", "max",
/// "count" (lists), "applies_to", "element", "attribute", "help"}, ...]}; "default" is null where the URDF or
/// the world decides it; "element" and "attribute" name where a world file sets the value ("" when no single
/// attribute does).
std::string world_parameters_json();

/// \brief Finds a world file: `name` as given, then in ./worlds/, then in `installed_dir`; a relative
/// name without an extension is then tried the same way as NAME.world.
/// \return The path found, or an empty string.
std::string find_world_file(const std::string& name, const std::string& installed_dir);

/// \brief Finds a world file as `--world` does: find_world_file() with the `worlds/` folder of each data
/// folder (package_path.hpp) in turn.
/// \throws InputError "WHAT: no world file 'NAME' (looked as given, in ./worlds/, in ...)".
std::string find_world(const std::string& name, const std::string& what);

}  // namespace mobmanip::sim
