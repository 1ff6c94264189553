// The telemetry column table: header and rows from one list.

#include "mobmanip/sim/telemetry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

namespace mobmanip::sim {
namespace {

// the steerable wheels of Table 2 (1-based numbers 1, 3, 4, 6)
constexpr int kSteerable[] = {0, 2, 3, 5};

using S = const TelemetrySample&;
using Add = void (*)(std::vector<TelemetryColumn>&, std::string, int, double (*)(S, int), int);

void add_column(std::vector<TelemetryColumn>& c, std::string name, int decimals, double (*value)(S, int), int index) {
  c.push_back(TelemetryColumn{std::move(name), decimals, value, index});
}

// the columns of the sensors in `sensors`: their last readings (state.sensors is set when any is present)
void add_sensor_columns(std::vector<TelemetryColumn>& c, int arm_joints, unsigned sensors) {
  const Add add = add_column;
  if (sensors & kTelemetryImu) {
    const char* accel[] = {"imu_ax_m_s2", "imu_ay_m_s2", "imu_az_m_s2"};
    const char* gyro[] = {"imu_gx_rad_s", "imu_gy_rad_s", "imu_gz_rad_s"};
    for (int i = 0; i < 3; ++i)
      add(
          c, accel[i], 5, [](S s, int k) { return s.state.sensors->accel[k]; }, i);
    for (int i = 0; i < 3; ++i)
      add(
          c, gyro[i], 6, [](S s, int k) { return s.state.sensors->gyro[k]; }, i);
  }
  if (sensors & kTelemetryEncoders)
    for (int w = 0; w < kWheelCount; ++w)
      add(
          c, "enc_ticks_" + std::to_string(w + 1), 0,
          [](S s, int k) { return static_cast<double>(s.state.sensors->wheel_ticks[static_cast<std::size_t>(k)]); }, w);
  if (sensors & kTelemetrySteering)
    for (int w : kSteerable)
      add(
          c, "steer_meas_" + std::to_string(w + 1) + "_rad", 6,
          [](S s, int k) { return s.state.sensors->steer[static_cast<std::size_t>(k)]; }, w);
  if (sensors & kTelemetrySuspension) {
    const char* sides[] = {"left", "right"};
    for (int i = 0; i < 2; ++i)
      add(
          c, std::string("rocker_meas_") + sides[i] + "_rad", 6,
          [](S s, int k) { return s.state.sensors->rocker[static_cast<std::size_t>(k)]; }, i);
    for (int i = 0; i < 2; ++i)
      add(
          c, std::string("bogie_meas_") + sides[i] + "_rad", 6,
          [](S s, int k) { return s.state.sensors->bogie[static_cast<std::size_t>(k)]; }, i);
  }
  if (sensors & kTelemetryArmEncoders)
    for (int j = 0; j < arm_joints; ++j)
      add(
          c, "arm_meas_q" + std::to_string(j + 1) + "_rad", 6,
          [](S s, int k) { return k < s.state.sensors->arm_q.size() ? s.state.sensors->arm_q[k] : std::nan(""); }, j);
}

// the force sensors' columns: the wheel load cells (N, base_link frame), the force-torque sensor
void add_force_columns(std::vector<TelemetryColumn>& c, unsigned sensors) {
  const char* axes[] = {"x", "y", "z"};
  if (sensors & kTelemetryWheelForces)
    for (int w = 0; w < kWheelCount; ++w)
      for (int a = 0; a < 3; ++a)
        add_column(
            c, std::string("wheel_f") + axes[a] + "_" + std::to_string(w + 1) + "_n", 3,
            [](S s, int k) { return s.state.sensors->wheel_force[static_cast<std::size_t>(k / 3)][k % 3]; }, 3 * w + a);
  if (sensors & kTelemetryForceTorque) {
    for (int a = 0; a < 3; ++a)
      add_column(
          c, std::string("ft_f") + axes[a] + "_n", 4, [](S s, int k) { return s.state.sensors->ft_force[k]; }, a);
    for (int a = 0; a < 3; ++a)
      add_column(
          c, std::string("ft_t") + axes[a] + "_nm", 4, [](S s, int k) { return s.state.sensors->ft_torque[k]; }, a);
  }
}

// the soil's columns: each wheel's sinkage below the undisturbed surface, slip and normal force
void add_soil_columns(std::vector<TelemetryColumn>& c) {
  for (int w = 0; w < kWheelCount; ++w)
    add_column(
        c, "sinkage_" + std::to_string(w + 1) + "_m", 6,
        [](S s, int k) { return s.state.wheel_sinkage[static_cast<std::size_t>(k)]; }, w);
  for (int w = 0; w < kWheelCount; ++w)
    add_column(
        c, "slip_" + std::to_string(w + 1), 4,
        [](S s, int k) { return s.state.wheel_slip[static_cast<std::size_t>(k)]; }, w);
  for (int w = 0; w < kWheelCount; ++w)
    add_column(
        c, "soil_force_" + std::to_string(w + 1) + "_n", 3,
        [](S s, int k) { return s.state.wheel_soil_force[static_cast<std::size_t>(k)]; }, w);
}

// load joint k's force (Q 0, N), bending moment (1, N m) or axial torque (2, N m); NaN when it is missing
template <int Q>
double load_value(S s, int k) {
  const JointLoad& l = s.state.joint_loads[static_cast<std::size_t>(k)];
  if (!l.present) return std::nan("");
  return Q == 0 ? l.force.norm() : Q == 1 ? l.moment() : l.axial_torque();
}

// the loads' columns: each wheel's motor torque, contact normal force and (without soil, whose columns
// have it) slip, then each load joint's reaction force, bending moment and axial torque (empty for a
// joint the rover lacks)
void add_load_columns(std::vector<TelemetryColumn>& c, int arm_joints, bool with_slip) {
  for (int w = 0; w < kWheelCount; ++w)
    add_column(
        c, "motor_torque_" + std::to_string(w + 1) + "_nm", 4,
        [](S s, int k) { return s.state.wheel_motor_torque[static_cast<std::size_t>(k)]; }, w);
  for (int w = 0; w < kWheelCount; ++w)
    add_column(
        c, "normal_force_" + std::to_string(w + 1) + "_n", 3,
        [](S s, int k) { return s.state.wheel_normal_force[static_cast<std::size_t>(k)]; }, w);
  if (with_slip)
    for (int w = 0; w < kWheelCount; ++w)
      add_column(
          c, "slip_" + std::to_string(w + 1), 4,
          [](S s, int k) { return s.state.wheel_slip[static_cast<std::size_t>(k)]; }, w);
  const int joints = static_cast<int>(LoadJoint::Arm1) + arm_joints;
  for (int j = 0; j < joints; ++j) {
    const std::string name = std::string("load_") + load_joint_name(j);
    add_column(c, name + "_force_n", 3, load_value<0>, j);
    add_column(c, name + "_moment_nm", 3, load_value<1>, j);
    add_column(c, name + "_torque_nm", 4, load_value<2>, j);
  }
}

std::vector<TelemetryColumn> make_columns(int arm_joints, unsigned sensors) {
  std::vector<TelemetryColumn> c;
  auto add = [&](std::string name, int decimals, double (*value)(S, int), int index = 0) {
    c.push_back(TelemetryColumn{std::move(name), decimals, value, index});
  };
  add("time_s", 4, [](S s, int) { return s.state.time; });
  const char* axes[] = {"x_m", "y_m", "z_m"};
  for (int i = 0; i < 3; ++i)
    add(
        axes[i], 6, [](S s, int k) { return s.state.body.translation[k]; }, i);
  add("roll_rad", 6, [](S s, int) { return s.state.roll; });
  add("pitch_rad", 6, [](S s, int) { return s.state.pitch; });
  add("yaw_rad", 6, [](S s, int) { return s.state.yaw; });
  const char* sides[] = {"left", "right"};
  for (int i = 0; i < 2; ++i)
    add(
        std::string("rocker_") + sides[i] + "_rad", 6,
        [](S s, int k) { return s.state.rocker[static_cast<std::size_t>(k)]; }, i);
  for (int i = 0; i < 2; ++i)
    add(
        std::string("bogie_") + sides[i] + "_rad", 6,
        [](S s, int k) { return s.state.bogie[static_cast<std::size_t>(k)]; }, i);
  for (int w : kSteerable)
    add(
        "steer_" + std::to_string(w + 1) + "_rad", 6,
        [](S s, int k) { return s.state.steer[static_cast<std::size_t>(k)]; }, w);
  for (int w = 0; w < kWheelCount; ++w)
    add(
        "wheel_rate_" + std::to_string(w + 1) + "_rad_s", 5,
        [](S s, int k) { return s.state.wheel_rate[static_cast<std::size_t>(k)]; }, w);
  for (int j = 0; j < arm_joints; ++j)
    add(
        "arm_q" + std::to_string(j + 1) + "_rad", 6, [](S s, int k) { return s.state.arm_q[k]; }, j);
  const char* tool[] = {"tool_x_m", "tool_y_m", "tool_z_m"};
  for (int i = 0; i < 3; ++i)
    add(
        tool[i], 6, [](S s, int k) { return s.state.tool[k]; }, i);
  const char* cmd[] = {"tool_cmd_x_m", "tool_cmd_y_m", "tool_cmd_z_m"};
  for (int i = 0; i < 3; ++i)
    add(
        cmd[i], 6, [](S s, int k) { return s.tool_target[k]; }, i);
  add("stability_margin_rad", 5, [](S s, int) { return s.stability_margin; });
  add("contacts", 0, [](S s, int) { return static_cast<double>(s.state.contacts); });
  add_sensor_columns(c, arm_joints, sensors);
  add_force_columns(c, sensors);
  if (sensors & kTelemetrySoil) add_soil_columns(c);
  if (sensors & kTelemetryLoads) add_load_columns(c, arm_joints, !(sensors & kTelemetrySoil));
  return c;
}

}  // namespace

unsigned telemetry_sensors(const SensorReadings* r) {
  if (!r) return 0;
  return (r->imu_sample.present ? kTelemetryImu : 0u) | (r->encoder_sample.present ? kTelemetryEncoders : 0u) |
         (r->steer_sample.present ? kTelemetrySteering : 0u) |
         (r->suspension_sample.present ? kTelemetrySuspension : 0u) |
         (r->arm_sample.present ? kTelemetryArmEncoders : 0u) |
         (r->wheel_force_sample.present ? kTelemetryWheelForces : 0u) |
         (r->force_torque_sample.present ? kTelemetryForceTorque : 0u);
}

unsigned telemetry_groups(const RoverState& state) {
  return telemetry_sensors(state.sensors) | (state.has_soil ? kTelemetrySoil : 0u) |
         (state.log_loads ? kTelemetryLoads : 0u);
}

const std::vector<TelemetryColumn>& telemetry_columns(int arm_joints, unsigned sensors) {
  // built on first use, one table per arm size and group set; a table never moves once made
  static std::mutex mutex;
  static std::map<unsigned, std::unique_ptr<const std::vector<TelemetryColumn>>> tables;
  const int n = std::clamp(arm_joints, 0, kMaxArmJoints);
  const unsigned groups = sensors & kTelemetryAllGroups;
  const unsigned key = groups * (kMaxArmJoints + 1) + static_cast<unsigned>(n);
  const std::lock_guard<std::mutex> lock(mutex);
  auto& table = tables[key];
  if (!table) table = std::make_unique<const std::vector<TelemetryColumn>>(make_columns(n, groups));
  return *table;
}

std::string telemetry_header(int arm_joints, unsigned sensors) {
  std::string h;
  for (const auto& c : telemetry_columns(arm_joints, sensors)) h += (h.empty() ? "" : ",") + c.name;
  return h;
}

std::size_t format_telemetry_row(const TelemetrySample& sample, char* buf, std::size_t size) {
  std::size_t n = 0;
  bool first = true;
  for (const auto& c : telemetry_columns(static_cast<int>(sample.state.arm_q.size()), telemetry_groups(sample.state))) {
    const double v = c.value(sample, c.index);
    const char* sep = first ? "" : ",";
    first = false;
    const int w = std::isfinite(v) ? std::snprintf(buf + n, size - n, "%s%.*f", sep, c.decimals, v)
                                   : std::snprintf(buf + n, size - n, "%s", sep);
    if (w < 0 || static_cast<std::size_t>(w) >= size - n) return 0;
    n += static_cast<std::size_t>(w);
  }
  if (n + 2 > size) return 0;
  buf[n++] = '\n';
  buf[n] = '\0';
  return n;
}

}  // namespace mobmanip::sim
