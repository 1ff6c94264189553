#pragma once
// The sensors a Simulation owns (internal): one noise model and one sample clock per declared sensor,
// sampled after each step from the state the readout produced (and, for the IMU, the IMU link's motion).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "lidar.hpp"
#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/sensor_images.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim {

/// \brief Every sensor of a world. No allocation after construction.
class SensorSuite {
 public:
  /// The sensors of `world` on `model` (the arm encoders report one value per arm joint, the steering
  /// sensors 0 for the fixed wheels).
  /// \throws InputError "FILE:LINE: ..." for a rate above the physics rate, an IMU or lidar link the model
  ///         lacks, or a force-torque joint that is not one of the rover's load joints.
  SensorSuite(const WorldDescription& world, const RoverModel& model);
  /// The model link the IMU is fixed to (-1 without an IMU).
  int imu_link() const { return imu_link_; }
  /// True when the IMU samples the state after `step` steps (call once per step, before update()).
  bool imu_due(long step) { return imu_ && imu_clock_.due(step); }
  /// The IMU sample of the due step: the IMU link's world rotation, origin velocity (m/s) and angular
  /// velocity (rad/s) at sim time `t` (s).
  void sample_imu(double t, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& velocity,
                  const Eigen::Vector3d& omega);
  /// The lidars (the world file's order).
  std::size_t lidar_count() const { return lidars_.size(); }
  /// True when lidar `k` scans after `step` steps (call once per step and lidar, in order).
  bool lidar_due(std::size_t k, long step) { return lidar_clocks_[k].due(step); }
  /// The model link lidar `k` is mounted on.
  int lidar_link(std::size_t k) const { return lidar_links_[k]; }
  /// Lidar `k`'s scan at sim time `t` (s), its link at world pose `link_pose`, rays cast by `caster`.
  void scan_lidar(std::size_t k, double t, const Frame& link_pose, physics::RayCaster& caster);
  /// The cameras (the world file's order).
  std::size_t camera_count() const { return camera_clocks_.size(); }
  /// True when camera `k` takes an image after `step` steps (call once per step and camera, in order).
  bool camera_due(std::size_t k, long step) { return camera_clocks_[k].due(step); }
  /// The model link camera `k` is mounted on.
  int camera_link(std::size_t k) const { return camera_links_[k]; }
  /// \brief Camera `k`'s image at sim time `t` (s): its link at world pose `link_pose`, the bodies at
  /// `poses`, drawn by `renderer`, then the depth noise.
  void capture_camera(std::size_t k, double t, const Frame& link_pose, const ScenePoses& poses,
                      SensorImageRenderer& renderer);
  /// Samples the joint sensors that are due after `step` steps from `state`.
  void update(long step, const RoverState& state);
  const SensorReadings& readings() const { return readings_; }

 private:
  void add_camera(const CameraSensorSpec& camera, std::size_t k, const WorldDescription& world,
                  const RoverModel& model);

  SensorReadings readings_;
  int imu_link_ = -1;
  std::array<bool, kWheelCount> steerable_{};
  std::optional<ImuModel> imu_;
  SampleClock imu_clock_;
  std::optional<WheelEncoderModel> encoders_;
  SampleClock encoder_clock_;
  std::optional<AngleSensorModel> steering_, suspension_, arm_;
  SampleClock steer_clock_, suspension_clock_, arm_clock_;
  std::optional<NormalDeviates> wheel_force_noise_, ft_noise_;
  SampleClock wheel_force_clock_, ft_clock_;
  double wheel_force_sigma_ = 0.0, ft_force_sigma_ = 0.0, ft_torque_sigma_ = 0.0;  // N, N, N m
  std::size_t ft_joint_ = 0;  // the force-torque sensor's LoadJoint
  void sample_forces(long step, const RoverState& state);
  std::vector<LidarModel> lidars_;
  std::vector<SampleClock> lidar_clocks_;
  std::vector<int> lidar_links_;
  std::vector<Frame> lidar_mounts_;  // sensor -> link
  std::vector<SampleClock> camera_clocks_;
  std::vector<int> camera_links_;
  std::vector<Frame> camera_mounts_;  // camera -> link
  std::vector<double> camera_noise_;  // m, depth noise sigma
  std::vector<NormalDeviates> camera_rngs_;
};

}  // namespace mobmanip::sim
