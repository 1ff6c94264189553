// The lidars (<lidar> in <sensors>) of a running Simulation against analytic ranges: a ray to a flat
// ground, a ray to a box at a known pose, never the rover itself; the noise's seed and statistics; their
// world-file errors.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/sensors.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// the ground plane at z = 0 and, optionally, more of the world; a lidar with `attrs`
WorldDescription lidar_world(const std::string& attrs, const std::string& more = "", const std::string& seed = "1") {
  return world_from_text(rover_line() + "<ground/>" + more + "<sensors><lidar " + attrs + "/></sensors>",
                         "lidar_" + seed + ".world");
}

// the world with its seed set (world_from_text has none)
WorldDescription seeded(WorldDescription w, std::uint64_t seed) {
  w.seed = seed;
  return w;
}

// the distance along the unit ray o + t d to the plane z = h within [lo, hi], else +inf
double to_plane(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double h, double lo, double hi) {
  if (d.z() == 0.0) return kInf;
  const double t = (h - o.z()) / d.z();
  return t >= lo && t <= hi ? t : kInf;
}

// the distance along the unit ray to a box (centre c, rotation R, half extents e), face by face: the
// nearest t at which the ray meets a face plane inside that face's rectangle (independent of the slab test)
double to_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, const Eigen::Matrix3d& R,
              const Eigen::Vector3d& e) {
  double best = kInf;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector3d n = side * R.col(axis);
      const double along = n.dot(d);
      if (along == 0.0) continue;
      const double t = (n.dot(c) + e[axis] - n.dot(o)) / along;
      if (t < 0.0) continue;
      const Eigen::Vector3d local = R.transpose() * (o + t * d - c);
      bool inside = true;
      for (int k = 0; k < 3; ++k)
        if (k != axis && std::fabs(local[k]) > e[k] + 1e-12) inside = false;
      if (inside) best = std::min(best, t);
    }
  return best;
}

// the world direction of ray i of a scan, from the sensor's pose and the spec's angles (recomputed here)
Eigen::Vector3d ray_direction(const LidarSpec& s, const LidarScan& scan, int i) {
  const int c = i / s.beams, b = i % s.beams;
  const bool full = s.azimuth_max - s.azimuth_min >= 2.0 * kPi - 1e-9;
  const double a = s.beams == 1 ? s.azimuth_min
                                : s.azimuth_min + (s.azimuth_max - s.azimuth_min) * b / (full ? s.beams : s.beams - 1);
  const double el =
      s.channels == 1 ? s.elevation_min : s.elevation_min + (s.elevation_max - s.elevation_min) * c / (s.channels - 1);
  return scan.pose.rotation * Eigen::Vector3d(std::cos(el) * std::cos(a), std::cos(el) * std::sin(a), std::sin(el));
}

