// The cameras (<camera> in <sensors>) of a running Simulation, through a recording SensorImageRenderer (no
// GL here: test/render/sensor_camera_renderer_test.cpp draws them): the camera follows its link, images
// come at the camera's rate, depth noise repeats with the seed and has its sigma, a missing renderer and
// bad attributes are one line at the camera's FILE:LINE; the depth PNG's millimetre coding.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "camera_image_file.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/sensor_images.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kInf = std::numeric_limits<float>::infinity();

// Records what the simulation asks for; fills the depth with a constant (left half) and +inf (right half).
class RecordingRenderer : public SensorImageRenderer {
 public:
  struct Call {
    std::size_t camera;
    double time;
    Frame pose;
    std::vector<Frame> bodies;
  };
  std::vector<CameraSensorSpec> cameras;
  std::vector<Call> calls;
  int begun = 0;
  float depth = 2.5f;

  void begin(const SceneDescription& scene, const std::vector<CameraSensorSpec>& c, const std::string&) override {
    ++begun;
    cameras = c;
    EXPECT_FALSE(scene.body_names.empty());
  }
  void render(std::size_t k, const ScenePoses& poses, CameraImage& image) override {
    calls.push_back({k, poses.time, image.pose, poses.bodies});
    EXPECT_EQ(image.rgb.size(), 3u * cameras[k].pixels());
    for (std::size_t i = 0; i < image.depth.size(); ++i)
      image.depth[i] =
          (i % static_cast<std::size_t>(image.width)) * 2 < static_cast<std::size_t>(image.width) ? depth : kInf;
  }
};

WorldDescription camera_world(const std::string& cameras, std::uint64_t seed = 1) {
  WorldDescription w = world_from_text(rover_line() + "<ground/><sensors>" + cameras + "</sensors>", "camera.world");
  w.seed = seed;
  return w;
}

// the rotation of Z-Y-X angles (deg), built here axis by axis
Eigen::Matrix3d zyx_deg(double roll, double pitch, double yaw) {
  const double d = kPi / 180.0;
  return Eigen::Matrix3d(Eigen::AngleAxisd(yaw * d, Eigen::Vector3d::UnitZ())) *
         Eigen::Matrix3d(Eigen::AngleAxisd(pitch * d, Eigen::Vector3d::UnitY())) *
         Eigen::Matrix3d(Eigen::AngleAxisd(roll * d, Eigen::Vector3d::UnitX()));
}

// A hand camera on arm_link_5 while the rover drives and the arm moves: at every image its pose is the
// link's world pose (of that very step, also in the scene poses handed to the renderer) times the mount
// (xyz, then the Z-Y-X rotation), not the mount times the link.
TEST(CameraSensor, FollowsItsLinkAtEverySample) {
  const WorldDescription w = camera_world(
      "<camera name=\"hand\" link=\"arm_link_5\" xyz=\"0.05 -0.02 0.03\" rpy_deg=\"10 50 -20\" rate_hz=\"20\" "
      "width=\"8\" height=\"6\"/>");
  RecordingRenderer renderer;
  Simulation sim(w, load_rover_model(w.rover.urdf), &renderer);
  const int link = sim.model().link_index("arm_link_5");
  ASSERT_GE(link, 0);
  const Frame mount{zyx_deg(10, 50, -20), Eigen::Vector3d(0.05, -0.02, 0.03)};
  RoverCommand cmd;
  cmd.wheel_rate.fill(2.0);
  cmd.arm_q = sim.state().arm_q;
  for (int i = 0; i < cmd.arm_q.size(); ++i) cmd.arm_q[i] += 0.4;
  cmd.arm_qd = ArmVector::Zero(cmd.arm_q.size());
  sim.set_command(cmd);
  double moved = 0.0;
  const Eigen::Vector3d start = sim.sensors().cameras[0].pose.translation;
  for (int step = 0; step < 600; ++step) {
    const std::size_t before = renderer.calls.size();
    sim.step();
    if (renderer.calls.size() == before) continue;
    const CameraImage& image = sim.sensors().cameras[0];
    const Frame link_pose = sim.link_pose(link);
    const Frame expected{link_pose.rotation * mount.rotation,
                         link_pose.rotation * mount.translation + link_pose.translation};
    EXPECT_LT((image.pose.translation - expected.translation).norm(), 1e-12) << image.sample.time;
    EXPECT_LT((image.pose.rotation - expected.rotation).norm(), 1e-12) << image.sample.time;
    const RecordingRenderer::Call& call = renderer.calls.back();
    EXPECT_LT((call.pose.translation - expected.translation).norm(), 1e-12);
    EXPECT_EQ(call.time, sim.state().time);
    EXPECT_LT((call.bodies[static_cast<std::size_t>(link)].translation - link_pose.translation).norm(), 1e-12);
    moved = (image.pose.translation - start).norm();
  }
  EXPECT_GT(moved, 0.05);  // the link moved, so the check above followed it
}

