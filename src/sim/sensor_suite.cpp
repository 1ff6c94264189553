// The sensors a Simulation owns: clocks, models, readings.

#include "sensor_suite.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "mobmanip/sim/error.hpp"
#include "text.hpp"

namespace mobmanip::sim {
namespace {

// each sensor kind its own noise stream, derived from the world seed
std::uint64_t stream_seed(std::uint64_t world_seed, std::uint64_t kind) {
  mobmanip::detail::SplitMix64 mix(world_seed ^ (0x5e45u + kind * 0x9e3779b97f4a7c15ULL));
  return mix.next();
}

template <class Model, class... Args>
void make_if(bool enabled, std::optional<Model>& model, SampleTime& sample, Args&&... args) {
  sample.present = enabled;
  if (enabled) model.emplace(std::forward<Args>(args)...);
}

void stamp(SampleTime& sample, double t) {
  sample.time = t;
  ++sample.samples;
}

// the model link the sensor `spec` is mounted on (its `link`; empty: base_link, link 0)
template <class Spec>
int sensor_link(const RoverModel& model, const Spec& spec, const std::string& world_path, const char* element) {
  const int index = spec.link.empty() ? 0 : model.link_index(spec.link);
  if (index >= 0) return index;
  std::string links;
  for (const auto& l : model.links) links += (links.empty() ? "" : ", ") + l.name;
  throw InputError(sensor_where(spec.file, spec.line, world_path) + "attribute 'link' of <" + element +
                   ">: the rover has no link " + detail::quote(spec.link) + " (links: " + links + ")");
}

// the LoadJoint of the force-torque sensor: its `joint` among the rover's load joints (empty: the arm's last)
std::size_t force_torque_joint(const ForceTorqueSpec& ft, const RoverModel& model, const std::string& world_path) {
  const int count = static_cast<int>(LoadJoint::Arm1) + model.arm_dof();
  if (ft.joint.empty()) {
    if (model.arm_dof() > 0) return static_cast<std::size_t>(count - 1);
    throw InputError(sensor_where(ft.file, ft.line, world_path) +
                     "<force_torque> without 'joint' is a wrist sensor, but the rover has no arm");
  }
  std::string names;
  for (int k = 0; k < count; ++k) {
    if (ft.joint == load_joint_name(k)) return static_cast<std::size_t>(k);
    names += (names.empty() ? "" : ", ") + std::string(load_joint_name(k));
  }
  throw InputError(sensor_where(ft.file, ft.line, world_path) + "attribute 'joint' of <force_torque>: " +
                   detail::quote(ft.joint) + " is not a load joint of the rover (" + names + ")");
}

}  // namespace

SensorSuite::SensorSuite(const WorldDescription& world, const RoverModel& model)
    : imu_clock_(world.sensors.imu.rate_hz, world.physics.dt),
      encoder_clock_(world.sensors.encoders.rate_hz, world.physics.dt),
      steer_clock_(world.sensors.steering.rate_hz, world.physics.dt),
      suspension_clock_(world.sensors.suspension.rate_hz, world.physics.dt),
      arm_clock_(world.sensors.arm_encoders.rate_hz, world.physics.dt),
      wheel_force_clock_(world.sensors.wheel_forces.rate_hz, world.physics.dt),
      ft_clock_(world.sensors.force_torque.rate_hz, world.physics.dt) {
  const SensorsSpec& s = world.sensors;
  check_sensors(s, world.physics.dt, world.path);
  make_if(s.imu.enabled, imu_, readings_.imu_sample, s.imu, effective_gravity(world.physics),
          stream_seed(world.seed, 1));
  make_if(s.encoders.enabled, encoders_, readings_.encoder_sample, s.encoders);
  make_if(s.steering.enabled, steering_, readings_.steer_sample, s.steering, stream_seed(world.seed, 2));
  make_if(s.suspension.enabled, suspension_, readings_.suspension_sample, s.suspension, stream_seed(world.seed, 3));
  make_if(s.arm_encoders.enabled, arm_, readings_.arm_sample, s.arm_encoders, stream_seed(world.seed, 4));
  make_if(s.wheel_forces.enabled, wheel_force_noise_, readings_.wheel_force_sample, stream_seed(world.seed, 5));
  make_if(s.force_torque.enabled, ft_noise_, readings_.force_torque_sample, stream_seed(world.seed, 6));
  wheel_force_sigma_ = s.wheel_forces.noise;
  ft_force_sigma_ = s.force_torque.force_noise;
  ft_torque_sigma_ = s.force_torque.torque_noise;
  if (s.force_torque.enabled) ft_joint_ = force_torque_joint(s.force_torque, model, world.path);
  readings_.arm_q = ArmVector::Zero(model.arm_dof());
  for (std::size_t i = 0; i < kWheelCount; ++i) steerable_[i] = model.steer_joints[i] >= 0;
  if (s.imu.enabled) imu_link_ = sensor_link(model, s.imu, world.path, "imu");
  for (std::size_t k = 0; k < s.lidars.size(); ++k) {
    const LidarSpec& l = s.lidars[k];
    lidar_links_.push_back(sensor_link(model, l, world.path, "lidar"));
    lidar_mounts_.push_back(Frame{rotation_from_rpy(l.rpy), l.xyz});
    lidars_.emplace_back(l, stream_seed(world.seed, 16 + k));
    lidar_clocks_.emplace_back(l.rate_hz, world.physics.dt);
    LidarScan& scan = readings_.lidars.emplace_back();
    scan.name = l.name;
    scan.sample.present = true;
    scan.channels = l.channels;
    scan.beams = l.beams;
    scan.ranges.assign(static_cast<std::size_t>(l.rays()), std::numeric_limits<double>::infinity());
  }
  for (std::size_t k = 0; k < s.cameras.size(); ++k) add_camera(s.cameras[k], k, world, model);
}

void SensorSuite::add_camera(const CameraSensorSpec& c, std::size_t k, const WorldDescription& world,
                             const RoverModel& model) {
  camera_links_.push_back(sensor_link(model, c, world.path, "camera"));
  camera_mounts_.push_back(Frame{rotation_from_rpy(c.rpy), c.xyz});
  camera_clocks_.emplace_back(c.rate_hz, world.physics.dt);
  camera_noise_.push_back(c.depth_noise);
  camera_rngs_.emplace_back(stream_seed(world.seed, 4096 + k));
  CameraImage& image = readings_.cameras.emplace_back();
  image.name = c.name;
  image.sample.present = true;
  image.width = c.width;
  image.height = c.height;
  image.rgb.assign(3 * c.pixels(), 0);
  if (c.depth) image.depth.assign(c.pixels(), std::numeric_limits<float>::infinity());
}

void SensorSuite::sample_imu(double t, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& velocity,
                             const Eigen::Vector3d& omega) {
  imu_->sample(t, rotation, velocity, omega, readings_);
  stamp(readings_.imu_sample, t);
}

void SensorSuite::scan_lidar(std::size_t k, double t, const Frame& link_pose, physics::RayCaster& caster) {
  LidarScan& scan = readings_.lidars[k];
  lidars_[k].scan(link_pose * lidar_mounts_[k], caster, scan);
  stamp(scan.sample, t);
}

// the load cells and the force-torque sensor, from the state's (low-passed) loads
void SensorSuite::sample_forces(long step, const RoverState& state) {
  const auto noisy = [](NormalDeviates& rng, double sigma, const Eigen::Vector3d& v) {
    if (sigma == 0.0) return v;
    const double x = rng.next(), y = rng.next(), z = rng.next();
    return Eigen::Vector3d(v + sigma * Eigen::Vector3d(x, y, z));
  };
  if (wheel_force_noise_ && wheel_force_clock_.due(step)) {
    const Eigen::Matrix3d to_body = state.body.rotation.transpose();
    for (std::size_t i = 0; i < kWheelCount; ++i)
      readings_.wheel_force[i] = noisy(*wheel_force_noise_, wheel_force_sigma_, to_body * state.wheel_contact_force[i]);
    stamp(readings_.wheel_force_sample, state.time);
  }
  if (ft_noise_ && ft_clock_.due(step)) {
    const JointLoad& l = state.joint_loads[ft_joint_];
    readings_.ft_force = noisy(*ft_noise_, ft_force_sigma_, l.force);
    readings_.ft_torque = noisy(*ft_noise_, ft_torque_sigma_, l.torque);
    stamp(readings_.force_torque_sample, state.time);
  }
}

void SensorSuite::capture_camera(std::size_t k, double t, const Frame& link_pose, const ScenePoses& poses,
                                 SensorImageRenderer& renderer) {
  CameraImage& image = readings_.cameras[k];
  image.pose = link_pose * camera_mounts_[k];
  renderer.render(k, poses, image);
  if (camera_noise_[k] > 0.0)
    for (float& d : image.depth)
      if (std::isfinite(d)) d += static_cast<float>(camera_noise_[k] * camera_rngs_[k].next());
  stamp(image.sample, t);
}

void SensorSuite::update(long step, const RoverState& state) {
  sample_forces(step, state);
  const double t = state.time;
  if (encoders_ && encoder_clock_.due(step)) {
    encoders_->sample(t, state.wheel_angle, readings_);
    stamp(readings_.encoder_sample, t);
  }
  if (steering_ && steer_clock_.due(step)) {
    for (std::size_t i = 0; i < kWheelCount; ++i)
      readings_.steer[i] = steerable_[i] ? steering_->measure(state.steer[i]) : 0.0;
    stamp(readings_.steer_sample, t);
  }
  if (suspension_ && suspension_clock_.due(step)) {
    for (std::size_t i = 0; i < 2; ++i) {
      readings_.rocker[i] = suspension_->measure(state.rocker[i]);
      readings_.bogie[i] = suspension_->measure(state.bogie[i]);
    }
    stamp(readings_.suspension_sample, t);
  }
  if (arm_ && arm_clock_.due(step)) {
    for (Eigen::Index j = 0; j < readings_.arm_q.size() && j < state.arm_q.size(); ++j)
      readings_.arm_q[j] = arm_->measure(state.arm_q[j]);
    stamp(readings_.arm_sample, t);
  }
}

}  // namespace mobmanip::sim