// A 3D lidar at the base_link origin (inside the rover's body) looking down to 89 deg below its horizon:
// every ray that reaches the ground reads the ray-plane distance within 1e-6 m, the rover's own body, wheels
// and arm never return, and the rays that point up read +inf. The pose is the link's pose times the mount.
TEST(Lidar, FlatGroundIsTheRayPlaneDistanceAndTheRoverIsNeverHit) {
  const WorldDescription w = lidar_world(
      "name=\"top\" channels=\"16\" beams=\"90\" elevation_min_deg=\"-89\" elevation_max_deg=\"30\" range_min=\"0\" "
      "range_max=\"12\" rate_hz=\"50\"");
  Simulation sim(w, load_rover_model(w.rover.urdf));
  for (int k = 0; k < 300; ++k) sim.step();  // settled on its wheels, tilted a little by the arm
  const LidarSpec& spec = w.sensors.lidars[0];
  const LidarScan& scan = sim.sensors().lidars[0];
  ASSERT_EQ(scan.name, "top");
  ASSERT_EQ(scan.ranges.size(), 16u * 90u);
  EXPECT_EQ(scan.sample.samples, 16);  // t = 0, 0.02, ..., 0.3
  EXPECT_NEAR(scan.sample.time, 0.3, 1e-12);
  const Frame base = sim.link_pose(0);
  EXPECT_LT((scan.pose.translation - base.translation).norm(), 1e-12);
  int hits = 0, misses = 0;
  for (int i = 0; i < spec.rays(); ++i) {
    const Eigen::Vector3d d = ray_direction(spec, scan, i);
    const double want = to_plane(scan.pose.translation, d, 0.0, spec.range_min, spec.range_max);
    if (std::isinf(want)) {
      EXPECT_TRUE(std::isinf(scan.ranges[static_cast<std::size_t>(i)])) << i;
      ++misses;
    } else {
      EXPECT_NEAR(scan.ranges[static_cast<std::size_t>(i)], want, 1e-6) << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 900);
  EXPECT_GT(misses, 200);
}

// A yawed and pitched box ahead: each ray reads the nearer of the box (face-by-face intersection) and the
// ground, within 1e-6 m; a mount offset and rotation on the link are applied.
TEST(Lidar, ABoxAtAKnownPoseIsTheRayBoxDistance) {
  const Eigen::Vector3d centre(3.0, 0.4, 0.5), half(0.3, 0.6, 0.5), rpy_deg(0.0, 10.0, 30.0);
  const std::string box = "<box position=\"3 0.4 0.5\" size=\"0.6 1.2 1.0\" rpy_deg=\"0 10 30\"/>";
  const WorldDescription w = lidar_world(
      "xyz=\"0.1 0 0.3\" rpy_deg=\"0 5 0\" channels=\"9\" beams=\"181\" azimuth_min_deg=\"-90\" "
      "azimuth_max_deg=\"90\" elevation_min_deg=\"-30\" elevation_max_deg=\"10\" range_max=\"20\"",
      box);
  Simulation sim(w, load_rover_model(w.rover.urdf));
  const LidarSpec& spec = w.sensors.lidars[0];
  const LidarScan& scan = sim.sensors().lidars[0];
  const Frame mount{rotation_from_rpy(Eigen::Vector3d(0.0, 5.0, 0.0) * kPi / 180.0), Eigen::Vector3d(0.1, 0.0, 0.3)};
  const Frame want_pose = sim.link_pose(0) * mount;
  EXPECT_LT((scan.pose.translation - want_pose.translation).norm(), 1e-12);
  EXPECT_LT((scan.pose.rotation - want_pose.rotation).norm(), 1e-12);
  const Eigen::Matrix3d R = rotation_from_rpy(rpy_deg * kPi / 180.0);
  int on_box = 0;
  for (int i = 0; i < spec.rays(); ++i) {
    const Eigen::Vector3d d = ray_direction(spec, scan, i), o = scan.pose.translation;
    double want = std::min(to_plane(o, d, 0.0, spec.range_min, spec.range_max), to_box(o, d, centre, R, half));
    if (want > spec.range_max) want = kInf;
    if (want < to_plane(o, d, 0.0, spec.range_min, spec.range_max)) ++on_box;
    const double got = scan.ranges[static_cast<std::size_t>(i)];
    if (std::isinf(want))
      EXPECT_TRUE(std::isinf(got)) << i << " " << got;
    else
      EXPECT_NEAR(got, want, 1e-6) << i;
  }
  EXPECT_GT(on_box, 100);
}

// Range noise: the same seed repeats every scan bit for bit, another seed does not; against the exact
// scan (noise 0) the errors have mean 0 and the standard deviation `noise` within 4 standard errors; a
// miss stays +inf.
TEST(Lidar, NoiseRepeatsWithTheSeedAndHasItsSigma) {
  const std::string attrs = "channels=\"32\" beams=\"256\" elevation_min_deg=\"-40\" elevation_max_deg=\"20\"";
  const WorldDescription noisy = lidar_world(attrs + " noise=\"0.02\""), exact = lidar_world(attrs);
  const RoverModel model = load_rover_model(noisy.rover.urdf);
  Simulation a(seeded(noisy, 5), model), b(seeded(noisy, 5), model), c(seeded(noisy, 6), model), e(exact, model);
  const auto& ra = a.sensors().lidars[0].ranges;
  const auto& rb = b.sensors().lidars[0].ranges;
  const auto& rc = c.sensors().lidars[0].ranges;
  const auto& re = e.sensors().lidars[0].ranges;
  double n = 0.0, sum = 0.0, sum2 = 0.0;
  bool seed_differs = false;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(std::memcmp(&ra[i], &rb[i], sizeof(double)), 0) << i;
    if (std::isinf(re[i])) {
      EXPECT_TRUE(std::isinf(ra[i])) << i;
      continue;
    }
    seed_differs = seed_differs || ra[i] != rc[i];
    const double err = ra[i] - re[i];
    n += 1.0;
    sum += err;
    sum2 += err * err;
  }
  ASSERT_GT(n, 3000.0);
  EXPECT_TRUE(seed_differs);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::fabs(mean), 4.0 * 0.02 / std::sqrt(n)) << mean;
  EXPECT_LT(std::fabs(sigma - 0.02), 4.0 * 0.02 / std::sqrt(2.0 * n)) << sigma;
}

