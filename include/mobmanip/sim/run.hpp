#pragma once
/// \file
/// \brief One simulator run, as `rover_sim` does it: load the world and the rover, step the physics,
/// run the controller, write telemetry and frames at fixed rates, detect the outcome, summarise.
///
/// Outcomes (checked after every step, in this order): `diverged` (a NaN, or a body faster than the
/// world's <outcome> limits), `tipped_over` (|roll| or |pitch| beyond tip_angle), `stuck` (the controller
/// drives but the body moved less than stuck_distance in stuck_time), `completed` (the controller
/// finished), `timeout` (the duration ran out). An interrupt (SIGINT, SIGTERM, SIGHUP in rover_sim) ends the
/// run as `timeout` with `interrupted` set. Telemetry and summary are written under temporary names and
/// renamed when complete (OutputFile); a run that fails midway keeps the telemetry rows it wrote.

#include <array>
#include <atomic>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/sensor_images.hpp"
#include "mobmanip/sim/telemetry.hpp"
#include "mobmanip/sim/teleop.hpp"
#include "mobmanip/sim/wheel_bench.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim {

/// \brief Receives what a renderer needs: the static scene once, then the body poses at the frame rate.
/// The renderer library implements it; the simulator never depends on the renderer.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Called once before the first frame.
  virtual void begin(const SceneDescription& scene) = 0;
  /// Called at the frame rate (sim time), starting at t = 0.
  virtual void frame(const ScenePoses& poses) = 0;
  /// Called once at the end of the run (also after failures); returns the number of frames written.
  virtual int end() = 0;
};

/// What the command line asks of the frames (folder, video, rate, size, camera), passed through to whoever
/// builds the FrameSink; the renderer's own settings are render::RenderOptions.
struct FrameOutputOptions {
  std::string frames_dir;  ///< --frames DIR: PNG frames
  std::string video_path;  ///< --video FILE.mp4
  int fps = 30;
  int width = 640, height = 480;  ///< pixels; 640x480 renders in real time on one core (docs/rendering.md)
  std::string camera = "chase";   ///< chase | side | top | the name of a <camera> of the world file
  bool fixed = false;             ///< a world-file camera: the three below are used
  Eigen::Vector3d fixed_eye = Eigen::Vector3d::Zero(), fixed_target = Eigen::Vector3d::UnitX();  ///< m, world
  double fov_deg = 50.0;  ///< vertical field of view (deg)
  bool enabled() const { return !frames_dir.empty() || !video_path.empty(); }
};

/// \brief Sets `output`'s camera from its name: chase, side and top stay as they are; another name must be a
/// `<camera name>` of the world file, whose eye, target and field of view are copied (`fixed` set).
/// \throws InputError "option --camera: 'NAME' is not one of ..." listing the cameras there are.
void select_world_camera(const std::string& world_path, FrameOutputOptions& output);

/// Everything a run takes. Negative numbers mean "as the world file says".
struct RunOptions {
  std::string world_path;  ///< the world file (already looked up)
  std::string rover;       ///< --rover: a URDF path or a preset name, instead of the world's; empty = the world's
  double duration = -1.0;  ///< s
  std::int64_t seed = -1;
  double dt = -1.0;                                            ///< s
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set KEY=VALUE, in order
  std::string telemetry_path;                                  ///< CSV; empty = none
  std::string summary_path;                                    ///< JSON; empty = none
  /// folder for the lidars' scan files NAME.scan and the cameras' images NAME/NNNNNN.png, NAME/NNNNNN_depth.png
  /// (docs/simulator.md, Sensors); empty = none
  std::string sensors_out_dir;
  bool progress = false;                         ///< a progress line on stderr
  const std::atomic<bool>* interrupt = nullptr;  ///< set asynchronously to stop the run
  Controller* controller = nullptr;              ///< null = MissionController
  FrameSink* frame_sink = nullptr;               ///< null = no frames
  /// draws the world's cameras (sim/sensor_images.hpp; render::SensorCameraRenderer); null = none, and then
  /// a world with a <camera> is an InputError
  SensorImageRenderer* camera_renderer = nullptr;
  /// The input of the mission's <teleop> tasks instead of a joystick or the terminal (the live viewer's
  /// keys); null = TeleopDevice::open. Not read when `controller` is set.
  TeleopDevice* teleop_device = nullptr;
  double fps = 30.0;  ///< frame rate for frame_sink (sim time)
};

/// How a run ended: the checks above, in their order (Timeout also when no check ended it).
enum class Outcome { Completed, Timeout, TippedOver, Stuck, Diverged };
/// The summary JSON's word for an outcome: "completed", "timeout", "tipped_over", "stuck", "diverged".
const char* outcome_name(Outcome outcome);
/// Writes outcome_name(outcome) (test messages, logs).
std::ostream& operator<<(std::ostream& out, Outcome outcome);