// Images at the camera's rate: after T s, floor(T rate) + 1 images (the first at t = 0), each renderer call
// one image, the two cameras on their own clocks; begin() once.
TEST(CameraSensor, TakesFloorOfTRatePlusOneImages) {
  const WorldDescription w = camera_world(
      "<camera name=\"a\" rate_hz=\"10\" width=\"4\" height=\"3\"/>"
      "<camera name=\"b\" rate_hz=\"3\" width=\"4\" height=\"3\" depth=\"false\"/>");
  RecordingRenderer renderer;
  Simulation sim(w, load_rover_model(w.rover.urdf), &renderer);
  EXPECT_EQ(renderer.begun, 1);
  const double T = 1.25;
  for (long k = 0; k < std::lround(T / sim.dt()); ++k) sim.step();
  const auto& cams = sim.sensors().cameras;
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams[0].sample.samples, 13);  // floor(12.5) + 1
  EXPECT_EQ(cams[1].sample.samples, 4);   // floor(3.75) + 1
  EXPECT_NEAR(cams[1].sample.time, 1.0, 1e-12);
  EXPECT_TRUE(cams[1].depth.empty());
  EXPECT_EQ(renderer.calls.size(), 17u);
  EXPECT_EQ(sim.state().sensors->cameras[0].name, "a");
}

// Depth noise: the same seed repeats every image bit for bit, another seed does not; the errors have mean 0
// and the standard deviation depth_noise within 4 standard errors; no return stays +inf.
TEST(CameraSensor, DepthNoiseRepeatsWithTheSeedAndHasItsSigma) {
  const std::string cam = "<camera depth_noise=\"0.01\" width=\"80\" height=\"60\"/>";
  RecordingRenderer ra, rb, rc;
  const RoverModel model = load_rover_model(camera_world(cam).rover.urdf);
  Simulation a(camera_world(cam, 5), model, &ra), b(camera_world(cam, 5), model, &rb),
      c(camera_world(cam, 6), model, &rc);
  const std::vector<float>& da = a.sensors().cameras[0].depth;
  const std::vector<float>& db = b.sensors().cameras[0].depth;
  const std::vector<float>& dc = c.sensors().cameras[0].depth;
  ASSERT_EQ(da.size(), 4800u);
  EXPECT_EQ(std::memcmp(da.data(), db.data(), da.size() * sizeof(float)), 0);
  double n = 0.0, sum = 0.0, sum2 = 0.0;
  bool differs = false;
  for (std::size_t i = 0; i < da.size(); ++i) {
    if (i % 80 >= 40) {
      EXPECT_TRUE(std::isinf(da[i])) << i;
      continue;
    }
    differs = differs || da[i] != dc[i];
    const double e = static_cast<double>(da[i]) - 2.5;
    n += 1.0;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_TRUE(differs);
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::fabs(mean), 4.0 * 0.01 / std::sqrt(n)) << mean;
  EXPECT_LT(std::fabs(sigma - 0.01), 4.0 * 0.01 / std::sqrt(2.0 * n)) << sigma;
}

// Noise off: every image's depth is the renderer's, bit for bit (2.5 m on the left half, +inf on the right),
// on each image of a drive.
TEST(CameraSensor, NoiseOffGivesTheRenderersDepthExactly) {
  const WorldDescription w = camera_world("<camera depth_noise=\"0\" rate_hz=\"50\" width=\"10\" height=\"4\"/>");
  RecordingRenderer renderer;
  renderer.depth = 1.2345678f;
  Simulation sim(w, load_rover_model(w.rover.urdf), &renderer);
  RoverCommand cmd;
  cmd.wheel_rate.fill(2.0);
  cmd.arm_q = sim.state().arm_q;
  cmd.arm_qd = ArmVector::Zero(cmd.arm_q.size());
  sim.set_command(cmd);
  const CameraImage& image = sim.sensors().cameras[0];
  ASSERT_EQ(image.depth.size(), 40u);
  for (int step = 0; step <= 100; ++step) {  // the readings hold between images: each image is checked
    for (std::size_t i = 0; i < image.depth.size(); ++i)
      if (i % 10 < 5)
        EXPECT_EQ(image.depth[i], 1.2345678f) << step << " " << i;
      else
        EXPECT_TRUE(std::isinf(image.depth[i])) << step << " " << i;
    if (step < 100) sim.step();
  }
  EXPECT_EQ(image.sample.samples, 6);  // t = 0, 0.02, ..., 0.1 s
  EXPECT_EQ(renderer.calls.size(), 6u);
}

