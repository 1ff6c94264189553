#pragma once
/// \file
/// \brief The telemetry CSV: one table of columns (name, decimals, how the value is read) from which the
/// header and every row are produced, so that the two can never disagree.
///
/// Columns (units in their names): time; body position and roll / pitch / yaw (Z-Y-X Euler angles,
/// measured against the tilted gravity on a `slope_deg` world); rocker and bogie angles (left, right);
/// the steering angles of the steerable wheels 1, 3, 4, 6 (Table 2 numbering); the six wheel rates; the
/// arm joints; the tool point (world); the controller's tool target (empty when it has none); the
/// force-angle stability margin (empty when fewer than 3 contacts); the contact points of the step.
/// Then, only for the sensors the world declares (docs/world-format.md, `<sensors>`; a world without
/// sensors has none of them), their last readings: the IMU's specific force and rate (imu_ax_m_s2 ..
/// imu_gz_rad_s), the six encoders' ticks (enc_ticks_N), the steering sensors of wheels 1, 3, 4, 6
/// (steer_meas_N_rad), the rocker and bogie sensors (rocker_meas_left_rad ..), the arm encoders
/// (arm_meas_qN_rad), the wheel load cells (wheel_fx_N_n ..), the force-torque sensor (ft_fx_n ..). Lidar scans are not
/// in the CSV (RunOptions::sensors_out_dir, rover_sim --sensors-out). A non-finite value is written as an empty field.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::sim {

/// What one telemetry row is made from.
struct TelemetrySample {
  const RoverState& state;
  Eigen::Vector3d tool_target;  ///< m, world; NaN when the controller has none
  double stability_margin;      ///< rad; NaN when there is no support polygon
};

/// One column: the header name, the decimals written, and its value in a sample.
struct TelemetryColumn {
  std::string name;
  int decimals = 6;
  double (*value)(const TelemetrySample& sample, int index) = nullptr;
  int index = 0;  ///< passed to `value` (the wheel, joint or axis of a column family)
};

/// Which sensors have telemetry columns: a bit per sensor kind.
enum TelemetrySensor : unsigned {
  kTelemetryImu = 1u,
  kTelemetryEncoders = 2u,
  kTelemetrySteering = 4u,
  kTelemetrySuspension = 8u,
  kTelemetryArmEncoders = 16u,
  kTelemetrySoil = 32u,  ///< not a sensor: the soil's per-wheel sinkage, slip and force (worlds with <soil>)
  /// not a sensor: the loads (<telemetry loads="true">): per wheel motor_torque_N_nm, normal_force_N_n and
  /// (without soil) slip_N; per load joint (LoadJoint) load_NAME_force_n, load_NAME_moment_nm, load_NAME_torque_nm
  kTelemetryLoads = 64u,
  kTelemetryWheelForces = 128u,  ///< wheel_fx_N_n, wheel_fy_N_n, wheel_fz_N_n (base_link frame)
  kTelemetryForceTorque = 256u,  ///< ft_fx_n .. ft_fz_n, ft_tx_nm .. ft_tz_nm (the joint's child frame)
  kTelemetryAllSensors = 415u,   ///< every sensor bit (not soil, not loads)
  kTelemetryAllGroups = 511u,
};

/// The sensor columns of readings `r`: the kinds present in it (0 for none, or for null).
unsigned telemetry_sensors(const SensorReadings* r);
/// The column groups of a state: telemetry_sensors(state.sensors), kTelemetrySoil when the world has soil,
/// kTelemetryLoads when it logs loads (RoverState::log_loads).
unsigned telemetry_groups(const RoverState& state);

/// The columns, in file order, for a rover whose arm has `arm_joints` joints (0 .. kMaxArmJoints): one
/// arm_qN_rad column per joint; then the columns of the sensors in `sensors` (TelemetrySensor bits).
const std::vector<TelemetryColumn>& telemetry_columns(int arm_joints, unsigned sensors = 0);

/// The telemetry CSV header line (no newline) for an arm of `arm_joints` joints and `sensors`.
std::string telemetry_header(int arm_joints, unsigned sensors = 0);

/// \brief Writes one row, newline included, into `buf` (never more than `size` bytes, NUL-terminated), with
/// the columns of telemetry_columns(sample.state.arm_q.size(), telemetry_groups(sample.state)).
/// \return The length of the row, or 0 when `size` is too small. Allocation-free.
std::size_t format_telemetry_row(const TelemetrySample& sample, char* buf, std::size_t size);

}  // namespace mobmanip::sim
