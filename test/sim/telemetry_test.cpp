// Telemetry: the header and the rows come from one column table, and every column holds what its name
// says, checked against expectations derived independently of the writer (a known slope, a known
// heading, a known wheel rate and steering from the kinematic model, known arm joints, flat-ground
// contacts).

#include "mobmanip/sim/telemetry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "mobmanip/icr.hpp"
#include "mobmanip/rocker_bogie.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// the CSV as columns by header name (empty fields are NaN)
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return rows.at(row).at(i);
    ADD_FAILURE() << "no column " << name;
    return std::nan("");
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Csv run_csv(const std::string& world_body, const std::vector<std::pair<std::string, std::string>>& sets,
            double duration, const std::string& name) {
  const std::string world =
      temp_file(name + ".world", "<world duration=\"60\">\n<rover urdf=\"" + source_path("urdf/rover.urdf") + "\"/>\n" +
                                     world_body + "\n</world>\n");
  RunOptions o;
  o.world_path = world;
  o.duration = duration;
  o.overrides = sets;
  o.telemetry_path = temp_file(name + ".csv", "");
  run_simulation(o);
  std::ifstream in(o.telemetry_path);
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.names = split(line);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const auto& f : split(line)) row.push_back(f.empty() ? std::nan("") : std::stod(f));
    EXPECT_EQ(row.size(), csv.names.size()) << line;
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(Telemetry, HeaderIsTheColumnTable) {
  for (int arm = 0; arm <= kMaxArmJoints; ++arm) {
    std::string joined;
    for (const auto& c : telemetry_columns(arm)) joined += (joined.empty() ? "" : ",") + c.name;
    EXPECT_EQ(telemetry_header(arm), joined);
    // time, pose, attitude, rockers + bogies, 4 steering, 6 wheel rates, the arm, tool, target, margin, contacts
    EXPECT_EQ(telemetry_columns(arm).size(), 1u + 3 + 3 + 4 + 4 + 6 + static_cast<std::size_t>(arm) + 3 + 3 + 1 + 1);
    const bool has_last = joined.find("arm_q" + std::to_string(arm) + "_rad") != std::string::npos;
    EXPECT_EQ(has_last, arm > 0) << joined;
    EXPECT_EQ(joined.find("arm_q" + std::to_string(arm + 1) + "_rad"), std::string::npos) << joined;
  }
  RoverState s;
  s.time = 1.25;
  s.contacts = 6;
  s.arm_q = ArmVector::Constant(5, 0.5);
  char buf[1024];
  const std::size_t n =
      format_telemetry_row(TelemetrySample{s, Eigen::Vector3d::Constant(std::nan("")), std::nan("")}, buf, sizeof buf);
  const std::string row(buf, n);
  EXPECT_EQ(row.rfind("1.2500,", 0), 0u) << row;
  EXPECT_EQ(row.substr(row.size() - 6), ",,,,6\n") << row;  // no tool target, no margin, 6 contacts
  EXPECT_EQ(std::count(row.begin(), row.end(), ','), static_cast<long>(telemetry_columns(5).size()) - 1) << row;
  s.arm_q.resize(0);  // a rover without an arm: five fewer columns
  const std::size_t n0 =
      format_telemetry_row(TelemetrySample{s, Eigen::Vector3d::Constant(std::nan("")), std::nan("")}, buf, sizeof buf);
  const std::string row0(buf, n0);
  EXPECT_EQ(std::count(row0.begin(), row0.end(), ','), static_cast<long>(telemetry_columns(0).size()) - 1) << row0;
  EXPECT_EQ(format_telemetry_row(TelemetrySample{s, Eigen::Vector3d::Zero(), 0.0}, buf, 20), 0u);  // too small
}