// the InputError of a world with `sensors` in <sensors> (the first sensor on line 4), with or without a renderer
std::string camera_error(const std::string& sensors, bool with_renderer = true, const std::string& physics = "") {
  try {
    const WorldDescription w = parse_world(
        "<world>\n" + rover_line() + "\n<ground/>" + physics + "\n<sensors>" + sensors + "</sensors>\n</world>\n",
        source_path("worlds/bad.world"));
    RecordingRenderer renderer;
    Simulation sim(w, load_rover_model(w.rover.urdf), with_renderer ? &renderer : nullptr);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_camera_error(const std::string& camera, const std::string& needle, bool with_renderer = true) {
  const std::string msg = camera_error(camera, with_renderer);
  EXPECT_EQ(msg.rfind(source_path("worlds/bad.world") + ":4: ", 0), 0u) << msg;
  EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

TEST(CameraSensor, BadAttributesAreOneLineAtTheCamera) {
  expect_camera_error("<camera eye=\"0 0 1\"/>", "unknown attribute 'eye' of <camera>");
  expect_camera_error("<camera link=\"mast\"/>", "attribute 'link' of <camera>: the rover has no link 'mast'");
  expect_camera_error("<camera rate_hz=\"2000\"/>",
                      "attribute 'rate_hz' of <camera>: 2000 Hz is above the physics rate");
  expect_camera_error("<camera width=\"0\"/>", "attribute 'width' of <camera>: 0 is out of range");
  expect_camera_error("<camera height=\"4097\"/>", "attribute 'height' of <camera>: 4097 is out of range");
  expect_camera_error("<camera width=\"32.5\"/>", "attribute 'width' of <camera>: '32.5' is not an integer");
  expect_camera_error("<camera near=\"2\" far=\"2\"/>", "<camera> 'camera_1': near 2 m is not below far 2 m");
  expect_camera_error("<camera fov_deg=\"180\"/>", "fov_deg 180 is not inside (0, 180) deg");
  expect_camera_error("<camera fov_deg=\"0\"/>", "fov_deg 0 is not inside (0, 180) deg");
  expect_camera_error("<camera depth_noise=\"-0.1\"/>", "attribute 'depth_noise' of <camera>: -0.1 is out of range");
  expect_camera_error("<camera depth=\"maybe\"/>", "attribute 'depth' of <camera>: expected true or false");
  expect_camera_error("<camera name=\"a/b\"/>", "may hold only letters, digits");
  expect_camera_error("<camera name=\"a\"/><camera name=\"a\"/>", "<camera> name 'a' is already used on line 4");
  expect_camera_error("<camera name=\"mast\"/>", "<camera> 'mast' needs a renderer", false);
  EXPECT_EQ(camera_error("<camera name=\"a\"/><camera name=\"b\" link=\"arm_link_5\"/><lidar name=\"a\"/>"), "");
}

// The depth PNG stores round(1000 d) mm: 0 for no return, 65535 from 65.535 m on, at least 1 for a return.
TEST(CameraSensor, DepthMillimetres) {
  using detail::depth_millimetres;
  EXPECT_EQ(depth_millimetres(kInf), 0);
  EXPECT_EQ(depth_millimetres(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(depth_millimetres(-1.0f), 0);
  EXPECT_EQ(depth_millimetres(0.0f), 0);
  EXPECT_EQ(depth_millimetres(0.0002f), 1);
  EXPECT_EQ(depth_millimetres(1.2344f), 1234);
  EXPECT_EQ(depth_millimetres(1.2346f), 1235);
  EXPECT_EQ(depth_millimetres(65.535f), 65535);
  EXPECT_EQ(depth_millimetres(80.0f), 65535);
}

}  // namespace
}  // namespace mobmanip::sim::test
