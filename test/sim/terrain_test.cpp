// Terrain: heightfields (PNG and value noise) land in ODE the way the world file says, rocks scale,
// ramps and pushable boxes behave.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>

#include "mobmanip/sim/error.hpp"
#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// ---- a minimal grey 8-bit PNG writer (stored deflate blocks), so the test needs no image library ----
std::uint32_t crc32(const std::uint8_t* p, std::size_t n, std::uint32_t c = 0xffffffffu) {
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c;
}
void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
}
void chunk(std::vector<std::uint8_t>& out, const char* type, const std::vector<std::uint8_t>& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  std::vector<std::uint8_t> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put32(out, crc32(body.data(), body.size()) ^ 0xffffffffu);
}
void write_grey_png(const std::string& path, int w, int h, const std::vector<std::uint8_t>& pixels) {
  std::vector<std::uint8_t> raw;  // each row: filter byte 0, then the pixels
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), pixels.begin() + y * w, pixels.begin() + (y + 1) * w);
  }
  std::vector<std::uint8_t> z{0x78, 0x01};
  std::uint32_t a = 1, b = 0;
  for (std::uint8_t c : raw) {
    a = (a + c) % 65521u;
    b = (b + a) % 65521u;
  }
  for (std::size_t off = 0; off < raw.size() || off == 0; off += 65535) {
    const std::size_t len = std::min<std::size_t>(65535, raw.size() - off);
    z.push_back(off + len >= raw.size() ? 1 : 0);
    z.push_back(static_cast<std::uint8_t>(len & 0xff));
    z.push_back(static_cast<std::uint8_t>(len >> 8));
    z.push_back(static_cast<std::uint8_t>(~len & 0xff));
    z.push_back(static_cast<std::uint8_t>((~len >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + static_cast<long>(off), raw.begin() + static_cast<long>(off + len));
    if (off + len >= raw.size()) break;
  }
  put32(z, (b << 16) | a);
  std::vector<std::uint8_t> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(w));
  put32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, 0, 0, 0, 0});  // 8-bit grey, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", z);
  chunk(png, "IEND", {});
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()), static_cast<long>(png.size()));
}