// On a 10 deg slope facing uphill the nose is up: pitch = -10 deg, roll 0 (Z-Y-X angles: a positive
// pitch lowers the nose). Facing across it, uphill on the right: roll = -10 deg. The yaw
// column is the spawn heading. Time advances 1/50 s per row.
TEST(Telemetry, AttitudeColumnsOnAKnownSlope) {
  const std::string body = "<ground/>\n<mission><wait duration=\"30\"/></mission>";
  const Csv up = run_csv(body, {{"slope_deg", "10"}, {"rover.yaw_deg", "0"}}, 2.0, "slope_up");
  const Csv across = run_csv(body, {{"slope_deg", "10"}, {"rover.yaw_deg", "90"}}, 2.0, "slope_across");
  ASSERT_EQ(up.rows.size(), 101u);
  const std::size_t last = up.rows.size() - 1;
  EXPECT_NEAR(up.at(last, "pitch_rad"), -10.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(up.at(last, "roll_rad"), 0.0, 0.5 * kDeg);
  EXPECT_NEAR(up.at(last, "yaw_rad"), 0.0, 0.5 * kDeg);
  EXPECT_NEAR(across.at(last, "roll_rad"), -10.0 * kDeg, 0.5 * kDeg);
  EXPECT_NEAR(across.at(last, "yaw_rad"), 90.0 * kDeg, 0.5 * kDeg);
  for (std::size_t r = 0; r < up.rows.size(); ++r) EXPECT_NEAR(up.at(r, "time_s"), 0.02 * r, 1e-9);
  // on a uniform slope all six wheels touch: the rockers and bogies stay level with the body
  for (const char* j : {"rocker_left_rad", "rocker_right_rad", "bogie_left_rad", "bogie_right_rad"})
    EXPECT_NEAR(up.at(last, j), 0.0, 0.5 * kDeg) << j;
  // the force-angle margin shrinks when the rover stands across the slope rather than level
  const Csv level = run_csv(body, {}, 1.0, "level");
  EXPECT_GT(level.at(level.rows.size() - 1, "stability_margin_rad"), across.at(last, "stability_margin_rad") + 0.1);
}

// Spawned at (1.5, -2) the position columns say so; flat ground gives one merged contact per wheel;
// arm joints set with arm.q are held; without a tool target the target columns are empty.
TEST(Telemetry, PositionContactAndArmColumns) {
  const Csv c = run_csv("<ground/>\n<mission><wait duration=\"30\"/></mission>",
                        {{"rover.x", "1.5"}, {"rover.y", "-2"}, {"arm.q", "0.4,0.7,-1.1,0.25,-0.3"}}, 1.0, "pose");
  const std::size_t last = c.rows.size() - 1;
  EXPECT_NEAR(c.at(last, "x_m"), 1.5, 0.01);
  EXPECT_NEAR(c.at(last, "y_m"), -2.0, 0.01);
  EXPECT_EQ(c.at(last, "contacts"), 6.0);
  const double q[] = {0.4, 0.7, -1.1, 0.25, -0.3};
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(c.at(last, "arm_q" + std::to_string(j + 1) + "_rad"), q[j], 0.01) << j;
  EXPECT_TRUE(std::isnan(c.at(last, "tool_cmd_x_m")));
  // the tool is above the ground and within the arm's reach (l1..l5 sum 1.0 m) of the body
  const Eigen::Vector3d body(c.at(last, "x_m"), c.at(last, "y_m"), c.at(last, "z_m"));
  const Eigen::Vector3d tool(c.at(last, "tool_x_m"), c.at(last, "tool_y_m"), c.at(last, "tool_z_m"));
  EXPECT_GT(tool.z(), 0.0);
  EXPECT_LT((tool - body).norm(), 1.5);
}

// Turning in place, the steering columns hold the kinematic model's point-turn angles, wheel by wheel
// (front and rear wheels turn opposite ways, so a swap of columns shows); driving straight at 0.3 m/s
// every wheel turns at v / r, v the body speed the position columns give (rolling without slip).
TEST(Telemetry, SteeringAndWheelRateColumns) {
  const Csv turn =
      run_csv("<ground/>\n<mission><turn_in_place heading_deg=\"170\" rate=\"0.3\"/></mission>", {}, 3.0, "turn");
  const RoverModel model = load_rover_model(source_path("urdf/rover.urdf"));
  const WheelCommand expected = point_turn(RockerBogieModel(model.geometry), 0.3);
  ASSERT_TRUE(expected.ok());
  const std::size_t mid = turn.rows.size() - 1;
  for (int w : {1, 3, 4, 6})
    EXPECT_NEAR(turn.at(mid, "steer_" + std::to_string(w) + "_rad"), expected.steering[static_cast<std::size_t>(w - 1)],
                0.02)
        << "wheel " << w;
  const Csv drive =
      run_csv("<ground/>\n<mission><drive_to position=\"20 0\" speed=\"0.3\"/></mission>", {}, 4.0, "drive");
  const double r = model.geometry.wheel_radius[0];
  const std::size_t end = drive.rows.size() - 1, start = end - 25;  // the last half second
  const double v =
      std::hypot(drive.at(end, "x_m") - drive.at(start, "x_m"), drive.at(end, "y_m") - drive.at(start, "y_m")) /
      (drive.at(end, "time_s") - drive.at(start, "time_s"));
  EXPECT_GT(v, 0.2);
  for (int w = 1; w <= kWheelCount; ++w) {  // the mean over the same half second (the rate ripples)
    double mean = 0.0;
    for (std::size_t k = start + 1; k <= end; ++k) mean += drive.at(k, "wheel_rate_" + std::to_string(w) + "_rad_s");
    mean /= static_cast<double>(end - start);
    EXPECT_NEAR(mean, v / r, 0.03 * v / r) << "wheel " << w;
  }
  for (int w : {1, 3, 4, 6})
    EXPECT_NEAR(drive.at(drive.rows.size() - 1, "steer_" + std::to_string(w) + "_rad"), 0.0, 0.02);
}

// Sensor columns come only with the sensors a world declares, after the ground truth's: a world without
// <sensors> has none. On a 10 deg slope facing uphill, at rest, the IMU reads the specific force
// (g sin 10 deg, 0, g cos 10 deg) and no rate (means over a second); the angle sensors without noise read the true
// angles of the same row; driving, the encoder ticks are the integral of the wheel rate columns.
TEST(Telemetry, SensorColumnsOnlyForDeclaredSensors) {
  const std::string sensors =
      "<sensors><imu rate_hz=\"100\"/><encoders/><steering/><suspension/><arm_encoders/><lidar beams=\"4\"/></sensors>";
  const Csv plain = run_csv("<ground/>\n<mission><wait duration=\"30\"/></mission>", {}, 0.2, "no_sensors");
  for (const auto& n : plain.names)
    EXPECT_TRUE(n.find("imu_") == std::string::npos && n.find("enc_") == std::string::npos &&
                n.find("_meas") == std::string::npos)
        << n;
  const Csv rest = run_csv("<ground/>\n<mission><wait duration=\"30\"/></mission>" + sensors,
                           {{"slope_deg", "10"}, {"arm.q", "0.4,0.7,-1.1,0.25,-0.3"}}, 2.0, "sensors_rest");
  ASSERT_EQ(rest.names.size(), plain.names.size() + 6 + 6 + 4 + 4 + 5);
  EXPECT_EQ(rest.names[plain.names.size()], "imu_ax_m_s2");
  EXPECT_EQ(rest.names.back(), "arm_meas_q5_rad");
  // means over the last second (the contacts make the body chatter by a few 0.1 m/s^2 from sample to sample)
  const auto mean = [&](const std::string& name) {
    double sum = 0.0;
    for (std::size_t r = rest.rows.size() - 50; r < rest.rows.size(); ++r) sum += rest.at(r, name);
    return sum / 50.0;
  };
  const double g = 9.81, s10 = std::sin(10.0 * kDeg), c10 = std::cos(10.0 * kDeg);
  EXPECT_NEAR(mean("imu_ax_m_s2"), g * s10, 0.05);  // nose up: the body x axis has a component along -g
  EXPECT_NEAR(mean("imu_ay_m_s2"), 0.0, 0.05);
  EXPECT_NEAR(mean("imu_az_m_s2"), g * c10, 0.05);
  for (const char* a : {"imu_gx_rad_s", "imu_gy_rad_s", "imu_gz_rad_s"}) EXPECT_NEAR(mean(a), 0.0, 1e-3) << a;
  for (std::size_t r = 1; r < rest.rows.size(); ++r) {  // row 0 is before the first sample
    for (const char* side : {"left", "right"}) {
      EXPECT_EQ(rest.at(r, std::string("rocker_meas_") + side + "_rad"),
                rest.at(r, std::string("rocker_") + side + "_rad"));
      EXPECT_EQ(rest.at(r, std::string("bogie_meas_") + side + "_rad"),
                rest.at(r, std::string("bogie_") + side + "_rad"));
    }
    for (int w : {1, 3, 4, 6})
      EXPECT_EQ(rest.at(r, "steer_meas_" + std::to_string(w) + "_rad"),
                rest.at(r, "steer_" + std::to_string(w) + "_rad"));
    for (int j = 1; j <= 5; ++j)
      EXPECT_EQ(rest.at(r, "arm_meas_q" + std::to_string(j) + "_rad"),
                rest.at(r, "arm_q" + std::to_string(j) + "_rad"));
  }
  const Csv drive =
      run_csv("<ground/>\n<mission><drive_to position=\"5 0\"/></mission>" + sensors, {}, 3.0, "sensors_drive");
  for (int w = 1; w <= 6; ++w) {
    const std::string rate = "wheel_rate_" + std::to_string(w) + "_rad_s";
    double angle = 0.0;  // trapezoidal integral of the 50 Hz rate column
    for (std::size_t r = 1; r < drive.rows.size(); ++r) angle += 0.01 * (drive.at(r - 1, rate) + drive.at(r, rate));
    const double ticks = drive.at(drive.rows.size() - 1, "enc_ticks_" + std::to_string(w));
    EXPECT_GT(angle, 3.0) << w;
    EXPECT_NEAR(ticks * 2.0 * 3.14159265358979323846 / 4096.0, angle, 0.02 * angle) << w;
  }
}

}  // namespace
}  // namespace mobmanip::sim::test
