// The rover_sim command line (DESIGN.md): exit codes, one-line errors naming the option or FILE:LINE,
// and byte-identical telemetry for the same world, seed and options.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

Result run_cli(const std::string& args) {
  const std::string err_file = temp_file("cli_err.txt", "");
  const std::string cmd = std::string(ROVER_SIM_EXE) + " " + args + " 2>" + err_file;
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string bad_world(const std::string& name, const std::string& body) {
  return temp_file(name, "<world>\n<rover urdf=\"" + source_path("urdf/rover.urdf") + "\"/>\n" + body + "\n</world>\n");
}

void expect_bad_input(const Result& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  // one line
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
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
}

TEST(RoverSimCli, BadOptionsExit2NamingTheOption) {
  const std::string flat = " --world " + source_path("worlds/flat.world");
  expect_bad_input(run_cli(flat + " --duration soon"), "option --duration");
  expect_bad_input(run_cli(flat + " --dt 0"), "option --dt");
  expect_bad_input(run_cli(flat + " --set nothing=1"), "option --set");
  expect_bad_input(run_cli(flat + " --set speed=fast"), "option --set");
  expect_bad_input(run_cli(flat + " --camera drone"), "option --camera");
  // a world with its own cameras: an unknown name lists the built-in ones and the world's
  const std::string cams = temp_file("cams.world", "<world>\n<ground/>\n<rover urdf=\"" + source_path("urdf/rover.urdf") +
                                                       "\"/>\n<camera name=\"overview\" eye=\"-3 -3 2\" "
                                                       "target=\"0 0 0.3\"/>\n</world>");
  const Result drone = run_cli("--quiet --duration 0.01 --world " + cams + " --camera drone");
  expect_bad_input(drone, "option --camera: 'drone' is not one of chase, side, top, overview");
  EXPECT_EQ(run_cli("--quiet --duration 0.01 --world " + cams + " --camera overview --summary " +
                    temp_file("cams.json", ""))
                .status,
            0);
  expect_bad_input(run_cli(flat + " --summary /no/such/dir/s.json"), "option --summary");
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
  EXPECT_EQ(csv.rfind(telemetry_header() + "\n", 0), 0u);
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

}  // namespace
}  // namespace mobmanip::sim::test

namespace mobmanip::sim::test {
namespace {

// SIGINT ends the run cleanly: exit 0, the summary says interrupted, the telemetry is complete rows.
TEST(RoverSimCli, SigintEndsTheRunCleanly) {
  const std::string summary = temp_file("int.json", ""), telemetry = temp_file("int.csv", "");
  const std::string cmd = "sh -c '" + std::string(ROVER_SIM_EXE) + " --quiet --world " +
                          source_path("worlds/terrain.world") + " --duration 100000 --summary " + summary +
                          " --telemetry " + telemetry + " & pid=$!; sleep 1; kill -INT $pid; wait $pid'";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0);
  const std::string json = read_file(summary);
  EXPECT_NE(json.find("\"interrupted\": true"), std::string::npos) << json;
  const std::string csv = read_file(telemetry);
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 5);
}

// A simulation that blows up ends as diverged with exit status 1, and its outputs are written.
TEST(RoverSimCli, DivergenceExits1WithASummary) {
  const std::string world =
      temp_file("boom.world", "<world duration=\"5\"><physics gravity=\"0 0 -1e7\"/><rover urdf=\"" +
                                  source_path("urdf/rover.urdf") + "\"/><ground/></world>");
  const std::string summary = temp_file("boom.json", "");
  const Result r = run_cli("--quiet --world " + world + " --summary " + summary);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(read_file(summary).find("\"outcome\": \"diverged\""), std::string::npos) << read_file(summary);
}

}  // namespace
}  // namespace mobmanip::sim::test