// A PNG ramp: grey level grows with the image row, so the terrain falls towards +y (image row 0 is the
// +y edge). The rover dropped on it rolls by -atan(amplitude / size) and rests at the image's height.
TEST(Terrain, PngHeightmapHasTheImagesSlopeAndOrientation) {
  const int n = 64;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      px[static_cast<std::size_t>(r * n + c)] = static_cast<std::uint8_t>(std::lround(255.0 * r / (n - 1)));
  const std::string png = temp_file("ramp.png", "");
  write_grey_png(png, n, n, px);
  const double amplitude = 0.6, size = 12.0;
  const WorldDescription world =
      world_from_text(rover_line() + "<heightfield png=\"" + png + "\" size=\"12 12\" amplitude=\"0.6\"/>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  // at the samples: the grey level of image row n - 1 - iy, scaled
  for (int iy : {3, 20, 31, 50}) {
    const double y = -0.5 * size + size * iy / (n - 1);
    EXPECT_NEAR(sim.terrain_height(1.0, y), amplitude * px[static_cast<std::size_t>((n - 1 - iy) * n)] / 255.0, 1e-9);
  }
  FixedCommand ctl;
  ctl.command.arm_q = sim.state().arm_q;
  run_steps(sim, ctl, 2.0, [](const RoverState&) {});
  const RoverState& s = sim.state();
  EXPECT_NEAR(s.roll, -std::atan(amplitude / size), 0.3 * kDeg);
  EXPECT_NEAR(s.pitch, 0.0, 0.3 * kDeg);
  for (int i = 0; i < kWheelCount; ++i) {
    EXPECT_TRUE(s.wheel_contact[static_cast<std::size_t>(i)]) << "wheel " << i + 1;
    const Eigen::Vector3d& p = s.wheel_ground[static_cast<std::size_t>(i)];
    EXPECT_NEAR(p.z(), amplitude * (0.5 - p.y() / size), 0.005) << "wheel " << i + 1;
  }
}

// Value noise: every wheel rests on the height the grid gives at its contact point.
TEST(Terrain, NoiseHeightfieldMatchesItsGridUnderTheWheels) {
  const WorldDescription world = world_from_text(
      rover_line() +
      "<heightfield size=\"10 10\" samples=\"101 101\" amplitude=\"0.3\" feature=\"2\" seed=\"9\" flat_radius=\"0\"/>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  FixedCommand ctl;
  ctl.command.arm_q = sim.state().arm_q;
  run_steps(sim, ctl, 2.0, [](const RoverState&) {});
  const RoverState& s = sim.state();
  int touching = 0;
  for (int i = 0; i < kWheelCount; ++i) {
    if (!s.wheel_contact[static_cast<std::size_t>(i)]) continue;
    ++touching;
    const Eigen::Vector3d& p = s.wheel_ground[static_cast<std::size_t>(i)];
    EXPECT_NEAR(p.z(), sim.terrain_height(p.x(), p.y()), 0.01) << "wheel " << i + 1;
  }
  EXPECT_GE(touching, 5);
  double lo = 1e9, hi = -1e9;  // not vacuous: the wheels stand at different heights
  for (const auto& p : s.wheel_ground) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  EXPECT_GT(hi - lo, 0.02);
}

TEST(Terrain, BadPngIsAnInputErrorWithTheLine) {
  const std::string not_png = temp_file("not.png", "this is not an image");
  const std::string xml = "<world>\n<rover urdf=\"" + source_path("urdf/rover.urdf") + "\"/>\n<heightfield png=\"" +
                          not_png + "\"/>\n</world>";
  const WorldDescription w = parse_world(xml, temp_file("png.world", xml));
  try {
    Simulation sim(w, load_rover_model(w.rover.urdf));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("png.world:3: "), std::string::npos) << e.what();
  }
}

// A ramp of 10 deg is climbed; its top is at the given height.
TEST(Terrain, RampIsClimbedToItsHeight) {
  const WorldDescription world =
      world_from_text(rover_line("speed=\"0.25\"") +
                      "<ground/><ramp position=\"1.0 0 0\" length=\"2.0\" width=\"1.6\" height=\"0.35\"/>"
                      "<box position=\"4.0 0 0.175\" size=\"2.0 1.6 0.35\"/>"
                      "<mission><drive_to position=\"4.2 0\" tolerance=\"0.05\"/></mission>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  const double start_z = sim.state().body.translation.z() - world.rover.clearance;
  MissionController ctl;
  ctl.start(sim.model(), sim.world());
  double max_pitch = 0.0;
  run_steps(sim, ctl, 30.0, [&](const RoverState& s) { max_pitch = std::max(max_pitch, -s.pitch); });
  ASSERT_TRUE(ctl.finished());
  EXPECT_TRUE(ctl.goals()[0].reached);
  EXPECT_NEAR(sim.state().body.translation.z(), start_z + 0.35, 0.02);
  EXPECT_NEAR(max_pitch, std::atan2(0.35, 2.0), 1.5 * kDeg);  // the body follows the slope
}

// A box with a mass in front of the left wheels is pushed away.
TEST(Terrain, BoxWithMassIsPushedAside) {
  const WorldDescription world =
      world_from_text(rover_line() +
                      "<ground/><box name=\"crate\" position=\"0.9 0.35 0.125\" size=\"0.25 0.25 0.25\" mass=\"1\"/>"
                      "<mission><drive_to position=\"2.5 0\" tolerance=\"0.05\"/></mission>");
  Simulation sim(world, load_rover_model(world.rover.urdf));
  ASSERT_EQ(sim.scene().body_names.back(), "crate");
  MissionController ctl;
  ctl.start(sim.model(), sim.world());
  run_steps(sim, ctl, 20.0, [](const RoverState&) {});
  ScenePoses poses;
  sim.scene_poses(poses);
  ASSERT_EQ(poses.bodies.size(), sim.scene().body_names.size());
  EXPECT_GT((poses.bodies.back().translation - Eigen::Vector3d(0.9, 0.35, 0.125)).norm(), 0.3);
}

}  // namespace
}  // namespace mobmanip::sim::test