// A lidar scans at its own rate: 20 Hz on a 1 kHz step is every 50th step, holding in between.
TEST(Lidar, ScansAtItsRate) {
  const WorldDescription w = lidar_world("rate_hz=\"20\" beams=\"8\"");
  Simulation sim(w, load_rover_model(w.rover.urdf));
  for (int k = 1; k <= 120; ++k) {
    sim.step();
    const SampleTime& s = sim.sensors().lidars[0].sample;
    EXPECT_EQ(s.samples, 1 + k / 50) << k;
    EXPECT_NEAR(s.time, 0.05 * (k / 50), 1e-12) << k;
  }
}

// the InputError of a world with `lidar` in <sensors>, the <lidar> on line 4
std::string lidar_error(const std::string& lidar, const std::string& physics = "") {
  try {
    const WorldDescription w = parse_world(
        "<world>\n" + rover_line() + "\n<ground/>" + physics + "\n<sensors>" + lidar + "</sensors>\n</world>\n",
        source_path("worlds/bad.world"));
    Simulation sim(w, load_rover_model(w.rover.urdf));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_lidar_error(const std::string& lidar, const std::string& needle, const std::string& physics = "") {
  const std::string msg = lidar_error(lidar, physics);
  EXPECT_EQ(msg.rfind(source_path("worlds/bad.world") + ":4: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(Lidar, BadAttributesAreOneLineAtTheLidar) {
  expect_lidar_error("<lidar fov=\"90\"/>", "unknown attribute 'fov' of <lidar>");
  expect_lidar_error("<lidar noise=\"-0.1\"/>", "attribute 'noise' of <lidar>: -0.1 is out of range");
  expect_lidar_error("<lidar beams=\"0\"/>", "attribute 'beams' of <lidar>: 0 is out of range");
  expect_lidar_error("<lidar channels=\"2.5\"/>", "attribute 'channels' of <lidar>: '2.5' is not an integer");
  expect_lidar_error("<lidar range_min=\"5\" range_max=\"5\"/>", "range_min 5 m is not below range_max 5 m");
  expect_lidar_error("<lidar rate_hz=\"2000\"/>", "attribute 'rate_hz' of <lidar>: 2000 Hz is above the physics rate");
  expect_lidar_error("<lidar azimuth_min_deg=\"-200\" azimuth_max_deg=\"200\"/>", "span at most 360 deg");
  expect_lidar_error("<lidar link=\"mast\"/>", "attribute 'link' of <lidar>: the rover has no link 'mast'");
  expect_lidar_error("<lidar name=\"a\"/><lidar name=\"a\"/>", "<lidar> name 'a' is already used on line 4");
  EXPECT_EQ(lidar_error("<lidar name=\"a\"/><lidar name=\"b\" link=\"base_link\"/>"), "");
}

}  // namespace
}  // namespace mobmanip::sim::test
