// The simulator's cameras drawn by the off-screen renderer (render::SensorCameraRenderer): the depth image
// of a Simulation against analytic ray-plane and ray-box distances pixel by pixel, the RGB image where the
// scene changes, the same seed giving the same images, renderers shared by cameras of one size. Skipped
// when no GL context can be made.

#include "mobmanip/render/sensor_camera_renderer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/world.hpp"

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// the test's box: centre, yaw (deg), full size; static, blue
const Eigen::Vector3d kBoxCentre(-3.0, 0.4, 0.3);
const double kBoxYawDeg = 30.0;
const Eigen::Vector3d kBoxSize(0.8, 0.6, 0.6);

// A camera at the rear of base_link looking backwards (away from the wheels and the arm), a little down.
const char* kRearCamera =
    "<camera name=\"rear\" xyz=\"-0.6 0 0.3\" rpy_deg=\"0 12 175\" width=\"160\" height=\"120\" fov_deg=\"60\" "
    "near=\"0.1\" far=\"20\"";

bool have_gl() {
  std::string error;
  return mr::create_offscreen_context(mr::GlContextOptions{}, &error) != nullptr;
}

ms::WorldDescription world(const std::string& camera_attrs, bool with_box, std::uint64_t seed = 1) {
  std::string box;
  if (with_box) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "<box position=\"%g %g %g\" size=\"%g %g %g\" rpy_deg=\"0 0 %g\" rgba=\"0.15 0.25 0.85 1\"/>",
                  kBoxCentre.x(), kBoxCentre.y(), kBoxCentre.z(), kBoxSize.x(), kBoxSize.y(), kBoxSize.z(), kBoxYawDeg);
    box = text;
  }
  const std::string xml = "<world name=\"cam\" duration=\"10\">\n<rover urdf=\"../urdf/rover.urdf\"/>\n<ground/>" +
                          box + "<sensors>" + camera_attrs + "/></sensors>\n</world>\n";
  ms::WorldDescription w = ms::parse_world(xml, std::string(MOBMANIP_SOURCE_DIR) + "/worlds/cam.world");
  w.seed = seed;
  return w;
}

// What a pixel's ray meets, found in closed form: 0 nothing (within far), 1 the ground plane z = 0,
// 2 + f face f of the box; and the depth (distance along the camera's +x, the ray scaled to x = 1).
struct Hit {
  int surface = 0;
  double depth = kInf;
};

Hit analytic_hit(const ms::CameraSensorSpec& spec, const mobmanip::Frame& pose, int u, int v) {
  const Eigen::Vector3d o = pose.translation;
  const Eigen::Vector3d d = pose.rotation * ms::camera_pixel_ray(spec, u, v);  // x-component 1 in the camera
  Hit best;
  if (d.z() < 0.0) best = {1, -o.z() / d.z()};
  // the box, face by face: a face plane crossed inside its rectangle
  const Eigen::Matrix3d R(Eigen::AngleAxisd(kBoxYawDeg * kPi / 180.0, Eigen::Vector3d::UnitZ()));
  const Eigen::Vector3d e = 0.5 * kBoxSize;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector3d n = (side ? 1.0 : -1.0) * R.col(axis);
      const double along = n.dot(d);
      if (along >= 0.0) continue;  // only faces turned towards the camera
      const double t = (n.dot(kBoxCentre) + e[axis] - n.dot(o)) / along;
      const Eigen::Vector3d local = R.transpose() * (o + t * d - kBoxCentre);
      bool inside = t > 0.0;
      for (int k = 0; k < 3; ++k)
        if (k != axis && std::fabs(local[k]) > e[k]) inside = false;
      if (inside && t < best.depth) best = {2 + 2 * axis + side, t};
    }
  if (best.depth > spec.far_clip) best = Hit{};
  return best;
}

// The analytic answer of every pixel, and whether its 3 x 3 neighbours all meet the same surface (an
// edge pixel is covered partly by two surfaces, and rasterisation decides it at the pixel centre only)
struct Truth {
  std::vector<Hit> hits;
  std::vector<bool> interior;
};

