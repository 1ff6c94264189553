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
  std::string out, err;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// runs rover_sim with `args` (shell words) under `env` (e.g. "env -u DISPLAY"), stdout and stderr captured
Result rover_sim(const std::string& env, const std::string& args) {
  const std::string out_path = ::testing::TempDir() + "rover_sim_view_out.txt";
  const std::string err_path = ::testing::TempDir() + "rover_sim_view_err.txt";
  const std::string command = env + " " + ROVER_SIM_EXE + " " + args + " >" + out_path + " 2>" + err_path;
  Result r;
  const int raw = std::system(command.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out_path);
  r.err = read_file(err_path);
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

TEST(RoverSimView, HelpListsTheViewOptions) {
  const Result r = rover_sim("env -u DISPLAY", "--help");
  EXPECT_EQ(r.status, 0);
  const std::string& help = r.out;
  for (const char* option : {"--view ", "--view-speed X", "--view-paused", "--view-frames N", "--view-scale S",
                             "--view-quality Q", "--screenshots DIR"})
    EXPECT_NE(help.find(option), std::string::npos) << option;
}

TEST(RoverSimView, BadViewOptionsAreExit2) {
  for (const char* bad : {"--view-speed 9", "--view-speed 0.01", "--view-speed x", "--view-frames 0",
                          "--view-scale 0.1", "--view-quality best", "--screenshots ''"}) {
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
  const std::string json = read_file(summary);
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
  const std::string json = read_file(summary);
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
}

}  // namespace
