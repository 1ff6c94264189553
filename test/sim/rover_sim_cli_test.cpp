// The rover_sim command line (docs/simulator.md): exit codes, one-line errors naming the option or FILE:LINE,
// outputs complete or absent, signals, and byte-identical telemetry for the same world, seed and options.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <Eigen/Core>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include "cli_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

std::string bad_world(const std::string& name, const std::string& body) {
  return temp_file(name, "<world>\n<rover urdf=\"" + source_path("urdf/rover.urdf") + "\"/>\n" + body + "\n</world>\n");
}

TEST(RoverSimCli, HelpAndVersion) {
  const Result h = run_cli("--help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.out.find("--world"), std::string::npos);
  const Result v = run_cli("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("rover_sim"), std::string::npos);
}

TEST(RoverSimCli, BadWorldFilesExit2WithFileAndLine) {
  const std::string unknown = bad_world("unknown.world", "<ground/>\n<volcano/>");
  expect_bad_input(run_cli("--quiet --world " + unknown), "unknown.world:4: unknown element <volcano>");
  const std::string number = bad_world("number.world", "<ground/>\n<stairs rise=\"0.1.5\"/>");
  expect_bad_input(run_cli("--quiet --world " + number), "number.world:4: ");
  const std::string nan_pose =
      temp_file("nan.world", "<world>\n<ground/>\n<rover urdf=\"" + source_path("urdf/rover.urdf") +
                                 "\" position=\"nan 0 0\"/>\n</world>");
  expect_bad_input(run_cli("--quiet --world " + nan_pose), "nan.world:3: ");
  const std::string no_urdf =
      temp_file("nourdf.world", "<world>\n<ground/>\n\n<rover urdf=\"missing/rover.urdf\"/>\n</world>");
  expect_bad_input(run_cli("--quiet --world " + no_urdf), "nourdf.world:4: file not found");
  // a lidar: a negative noise, zero beams, a rate above the physics rate, a range_min above range_max
  for (const auto& [attrs, needle] : std::vector<std::pair<std::string, std::string>>{
           {"noise=\"-1\"", "attribute 'noise' of <lidar>: -1 is out of range"},
           {"beams=\"0\"", "attribute 'beams' of <lidar>: 0 is out of range"},
           {"rate_hz=\"5000\"", "attribute 'rate_hz' of <lidar>: 5000 Hz is above the physics rate"},
           {"range_min=\"9\" range_max=\"2\"", "<lidar> 'lidar_1': range_min 9 m is not below range_max 2 m"}}) {
    const std::string lidar = bad_world("lidar.world", "<ground/>\n<sensors><lidar " + attrs + "/></sensors>");
    expect_bad_input(run_cli("--quiet --world " + lidar), "lidar.world:4: " + needle);
  }
}

// A sensor <camera>: an unknown attribute, a link the rover lacks, a rate above the physics rate, an image of
// size 0 or above the 4096 px limit, near not below far, a field of view outside (0, 180) deg, a negative
// noise: one line at the camera's FILE:LINE, exit 2.
TEST(RoverSimCli, BadCamerasExit2WithFileAndLine) {
  for (const auto& [attrs, needle] : std::vector<std::pair<std::string, std::string>>{
           {"eye=\"0 0 1\"", "unknown attribute 'eye' of <camera>"},
           {"link=\"mast\"", "attribute 'link' of <camera>: the rover has no link 'mast'"},
           {"rate_hz=\"5000\"", "attribute 'rate_hz' of <camera>: 5000 Hz is above the physics rate"},
           {"width=\"0\"", "attribute 'width' of <camera>: 0 is out of range"},
           {"height=\"5000\"", "attribute 'height' of <camera>: 5000 is out of range"},
           {"near=\"3\" far=\"1\"", "<camera> 'camera_1': near 3 m is not below far 1 m"},
           {"fov_deg=\"200\"", "<camera> 'camera_1': fov_deg 200 is not inside (0, 180) deg"},
           {"depth_noise=\"-1\"", "attribute 'depth_noise' of <camera>: -1 is out of range"}}) {
    const std::string camera = bad_world("camera.world", "<ground/>\n<sensors><camera " + attrs + "/></sensors>");
    expect_bad_input(run_cli("--quiet --world " + camera), "camera.world:4: " + needle);
  }
}

// The first bytes of a file (a PNG's signature and IHDR: width, height, bit depth, colour type at 16..25).
std::string head_of(const std::string& path) {
  return read_file(path).substr(0, 26);
}

// --sensors-out: per camera DIR/NAME/NNNNNN.png (8-bit RGB) and NNNNNN_depth.png (16-bit grey), floor(T rate) + 1
// of them after T s, numbered from 000000, nothing left half-written.
TEST(RoverSimCli, SensorsOutWritesCameraImagesAtTheirRate) {
  const std::string world =
      temp_file("cams.world", "<world duration=\"1\">\n<rover urdf=\"" + source_path("urdf/rover.urdf") +
                                  "\"/>\n<ground/>\n<mission><wait duration=\"5\"/></mission>\n<sensors>\n"
                                  "<camera name=\"a\" rate_hz=\"10\" width=\"40\" height=\"30\"/>\n"
                                  "<camera name=\"b\" rate_hz=\"4\" width=\"24\" height=\"16\" "
                                  "depth=\"false\"/>\n</sensors>\n</world>\n");
  const std::filesystem::path dir = std::filesystem::path(temp_file("cams_out_probe", "")).parent_path() / "cams_out";
  std::filesystem::remove_all(dir);
  const Result r =
      run_cli("--quiet --world " + world + " --duration 0.75 --summary /dev/null --sensors-out " + dir.string());
  if (r.status == 2 && r.err.find("the renderer cannot draw it") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const auto count = [](const std::filesystem::path& d) {
    return std::distance(std::filesystem::directory_iterator(d), std::filesystem::directory_iterator());
  };
  EXPECT_EQ(count(dir / "a"), 2 * 8);  // floor(7.5) + 1 images, RGB and depth
  EXPECT_EQ(count(dir / "b"), 4);      // floor(3) + 1, RGB only
  const std::string rgb = head_of((dir / "a" / "000007.png").string());
  const std::string depth = head_of((dir / "a" / "000007_depth.png").string());
  ASSERT_EQ(rgb.size(), 26u);
  ASSERT_EQ(depth.size(), 26u);
  EXPECT_EQ(rgb.substr(1, 3), "PNG");
  EXPECT_EQ(static_cast<unsigned char>(rgb[19]), 40);  // width (big-endian, low byte)
  EXPECT_EQ(static_cast<unsigned char>(rgb[23]), 30);  // height
  EXPECT_EQ(rgb[24], 8);                               // bit depth
  EXPECT_EQ(rgb[25], 2);                               // RGB
  EXPECT_EQ(depth[24], 16);
  EXPECT_EQ(depth[25], 0);  // grey
  EXPECT_TRUE(std::filesystem::exists(dir / "b" / "000003.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b" / "000000_depth.png"));
}

TEST(RoverSimCli, BadOptionsExit2NamingTheOption) {
  const std::string flat = " --world " + source_path("worlds/flat.world");
  expect_bad_input(run_cli(flat + " --duration soon"), "option --duration");
  expect_bad_input(run_cli(flat + " --dt 0"), "option --dt");
  expect_bad_input(run_cli(flat + " --set nothing=1"), "option --set");
  expect_bad_input(run_cli(flat + " --set speed=fast"), "option --set");
  expect_bad_input(run_cli(flat + " --camera drone"), "option --camera");
  // a world with its own cameras: an unknown name lists the built-in ones and the world's
  const std::string cams =
      temp_file("cams.world", "<world>\n<ground/>\n<rover urdf=\"" + source_path("urdf/rover.urdf") +
                                  "\"/>\n<camera name=\"overview\" eye=\"-3 -3 2\" "
                                  "target=\"0 0 0.3\"/>\n</world>");
  const Result drone = run_cli("--quiet --duration 0.01 --world " + cams + " --camera drone");
  expect_bad_input(drone, "option --camera: 'drone' is not one of chase, side, top, overview");
  EXPECT_EQ(
      run_cli("--quiet --duration 0.01 --world " + cams + " --camera overview --summary " + temp_file("cams.json", ""))
          .status,
      0);
  const std::string plain = temp_file("plain.txt", "a file, not a folder");
  expect_bad_input(run_cli(flat + " --summary " + plain + "/s.json"), "option --summary");
  expect_bad_input(run_cli(flat + " --telemetry " + plain + "/t.csv"), "option --telemetry");
  expect_bad_input(run_cli(flat + " --sensors-out " + plain + "/scans"), "option --sensors-out");
  expect_bad_input(run_cli(flat + " --sensors-out="), "option --sensors-out");
  expect_bad_input(run_cli("--world no_such_world.world"), "option --world");
  expect_bad_input(run_cli("--duration 1"), "option --world");
  expect_bad_input(run_cli(flat + " --bogus"), "--bogus");
}

TEST(RoverSimCli, RunWritesSummaryAndTelemetry) {
  const std::string summary = temp_file("s.json", ""), telemetry = temp_file("t.csv", "");
  const Result r = run_cli("--quiet --world " + source_path("worlds/flat.world") + " --duration 2 --summary " +
                           summary + " --telemetry " + telemetry + " --set speed=0.2");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = read_file(summary);
  for (const char* key :
       {"\"world\"", "\"seed\"", "\"dt\"", "\"steps\"", "\"sim_time_s\"", "\"wall_time_s\"", "\"real_time_factor\"",
        "\"outcome\"", "\"distance_m\"", "\"max_roll_deg\"", "\"max_pitch_deg\"", "\"min_stability_margin\"",
        "\"final_pose\"", "\"goals\"", "\"frames_written\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(json.find("\"outcome\": \"timeout\""), std::string::npos) << json;  // 2 s is not enough for the mission
  EXPECT_NE(json.find("\"steps\": 2000"), std::string::npos) << json;
  const std::string csv = read_file(telemetry);
  EXPECT_EQ(csv.rfind(telemetry_header(5) + "\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 101);  // header + 50 Hz over 2 s including t = 0
}

TEST(RoverSimCli, SameWorldSeedAndOptionsGiveByteIdenticalTelemetry) {
  const std::string a = temp_file("a.csv", ""), b = temp_file("b.csv", ""), c = temp_file("c.csv", "");
  const std::string common =
      "--quiet --world " + source_path("worlds/rocks.world") + " --duration 6 --summary /dev/null --telemetry ";
  ASSERT_EQ(run_cli(common + a + " --seed 4").status, 0);
  ASSERT_EQ(run_cli(common + b + " --seed 4").status, 0);
  ASSERT_EQ(run_cli(common + c + " --seed 5").status, 0);
  const std::string ta = read_file(a), tb = read_file(b), tc = read_file(c);
  EXPECT_GT(ta.size(), 10000u);
  EXPECT_TRUE(ta == tb) << "the same seed gave different telemetry";
  EXPECT_FALSE(ta == tc) << "another seed placed the same rocks";
}

// ---- --replay: the .glb's JSON read with a few cursor lookups (glTF 2.0, "GLB File Format") ----

std::size_t skip_space(const std::string& j, std::size_t i) {
  while (i < j.size() && std::isspace(static_cast<unsigned char>(j[i]))) ++i;
  return i;
}

// the position just past the JSON value that starts at i
std::size_t skip_value(const std::string& j, std::size_t i) {
  int depth = 0;
  for (; i < j.size(); ++i) {
    const char c = j[i];
    if (c == '"') {
      for (++i; j[i] != '"'; ++i) i += j[i] == '\\';
      if (depth == 0) return i + 1;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (--depth <= 0) return depth < 0 ? i : i + 1;
    } else if (depth == 0 && c == ',') {
      return i;
    }
  }
  return i;
}

// the value of member `key` of the object at i, or npos
std::size_t member(const std::string& j, std::size_t i, const std::string& key) {
  for (i = skip_space(j, i) + 1; (i = skip_space(j, i)) < j.size() && j[i] != '}';) {
    const std::size_t key_end = skip_value(j, i);
    const std::size_t value = skip_space(j, skip_space(j, key_end) + 1);
    if (j.compare(i, key_end - i, "\"" + key + "\"") == 0) return value;
    i = skip_space(j, skip_value(j, value));
    if (j[i] == ',') ++i;
  }
  return std::string::npos;
}

// element k of the array at i, or npos past its end
std::size_t element(const std::string& j, std::size_t i, std::size_t k) {
  i = skip_space(j, skip_space(j, i) + 1);
  for (; k > 0 && j[i] != ']'; --k) {
    i = skip_space(j, skip_value(j, i));
    if (j[i] == ',') i = skip_space(j, i + 1);
  }
  return j[i] == ']' ? std::string::npos : i;
}

// the value at a path of member names and array indices from the document's top
std::size_t at(const std::string& j, std::initializer_list<std::variant<const char*, std::size_t>> path) {
  std::size_t i = 0;
  for (const auto& step : path) {
    if (i == std::string::npos) return i;
    i = std::holds_alternative<std::size_t>(step) ? element(j, i, std::get<std::size_t>(step))
                                                  : member(j, i, std::get<const char*>(step));
  }
  return i;
}

double number_at(const std::string& j, std::size_t i) {
  return i == std::string::npos ? std::nan("") : std::strtod(j.c_str() + i, nullptr);
}

std::uint32_t le32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 4; k-- > 0;) v = (v << 8) | static_cast<unsigned char>(b.at(at + k));
  return v;
}

// the final x y z in a summary JSON ("final_pose": {"x": ..., "y": ..., "z": ...})
Eigen::Vector3d final_position(const std::string& summary) {
  const std::size_t pose = member(summary, 0, "final_pose");
  return Eigen::Vector3d(number_at(summary, member(summary, pose, "x")), number_at(summary, member(summary, pose, "y")),
                         number_at(summary, member(summary, pose, "z")));
}

// The replay of 1 s of flat.world: a valid container whose animation lasts 1 s and whose base_link ends
// where the summary says the rover ended. 25 fps: every 40th of the 1000 steps, so the last key is at 1 s.
TEST(RoverSimCli, ReplayHoldsTheRunsLastPose) {
  const std::string dir = temp_file("replay_probe", "");
  std::filesystem::remove(dir);
  const std::string glb_path = dir + "/new/folder/run.glb", summary = temp_file("replay.json", "");
  const Result r = run_cli("--quiet --world flat --duration 1 --fps 25 --summary " + summary + " --replay " + glb_path);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string b = read_file(glb_path);
  ASSERT_GT(b.size(), 28u);
  EXPECT_EQ(b.substr(0, 4), "glTF");
  EXPECT_EQ(le32(b, 8), b.size());
  const std::string j = b.substr(20, le32(b, 12)), bin = b.substr(28 + j.size());
  EXPECT_EQ(b.substr(24 + j.size(), 4), std::string("BIN\0", 4));
  std::size_t base = 0;
  while (at(j, {"nodes", base}) != std::string::npos &&
         j.compare(at(j, {"nodes", base, "name"}), 11, "\"base_link\"") != 0)
    ++base;
  ASSERT_NE(at(j, {"nodes", base}), std::string::npos) << "no base_link node";
  std::size_t sampler = std::string::npos;
  for (std::size_t c = 0; at(j, {"animations", 0ul, "channels", c}) != std::string::npos; ++c)
    if (number_at(j, at(j, {"animations", 0ul, "channels", c, "target", "node"})) == static_cast<double>(base) &&
        j.compare(at(j, {"animations", 0ul, "channels", c, "target", "path"}), 13, "\"translation\"") == 0)
      sampler = static_cast<std::size_t>(number_at(j, at(j, {"animations", 0ul, "channels", c, "sampler"})));
  ASSERT_NE(sampler, std::string::npos) << "no translation channel on base_link";
  const auto input = static_cast<std::size_t>(number_at(j, at(j, {"animations", 0ul, "samplers", sampler, "input"})));
  const auto output = static_cast<std::size_t>(number_at(j, at(j, {"animations", 0ul, "samplers", sampler, "output"})));
  EXPECT_FLOAT_EQ(static_cast<float>(number_at(j, at(j, {"accessors", input, "max", 0ul}))), 1.0f);
  EXPECT_EQ(number_at(j, at(j, {"accessors", input, "count"})), 26.0);  // t = 0, 0.04, ..., 1
  const auto count = static_cast<std::size_t>(number_at(j, at(j, {"accessors", output, "count"})));
  const auto view = static_cast<std::size_t>(number_at(j, at(j, {"accessors", output, "bufferView"})));
  const std::size_t accessor_offset = at(j, {"accessors", output, "byteOffset"});
  const std::size_t offset =
      static_cast<std::size_t>(number_at(j, at(j, {"bufferViews", view, "byteOffset"}))) +
      (accessor_offset == std::string::npos ? 0 : static_cast<std::size_t>(number_at(j, accessor_offset)));
  const Eigen::Vector3d expected = final_position(read_file(summary));
  for (int c = 0; c < 3; ++c) {
    const std::uint32_t bits = le32(bin, offset + 12 * (count - 1) + 4 * static_cast<std::size_t>(c));
    float v;
    std::memcpy(&v, &bits, 4);
    EXPECT_NEAR(v, expected[c], 1e-3) << "axis " << c;
  }
  EXPECT_GT(expected.x(), 0.05);  // the rover drove: the last key is not the first
}

TEST(RoverSimCli, ReplayWithFramesAndReplayErrors) {
  const std::string frames = temp_file("replay_frames", ""), summary = temp_file("replay_frames.json", "");
  std::filesystem::remove(frames);
  const std::string glb = temp_file("replay_frames.glb", "");
  std::filesystem::remove(glb);
  const Result r = run_cli("--quiet --world flat --duration 0.5 --fps 10 --width 32 --height 32 --frames " + frames +
                           " --replay " + glb + " --summary " + summary);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string json = read_file(summary);
  const double written = number_at(json, member(json, 0, "frames_written"));
  long pngs = 0;
  for (const auto& e : std::filesystem::directory_iterator(frames)) pngs += e.path().extension() == ".png";
  EXPECT_EQ(written, static_cast<double>(pngs));  // the rendered frames only
  const std::string b = read_file(glb);
  ASSERT_GT(b.size(), 20u);
  EXPECT_EQ(b.substr(0, 4), "glTF");
  const std::string j = b.substr(20, le32(b, 12));  // the JSON chunk
  const auto input = static_cast<std::size_t>(number_at(j, at(j, {"animations", 0ul, "samplers", 0ul, "input"})));
  EXPECT_EQ(number_at(j, at(j, {"accessors", input, "count"})), 6.0);  // t = 0, 0.1, ..., 0.5
  if (written > 0) {
    EXPECT_EQ(written, 6.0);
  }

  const std::string flat = "--quiet --world flat --duration 0.1 --summary /dev/null --replay ";
  const std::string plain = temp_file("replay_plain.txt", "a file, not a folder");
  expect_bad_input(run_cli(flat + plain + "/run.glb"), "option --replay");
  expect_bad_input(run_cli(flat + std::filesystem::temp_directory_path().string()), "option --replay");
  const Result full = run_cli(flat + "/dev/full");  // every write fails: exit 1 naming the option
  EXPECT_EQ(full.status, 1) << full.err;
  EXPECT_NE(full.err.find("cannot write an output"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("--replay"), std::string::npos) << full.err;
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// SIGINT, SIGTERM and SIGHUP end the run cleanly: exit 128 + the signal, the summary says interrupted,
// the telemetry is whole rows, no temporary file is left.
TEST(RoverSimCli, StopSignalsEndTheRunCleanly) {
  for (const auto& [name, number] : {std::pair<const char*, int>{"INT", 2}, {"TERM", 15}, {"HUP", 1}}) {
    const std::string summary = temp_file(std::string("int_") + name + ".json", "");
    const std::string telemetry = temp_file(std::string("int_") + name + ".csv", "");
    const std::string cmd = "sh -c '" + std::string(ROVER_SIM_EXE) + " --quiet --world " +
                            source_path("worlds/terrain.world") + " --duration 100000 --summary " + summary +
                            " --telemetry " + telemetry + " & pid=$!; sleep 1; kill -" + name +
                            " $pid; wait $pid; exit $?'";
    const int st = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(st)) << name;
    EXPECT_EQ(WEXITSTATUS(st), 128 + number) << name;
    const std::string json = read_file(summary);
    EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << name << json;
    const std::string csv = read_file(telemetry);
    ASSERT_FALSE(csv.empty()) << name;
    EXPECT_EQ(csv.back(), '\n') << name;
    EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 5) << name;
    EXPECT_FALSE(std::filesystem::exists(summary + ".part")) << name;
    EXPECT_FALSE(std::filesystem::exists(telemetry + ".part")) << name;
  }
}

// A run killed outright leaves the previous summary at its path untouched (it writes FILE.part).
TEST(RoverSimCli, KilledRunKeepsThePreviousOutputs) {
  const std::string previous = "{\"a previous run\": true}\n";
  const std::string summary = temp_file("kill9.json", previous), telemetry = temp_file("kill9.csv", "old,rows\n");
  const std::string cmd = "sh -c '" + std::string(ROVER_SIM_EXE) + " --quiet --world " +
                          source_path("worlds/terrain.world") + " --duration 100000 --summary " + summary +
                          " --telemetry " + telemetry + " & pid=$!; sleep 1; kill -KILL $pid; wait $pid'";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 128 + 9);
  EXPECT_EQ(read_file(summary), previous);
  EXPECT_EQ(read_file(telemetry), "old,rows\n");
}

// A simulation that blows up (here: a body faster than the world's limit, falling from 0.5 m) ends as diverged with
// exit status 1, and its outputs are written.
TEST(RoverSimCli, DivergenceExits1WithASummary) {
  const std::string world =
      temp_file("boom.world", "<world duration=\"5\"><outcome max_linear_speed=\"0.1\"/><rover urdf=\"" +
                                  source_path("urdf/rover.urdf") +
                                  "\" clearance=\"0.5\"/><ground/><mission><wait duration=\"2\"/></mission></world>");
  const std::string summary = temp_file("boom.json", "");
  const Result r = run_cli("--quiet --world " + world + " --summary " + summary);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(read_file(summary).find("\"outcome\": \"diverged\""), std::string::npos) << read_file(summary);
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::path(temp_file("x", "")).parent_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// README's simulator command, as written, from a folder without out/: the folders are created.
TEST(RoverSimCli, ReadmeCommandCreatesTheOutputFolders) {
  const std::string dir = fresh_dir("readme_run");
  const Result r = run_cli("--quiet --world " + source_path("worlds/flat.world") +
                           " --duration 0.5 --summary out/summary.json --telemetry out/telemetry.csv; cd " + dir +
                           " && " + ROVER_SIM_EXE + " --quiet --world " + source_path("worlds/flat.world") +
                           " --duration 0.5 --summary out/summary.json --telemetry out/telemetry.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_file(dir + "/out/summary.json").find("\"outcome\""), std::string::npos);
  EXPECT_EQ(read_file(dir + "/out/telemetry.csv").rfind(telemetry_header(5), 0), 0u);
  EXPECT_FALSE(fs::exists(dir + "/out/summary.json.part"));
  fs::remove_all("out");  // the first command ran in the test's working folder
}

// A write that fails (a full disk) exits 1 naming the output, for the files and for stdout.
TEST(RoverSimCli, WriteErrorsExit1NamingTheOutput) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string flat = "--quiet --world " + source_path("worlds/flat.world") + " --duration 0.5";
  const Result summary = run_cli(flat + " --summary /dev/full");
  EXPECT_EQ(summary.status, 1) << summary.err;
  EXPECT_NE(summary.err.find("/dev/full"), std::string::npos) << summary.err;
  EXPECT_NE(summary.err.find("--summary"), std::string::npos) << summary.err;
  const Result telemetry = run_cli(flat + " --summary /dev/null --telemetry /dev/full");
  EXPECT_EQ(telemetry.status, 1) << telemetry.err;
  EXPECT_NE(telemetry.err.find("--telemetry"), std::string::npos) << telemetry.err;
  const Result out = run_cli(flat + " >/dev/full");
  EXPECT_EQ(out.status, 1) << out.err;
  EXPECT_NE(out.err.find("stdout"), std::string::npos) << out.err;
  EXPECT_TRUE(fs::exists("/dev/full") && !fs::is_regular_file("/dev/full"));  // written in place, not replaced
}

// --frames and --video folders are checked before the run: bad ones are bad input.
TEST(RoverSimCli, BadFramesFolderIsBadInputBeforeTheRun) {
  const std::string flat = "--quiet --world " + source_path("worlds/flat.world") + " --duration 0.5";
  const std::string plain = temp_file("plain_frames.txt", "a file");
  expect_bad_input(run_cli(flat + " --frames " + plain + "/frames"), "option --frames");
  expect_bad_input(run_cli(flat + " --frames /proc/mobmanip_frames"), "option --frames");
  expect_bad_input(run_cli(flat + " --video " + plain + "/v.mp4"), "option --video");
}

// A teleop task with no input device says so and exits 2; device="none" skips the task.
TEST(RoverSimCli, TeleopWithoutAnInputDeviceIsBadInput) {
  const Result r = run_cli("--quiet --world " + source_path("worlds/teleop.world") + " --duration 2 </dev/null");
  expect_bad_input(r, "teleop.world:13: <teleop> 'operator' needs an input device");
  const std::string none = temp_file("teleop_none.world", "<world>\n<rover urdf=\"" + source_path("urdf/rover.urdf") +
                                                              "\"/>\n<ground/>\n<mission><teleop name=\"op\" "
                                                              "device=\"none\"/></mission>\n</world>\n");
  const Result skipped = run_cli("--quiet --world " + none + " --duration 2 </dev/null");
  ASSERT_EQ(skipped.status, 0) << skipped.err;
  EXPECT_NE(skipped.out.find("{\"name\": \"op\", \"reached\": false"), std::string::npos) << skipped.out;
}

// --set help lists every key with its type, unit, default and range; --json is the same schema.
TEST(RoverSimCli, SetHelpShowsUnitsDefaultsAndRanges) {
  const Result text = run_cli("--set help");
  ASSERT_EQ(text.status, 0);
  const Result json = run_cli("--set help --json");
  ASSERT_EQ(json.status, 0);
  ASSERT_EQ(json.out.rfind("{\"parameters\": [", 0), 0u) << json.out;
  for (const ParameterInfo& p : world_parameters()) {
    const auto at = text.out.find("\n  " + p.key + " ");
    ASSERT_NE(at, std::string::npos) << p.key;
    const std::string line = text.out.substr(at + 1, text.out.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(to_string(p.type)), std::string::npos) << line;
    if (!p.unit.empty()) {
      EXPECT_NE(line.find(" " + p.unit + " "), std::string::npos) << line;
    }
    EXPECT_NE(line.find("["), std::string::npos) << line;
    EXPECT_NE(json.out.find("{\"key\": \"" + p.key + "\", \"type\": \"" + to_string(p.type) + "\""), std::string::npos)
        << p.key;
  }
  // a few rows against the documented values
  EXPECT_NE(text.out.find("physics.dt             number   s        0.001        [1e-05, 0.002]"), std::string::npos)
      << text.out;
  EXPECT_NE(json.out.find("\"key\": \"arm.q\", \"type\": \"list\", \"unit\": \"rad\""), std::string::npos);
  EXPECT_NE(json.out.find("\"key\": \"wheel_radius\", \"type\": \"number\", \"unit\": \"m\", \"default\": null"),
            std::string::npos);
  // where each value lives in a world file: <physics dt>; a key with no single attribute says ""
  EXPECT_NE(
      json.out.find("\"applies_to\": \"\", \"element\": \"physics\", \"attribute\": \"dt\", \"help\": \"physics step"),
      std::string::npos)
      << json.out;
  EXPECT_NE(json.out.find("\"count\": 5, \"applies_to\": \"\", \"element\": \"\", \"attribute\": \"\""),
            std::string::npos)
      << json.out;
}

// A world outside worlds/ names the rover as package://mobmanip/urdf/rover.urdf.
TEST(RoverSimCli, PackageUriNamesTheRoverFromAnyFolder) {
  const std::string dir = fresh_dir("pkg_world");
  const std::string world = dir + "/mine.world";
  std::ofstream(world) << "<world>\n<rover urdf=\"package://mobmanip/urdf/rover.urdf\"/>\n<ground/>\n</world>\n";
  const Result r = run_cli("--quiet --duration 0.2 --world " + world);
  EXPECT_EQ(r.status, 0) << r.err;
  // an installed tree: <prefix>/bin/rover_sim finds <prefix>/share/mobmanip first (here it holds the URDF
  // without its meshes, so the error names the installed copy)
  const std::string prefix = fresh_dir("pkg_prefix");
  fs::create_directories(prefix + "/bin");
  fs::create_directories(prefix + "/share/mobmanip/urdf");
  fs::copy_file(ROVER_SIM_EXE, prefix + "/bin/rover_sim");
  fs::copy_file(source_path("urdf/rover.urdf"), prefix + "/share/mobmanip/urdf/rover.urdf");
  const Result installed = run_cli("--quiet --duration 0.2 --world " + world + "; " + prefix +
                                   "/bin/rover_sim --quiet --duration 0.2 --world " + world);
  EXPECT_EQ(installed.status, 2) << installed.err;
  EXPECT_NE(installed.err.find(prefix + "/share/mobmanip/"), std::string::npos) << installed.err;
  expect_bad_input(run_cli("--quiet --world " + bad_world("pkg_bad.world",
                                                          "<ground/>\n<heightfield png=\"package://"
                                                          "mobmanip/no/such.png\"/>")),
                   "pkg_bad.world:4: file not found: 'package://mobmanip/no/such.png' (looked in ");
}

// --rover PATH|PRESET and <rover preset>: the same rover as its URDF (byte-identical telemetry), and one-line
// errors for an unknown preset, a missing file, both or neither attribute, an arm task on a rover without an arm.
TEST(RoverSimCli, RoverOptionAndPresetNameTheRover) {
  const std::string dir = fresh_dir("rover_option");
  const std::string flat = source_path("worlds/flat.world");
  const std::string common = " --quiet --duration 0.5 --world " + flat + " --telemetry ";
  ASSERT_EQ(run_cli(common + dir + "/a.csv").status, 0);
  ASSERT_EQ(run_cli(common + dir + "/b.csv --rover paper").status, 0);
  ASSERT_EQ(run_cli(common + dir + "/c.csv --rover " + source_path("urdf/rover.urdf")).status, 0);
  EXPECT_TRUE(read_file(dir + "/a.csv") == read_file(dir + "/b.csv"));
  EXPECT_TRUE(read_file(dir + "/a.csv") == read_file(dir + "/c.csv"));
  const std::string preset_world = dir + "/preset.world";
  std::ofstream(preset_world) << "<world>\n<rover preset=\"paper\"/>\n<ground/>\n</world>\n";
  EXPECT_EQ(run_cli("--quiet --duration 0.2 --world " + preset_world + " --summary " + dir + "/paper.json").status, 0);
  // the summary says which rover ran and whether its arm has the paper arm's closed form
  EXPECT_NE(read_file(dir + "/paper.json")
                .find("\"rover\": {\"urdf\": \"" + source_path("urdf/rover.urdf") +
                      "\", \"arm_joints\": 5, \"arm_closed_form\": true}"),
            std::string::npos)
      << read_file(dir + "/paper.json");
  ASSERT_EQ(run_cli(common + dir + "/e.csv --rover osr --summary " + dir + "/osr.json").status, 0);
  EXPECT_NE(read_file(dir + "/osr.json").find("\"arm_joints\": 0, \"arm_closed_form\": false}"), std::string::npos)
      << read_file(dir + "/osr.json");

  expect_bad_input(run_cli(common + dir + "/d.csv --rover nosuchrover"),
                   "option --rover: unknown rover preset 'nosuchrover' (presets: ");
  EXPECT_NE(run_cli(common + dir + "/d.csv --rover nosuchrover").err.find("paper"), std::string::npos);
  expect_bad_input(run_cli(common + dir + "/d.csv --rover " + dir + "/none.urdf"), "option --rover: no such file");
  expect_bad_input(run_cli("--quiet --world " + flat + " --rover ''"), "option --rover: needs");
  const std::string both = temp_file("rover_both.world", "<world>\n<rover urdf=\"" + source_path("urdf/rover.urdf") +
                                                             "\" preset=\"paper\"/>\n<ground/>\n</world>\n");
  expect_bad_input(run_cli("--quiet --world " + both), "rover_both.world:2: <rover> needs either urdf");
  const std::string neither = temp_file("rover_neither.world", "<world>\n<rover/>\n<ground/>\n</world>\n");
  expect_bad_input(run_cli("--quiet --world " + neither), "rover_neither.world:2: <rover> needs either urdf");
  const std::string unknown =
      temp_file("rover_unknown.world", "<world>\n<ground/>\n<rover preset=\"tank\"/>\n</world>\n");
  expect_bad_input(run_cli("--quiet --world " + unknown), "rover_unknown.world:3: preset: unknown rover preset 'tank'");
}

// Bad input found by probing: one line each, integers printed as integers, no parser internals, sizes
// and positions within the documented limits, duplicate names, --set keys the world cannot take.
TEST(RoverSimCli, ProbedBadInputsExit2WithOneLine) {
  const std::string urdf = source_path("urdf/rover.urdf");
  expect_bad_input(run_cli("--quiet --world " + temp_file("nl.world", "<world>\n<rover urdf=\"x\ny\"/></world>")),
                   "nl.world:2: file not found: 'x\\ny'");
  expect_bad_input(run_cli("--quiet --world " + temp_file("seed.world", "<world seed=\"2147483648\"><rover urdf=\"" +
                                                                            urdf + "\"/><ground/></world>")),
                   "2147483648 is out of range [0, 2147483647]");
  const Result xml = run_cli("--quiet --world " + temp_file("mis.world", "<world>\n<ground>\n</world>\n"));
  expect_bad_input(xml, "mis.world:2: malformed XML: an element is closed by the wrong end tag");
  EXPECT_EQ(xml.err.find("XML_"), std::string::npos) << xml.err;
  EXPECT_EQ(xml.err.find("ErrorID"), std::string::npos) << xml.err;
  expect_bad_input(run_cli("--quiet --world " + bad_world("hugebox.world", "<ground/>\n<box size=\"1e200 1 1\"/>")),
                   "hugebox.world:4: attribute 'size' of <box>: extents are in [0.001, 10000] m");
  expect_bad_input(run_cli("--quiet --world " + bad_world("far.world", "<ground/>\n<box position=\"2e5 0 0\"/>")),
                   "far.world:4: attribute 'position' of <box>: 200000 is beyond the limit of +-100000");
  expect_bad_input(run_cli("--quiet --world " + bad_world("tinyhf.world", "<heightfield size=\"1e-9 1e-9\"/>")),
                   "tinyhf.world:3: attribute 'size' of <heightfield>: extents are in [0.1, 10000] m");
  expect_bad_input(run_cli("--quiet --world " + bad_world("dyn.world",
                                                          "<ground/>\n<rocks count=\"1001\" "
                                                          "dynamic=\"true\"/>")),
                   "dyn.world:4: attribute 'count' of <rocks>: 1001 is out of range [0, 1000]");
  expect_bad_input(
      run_cli("--quiet --world " + bad_world("dup.world", "<ground/>\n<box name=\"b\"/>\n<box name=\"b\"/>")),
      "dup.world:5: <box> name 'b' is already used on line 4");
  expect_bad_input(
      run_cli("--quiet --world " + bad_world("dupm.world", "<ground/>\n<marker name=\"m\"/>\n<marker name=\"m\"/>")),
      "dupm.world:5: <marker> name 'm' is already used on line 4");
  expect_bad_input(run_cli("--quiet --world " + bad_world("dupt.world",
                                                          "<ground/>\n<mission>\n<wait name=\"w\" "
                                                          "duration=\"1\"/>\n<drive_to name=\"w\" "
                                                          "position=\"1 0\"/>\n</mission>")),
                   "dupt.world:6: <drive_to> name 'w' is already used on line 5");
  expect_bad_input(run_cli("--quiet --world " + source_path("worlds/flat.world") + " --set rocks.count=3"),
                   "option --set: rocks.count: the world has no <rocks>");
  expect_bad_input(run_cli("--quiet --world " + source_path("worlds/flat.world") + " --dt 0.01"),
                   "option --dt: 0.01 is out of range [1e-05, 0.002]");
  expect_bad_input(run_cli("--quiet --world " + source_path("worlds/flat.world") + " --set physics.dt=0.05"),
                   "option --set: physics.dt=0.05 is out of range [1e-05, 0.002]");
}

// Memory follows what is simulated, not the world's extent: two small boxes 100 km apart.
TEST(RoverSimCli, FarApartObstaclesTakeLittleMemory) {
  const std::string world = bad_world("wide.world",
                                      "<ground/>\n<box name=\"a\" position=\"-50000 0 0.1\"/>\n"
                                      "<box name=\"b\" position=\"50000 40000 0.1\"/>\n"
                                      "<rocks count=\"2\" region=\"-90000 -90000 90000 90000\"/>");
  const Result r = run_cli("--quiet --duration 0.2 --summary /dev/null --world " + world);
  ASSERT_EQ(r.status, 0) << r.err;
  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, 400 * 1024) << "KB, the largest child so far";  // the rovers of other tests: ~80 MB
}