Truth truth(const ms::CameraSensorSpec& spec, const mobmanip::Frame& pose) {
  const int w = spec.width, h = spec.height;
  Truth t;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) t.hits.push_back(analytic_hit(spec, pose, u, v));
  t.interior.assign(t.hits.size(), false);
  for (int v = 1; v + 1 < h; ++v)
    for (int u = 1; u + 1 < w; ++u) {
      bool same = true;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du)
          same = same && t.hits[static_cast<std::size_t>((v + dv) * w + u + du)].surface ==
                             t.hits[static_cast<std::size_t>(v * w + u)].surface;
      t.interior[static_cast<std::size_t>(v * w + u)] = same;
    }
  return t;
}

// The depth tolerance at depth z, from the depth buffer and float32 arithmetic:
// - the 24-bit depth buffer's step, 2^-24 in window depth, is 2^-24 z^2 (f - n) / (n f) m (the derivative
//   of read_depth's inversion of the perspective divide); the rasteriser interpolates window depth in
//   float32, a few ulps of d ~ 1, i.e. a few steps: 4 of them;
// - the vertices and matrices are float32: the ground plane is one quad of half-extent max(200, 0.8 f) m
//   (draw_passes.cpp), so its corners are rounded by 2^-24 x 200 m = 1.2e-5 m, and the model, view and
//   projection products add as much each: 4 x that.
// Measured: ground errors grow to 1.1e-4 m at 15 m (a fifth of the tolerance there), box errors stay
// within 5e-6 m at 2 m.
double depth_tolerance(const ms::CameraSensorSpec& s, double z) {
  const double step = std::ldexp(1.0, -24) * z * z * (s.far_clip - s.near_clip) / (s.near_clip * s.far_clip);
  const double vertex = std::ldexp(1.0, -24) * std::max(200.0, 0.8 * s.far_clip);
  return 4.0 * step + 4.0 * vertex;
}

// Depth against the closed-form distances: every interior pixel that meets the ground or the box reads
// its depth within depth_tolerance(), every interior pixel that meets nothing reads +inf; the box covers
// hundreds of pixels, the checked pixels most of the image.
TEST(SensorCameraRenderer, DepthIsTheRayPlaneAndRayBoxDistance) {
  if (!have_gl()) GTEST_SKIP() << "no GL context";
  const ms::WorldDescription w = world(kRearCamera, true);
  mr::SensorCameraRenderer renderer;
  ms::Simulation sim(w, ms::load_rover_model(w.rover.urdf), &renderer);
  const ms::CameraSensorSpec& spec = w.sensors.cameras[0];
  const ms::CameraImage& image = sim.sensors().cameras[0];
  ASSERT_EQ(image.sample.samples, 1);
  const Truth t = truth(spec, image.pose);
  int checked = 0, box = 0, sky = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < t.hits.size(); ++i) {
    if (!t.interior[i]) continue;
    ++checked;
    const Hit& hit = t.hits[i];
    const double got = image.depth[i];
    if (hit.surface == 0) {
      EXPECT_TRUE(std::isinf(got)) << "pixel " << i << " reads " << got;
      ++sky;
      continue;
    }
    box += hit.surface >= 2;
    EXPECT_NEAR(got, hit.depth, depth_tolerance(spec, hit.depth)) << "pixel " << i << " surface " << hit.surface;
    worst = std::max(worst, std::fabs(got - hit.depth) / depth_tolerance(spec, hit.depth));
  }
  EXPECT_GT(checked, 160 * 120 * 8 / 10);
  EXPECT_GT(box, 300);
  EXPECT_GT(sky, 1000);
  RecordProperty("worst_error_over_tolerance", std::to_string(worst));
}

