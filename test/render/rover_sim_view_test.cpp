// rover_sim --view: no display is one line and exit 2, bad options are exit 2, and under a virtual X server
// a run shows its frames and ends with the viewer's closing line.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "xvfb.hpp"

namespace {

struct Result {
  int status = -1;
  std::string err;
};

// runs rover_sim with `args` (shell words) under `env` (e.g. "env -u DISPLAY"), stderr captured
Result rover_sim(const std::string& env, const std::string& args) {
  const std::string err_path = ::testing::TempDir() + "rover_sim_view_err.txt";
  const std::string command = env + " " + ROVER_SIM_EXE + " " + args + " >/dev/null 2>" + err_path;
  Result r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(err_path);
  r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

const std::string kWorld = "--world " + std::string(MOBMANIP_SOURCE_DIR) + "/worlds/flat.world";

TEST(RoverSimView, WithoutADisplayOneLineAndExit2) {
  Result r = rover_sim("env -u DISPLAY", kWorld + " --view --duration 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "rover_sim: --view: cannot open a window: DISPLAY is not set\n");
  r = rover_sim("env DISPLAY=:987", kWorld + " --view --duration 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "rover_sim: --view: cannot open a window: cannot open display ':987'\n");
}

TEST(RoverSimView, BadViewOptionsAreExit2) {
  for (const char* bad : {"--view-speed 9", "--view-speed 0.01", "--view-speed x", "--view-frames 0",
                          "--view-scale 0.1", "--screenshots ''"}) {
    const Result r = rover_sim("env -u DISPLAY", kWorld + " --view " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.err.find("rover_sim: option --"), 0u) << bad << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
}

TEST(RoverSimView, ShowsTheRunAndEndsWithItsFrameTimes) {
  mobmanip::test::Xvfb server;
  if (!server.ok()) GTEST_SKIP() << "no virtual X server: " << server.why();
  const std::string summary = ::testing::TempDir() + "rover_sim_view_summary.json";
  const Result r =
      rover_sim("env DISPLAY=" + server.display(),
                kWorld + " --view --view-speed 0 --width 320 --height 240 --duration 1 --summary " + summary);
  EXPECT_EQ(r.status, 0) << r.err;
  // 1 s at 30 frames per second: frames at t = 0 .. 1 s
  EXPECT_NE(r.err.find("rover_sim: --view: 31 frames (0 dropped),"), std::string::npos) << r.err;
  std::ifstream in(summary);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"interrupted\": false"), std::string::npos) << json;
}

TEST(RoverSimView, ViewFramesClosesTheWindowAndEndsTheRun) {
  mobmanip::test::Xvfb server;
  if (!server.ok()) GTEST_SKIP() << "no virtual X server: " << server.why();
  const std::string summary = ::testing::TempDir() + "rover_sim_view_frames.json";
  const Result r = rover_sim("env DISPLAY=" + server.display(),
                             kWorld +
                                 " --view --view-speed 0 --view-frames 4 --width 320 --height 240 --duration 60"
                                 " --summary " +
                                 summary);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("rover_sim: --view: 4 frames (0 dropped),"), std::string::npos) << r.err;
  std::ifstream in(summary);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
}

}  // namespace