// A <wait> runs for its whole duration (no 60 s default timeout cuts it short).
TEST(RoverSimCli, LongWaitRunsItsWholeDuration) {
  const std::string world =
      bad_world("wait.world", "<ground/>\n<mission><wait name=\"long\" duration=\"75\"/></mission>");
  const Result r = run_cli("--quiet --duration 100 --world " + world);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("{\"name\": \"long\", \"reached\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"outcome\": \"completed\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"sim_time_s\": 75.0"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// The largest worlds the limits allow run to their end: a dynamic rock field of kMaxDynamicRocks rocks
// and kMaxMarkers markers (one shared sphere mesh per radius).
TEST(RoverSimCli, TheLargestAllowedFieldsRun) {
  const std::string rocks =
      bad_world("maxdyn.world", "<ground/>\n<rocks count=\"" + std::to_string(kMaxDynamicRocks) +
                                    "\" dynamic=\"true\" region=\"-20 -20 20 20\"/>\n<mission><wait "
                                    "duration=\"1\"/></mission>");
  const Result r = run_cli("--quiet --duration 0.3 --world " + rocks);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"steps\": 300"), std::string::npos) << r.out;
  std::string markers = "<ground/>\n";
  for (int i = 0; i < kMaxMarkers; ++i) markers += "<marker position=\"" + std::to_string(i % 100) + " 3 0\"/>\n";
  const Result m = run_cli("--quiet --duration 0.1 --world " + bad_world("maxmarkers.world", markers));
  EXPECT_EQ(m.status, 0) << m.err;
  expect_bad_input(run_cli("--quiet --world " + bad_world("toomany.world", markers + "<marker/>")),
                   "more than 10000 markers");
}

}  // namespace
}  // namespace mobmanip::sim::test