// The RGB image where the scene differs: the same run with and without the box differs on every interior
// box pixel (and the box pixels are its blue), and is identical on every pixel that sees the sky in both.
TEST(SensorCameraRenderer, RgbDiffersWhereTheBoxIs) {
  if (!have_gl()) GTEST_SKIP() << "no GL context";
  const ms::WorldDescription with = world(kRearCamera, true), without = world(kRearCamera, false);
  mr::SensorCameraRenderer ra, rb;
  const ms::RoverModel model = ms::load_rover_model(with.rover.urdf);
  ms::Simulation a(with, model, &ra), b(without, model, &rb);
  const ms::CameraImage& ia = a.sensors().cameras[0];
  const ms::CameraImage& ib = b.sensors().cameras[0];
  const Truth t = truth(with.sensors.cameras[0], ia.pose);
  int box = 0, sky = 0;
  for (std::size_t i = 0; i < t.hits.size(); ++i) {
    if (!t.interior[i]) continue;
    const std::uint8_t* pa = &ia.rgb[3 * i];
    const std::uint8_t* pb = &ib.rgb[3 * i];
    if (t.hits[i].surface >= 2) {
      ++box;
      EXPECT_GT(std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) + std::abs(pa[2] - pb[2]), 30) << i;
      EXPECT_GT(pa[2], pa[0] + 20) << "box pixel " << i << " is not blue";
    } else if (t.hits[i].surface == 0) {
      ++sky;
      EXPECT_EQ(std::memcmp(pa, pb, 3), 0) << "sky pixel " << i;
    }
  }
  EXPECT_GT(box, 300);
  EXPECT_GT(sky, 1000);
}

// Same world, same seed: bit-identical RGB and (noisy) depth images along a drive; another seed changes the
// depth noise only.
TEST(SensorCameraRenderer, SameSeedSameImages) {
  if (!have_gl()) GTEST_SKIP() << "no GL context";
  const std::string cam = std::string(kRearCamera) + " depth_noise=\"0.005\" rate_hz=\"20\"";
  const ms::RoverModel model = ms::load_rover_model(world(cam, true).rover.urdf);
  mr::SensorCameraRenderer ra, rb, rc;
  ms::Simulation a(world(cam, true, 3), model, &ra), b(world(cam, true, 3), model, &rb),
      c(world(cam, true, 4), model, &rc);
  ms::RoverCommand cmd;
  cmd.wheel_rate.fill(-2.0);
  for (ms::Simulation* s : {&a, &b, &c}) s->set_command(cmd);
  for (int step = 0; step < 200; ++step) {
    for (ms::Simulation* s : {&a, &b, &c}) s->step();
    if (step % 50 != 49) continue;
    const ms::CameraImage& ia = a.sensors().cameras[0];
    const ms::CameraImage& ib = b.sensors().cameras[0];
    const ms::CameraImage& ic = c.sensors().cameras[0];
    EXPECT_EQ(ia.rgb, ib.rgb) << step;
    EXPECT_EQ(std::memcmp(ia.depth.data(), ib.depth.data(), ia.depth.size() * sizeof(float)), 0) << step;
    EXPECT_NE(std::memcmp(ia.depth.data(), ic.depth.data(), ia.depth.size() * sizeof(float)), 0) << step;
  }
  EXPECT_EQ(a.sensors().cameras[0].sample.samples, 5);
}

// Cameras of one size share a renderer; another size gets its own.
TEST(SensorCameraRenderer, OneRendererPerImageSize) {
  if (!have_gl()) GTEST_SKIP() << "no GL context";
  const std::string two =
      "<camera name=\"a\" width=\"64\" height=\"48\"/><camera name=\"b\" width=\"64\" height=\"48\"";
  const ms::WorldDescription same = world(two, false), other = world(two + "/><camera name=\"c\" width=\"32\"", false);
  const ms::RoverModel model = ms::load_rover_model(same.rover.urdf);
  mr::SensorCameraRenderer r1, r2;
  ms::Simulation a(same, model, &r1), b(other, model, &r2);
  EXPECT_EQ(r1.renderer_count(), 1u);
  EXPECT_EQ(r2.renderer_count(), 2u);
  EXPECT_FALSE(r1.description().empty());
}

}  // namespace