/// \brief The largest loads of a run (the summary's "loads"), from RoverState's loads after every step once
/// the rover has settled on the ground (from kLoadSettleTime on: the spawn drop is not a load of the run).
struct LoadPeaks {
  double motor_torque_nm = 0.0;                 ///< the largest |motor torque| of any wheel
  double normal_force_n = 0.0;                  ///< the largest normal force on any wheel
  double slip = 0.0;                            ///< the largest |slip| of any wheel in contact
  std::array<bool, kLoadJointCount> present{};  ///< by LoadJoint: the rover has the joint
  std::array<double, kLoadJointCount> force_n{}, moment_nm{}, torque_nm{};  ///< |force|, moment, |axial torque|
};
/// s: the loads' peaks are taken from this sim time on.
inline constexpr double kLoadSettleTime = 0.5;

/// What a wheel bench world's run measured (the summary's "wheel_bench").
struct WheelBenchCurve {
  std::string soil;                     ///< the <soil type>
  WheelBenchRig rig;                    ///< the wheel, load, speed and times
  std::size_t points_planned = 0;       ///< the slips of its <wheel_bench>
  std::vector<WheelBenchPoint> points;  ///< those measured, in order (fewer when the run was cut short)
};

/// The summary of a run (the summary JSON of docs/simulator.md).
struct RunSummary {
  std::string world;
  std::string rover;             ///< the rover's URDF (absolute path)
  int arm_joints = 0;            ///< the rover's arm joints (0: no arm)
  bool arm_closed_form = false;  ///< the arm is of the paper's family (RoverModel::arm_closed_form)
  Outcome outcome = Outcome::Timeout;
  std::uint64_t seed = 0;
  double dt = 0.0;
  long steps = 0;
  double sim_time_s = 0.0, wall_time_s = 0.0, real_time_factor = 0.0;
  double cpu_time_s = 0.0;            ///< CPU time of the running thread over the step loop
  double cpu_real_time_factor = 0.0;  ///< sim_time_s / cpu_time_s: the real-time factor on an idle core
  double distance_m = 0.0, max_roll_deg = 0.0, max_pitch_deg = 0.0;
  double min_stability_margin = 0.0;  ///< rad, the smallest force angle (Papadopoulos-Rey) seen
  double final_x = 0, final_y = 0, final_z = 0, final_roll = 0, final_pitch = 0, final_yaw = 0;  ///< m, deg
  std::vector<GoalReport> goals;
  int frames_written = 0;
  bool interrupted = false;
  long telemetry_rows = 0;
  double mean_step_us = 0.0;                ///< wall time per physics step, microseconds
  double mean_collide_us = 0.0;             ///< of which collision detection and actuators
  double mean_solve_us = 0.0;               ///< of which dWorldQuickStep
  double mean_contacts = 0.0;               ///< contact points per step
  double max_differential_error_deg = 0.0;  ///< max |pitch - mean rocker world pitch| (deg), a physics check
  /// Soft soil (worlds with <soil>, written as the summary's "soil" object): the deepest sinkage of any
  /// wheel (m), the largest slip and soil normal force (N) of any wheel, and the mean slip of the wheels
  /// on soil while they were driven (|rate| > 0.01 rad/s), over the run
  bool has_soil = false;
  double soil_max_sinkage_m = 0.0, soil_max_slip = 0.0, soil_mean_slip = 0.0, soil_max_normal_force_n = 0.0;
  LoadPeaks loads;  ///< the summary's "loads"
  /// A wheel bench world's run: its curve; the rover's keys (rover, attitudes, margins, soil, loads) do not
  /// apply then (the summary JSON leaves them out), and final_x/y/z is the wheel's centre
  std::optional<WheelBenchCurve> wheel_bench;
};

/// \brief The world a run simulates: the world file, then `rover`, the overrides in order, duration, seed
/// and dt from `options` (the rest of `options` is not read).
/// \throws InputError for a bad world file, rover or override.
WorldDescription load_run_world(const RunOptions& options);

/// \brief Refuses the options a world cannot take: a wheel bench world (<wheel_bench>) has no rover, so no
/// option that draws, drives, senses or replaces one. `rover_options` are the names of such options given
/// (`--frames`, `--rover`, ...), in order.
/// \throws InputError "option --frames: WORLD is a wheel bench world: it has no rover ..." for the first.
void check_world_options(const std::string& world_path, const std::vector<std::string>& rover_options);

/// \brief Runs one simulation: the world's rover, or a wheel bench world's bench (docs/terramechanics.md:
/// its slip points in turn, one telemetry row each, up to `duration` when one is given).
/// \throws InputError for bad input (world file, URDF, --set values, an output
/// path that cannot be created, a teleop task without an input device); OutputError when an output cannot
/// be written; other exceptions are internal errors. Telemetry written before a failure is kept.
RunSummary run_simulation(const RunOptions& options);

/// The summary as JSON text (the keys of docs/simulator.md, "Summary JSON"). The CPU time and the collide / solve split
/// stay out of it (the only timing keys are wall_time_s, real_time_factor and mean_step_us): rover_sim prints them in
/// its closing line.
std::string summary_json(const RunSummary& summary);

}  // namespace mobmanip::sim
