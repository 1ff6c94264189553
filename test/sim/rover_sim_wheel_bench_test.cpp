// rover_sim on a wheel bench world (docs/terramechanics.md, section 3): a progress line per slip point, one
// telemetry row per point, the curve in the summary, byte-identical telemetry for the same world and seed,
// a stop signal that keeps the rows written, and one-line refusals (exit 2) of what needs a rover.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_test_util.hpp"
#include "mobmanip/sim/wheel_bench.hpp"

namespace mobmanip::sim::test {
namespace {

long lines_of(const std::string& text) {
  return static_cast<long>(std::count(text.begin(), text.end(), '\n'));
}

TEST(RoverSimWheelBench, RunsTheBenchWorld) {
  const std::string csv = temp_file("bench_cli.csv", ""), json = temp_file("bench_cli.json", "");
  const Result r = run_cli("--world wheel_bench --telemetry " + csv + " --summary " + json);
  ASSERT_EQ(r.status, 0) << r.err;
  // a progress line per slip point, then the closing line
  std::size_t progress = 0;
  for (std::size_t at = r.err.find("wheel_bench: slip "); at != std::string::npos;
       at = r.err.find("wheel_bench: slip ", at + 1))
    ++progress;
  EXPECT_EQ(progress, 16u) << r.err;
  EXPECT_NE(r.err.find("wheel_bench: slip 0.800 (16/16): drawbar pull "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rover_sim: wheel_bench: completed after 40.00 s simulated, 16 of 16 slip points"),
            std::string::npos)
      << r.err;
  const std::string rows = read_file(csv);
  EXPECT_EQ(rows.rfind(wheel_bench_csv_header() + "\n0.0500,", 0), 0u) << rows;
  EXPECT_EQ(lines_of(rows), 1 + 16);
  const std::string summary = read_file(json);
  EXPECT_NE(summary.find("\"outcome\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"points_planned\": 16"), std::string::npos) << summary;
  EXPECT_NE(summary.find("{\"slip\": 0.8, \"drawbar_pull_n\": "), std::string::npos) << summary;
  // without --summary it goes to stdout; --quiet silences the progress
  const Result quiet = run_cli("--quiet --world wheel_bench --set bench.slip_min=0.8");
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_NE(quiet.out.find("\"points_planned\": 1,"), std::string::npos) << quiet.out;
}

TEST(RoverSimWheelBench, SameWorldAndSeedGiveByteIdenticalTelemetry) {
  const std::string a = temp_file("bench_a.csv", ""), b = temp_file("bench_b.csv", "");
  const std::string common = "--quiet --world wheel_bench --seed 3 --summary /dev/null --telemetry ";
  ASSERT_EQ(run_cli(common + a).status, 0);
  ASSERT_EQ(run_cli(common + b).status, 0);
  EXPECT_EQ(lines_of(read_file(a)), 17);
  EXPECT_TRUE(read_file(a) == read_file(b)) << "the same world and seed gave different telemetry";
}

// SIGINT midway: exit 130, the summary says interrupted, the rows measured so far are whole and kept.
TEST(RoverSimWheelBench, AStopSignalKeepsTheRowsWritten) {
  const std::string csv = temp_file("bench_int.csv", ""), json = temp_file("bench_int.json", "");
  const std::string cmd = "sh -c '" + std::string(ROVER_SIM_EXE) +
                          " --quiet --world wheel_bench --set bench.settle=30 --summary " + json + " --telemetry " +
                          csv + " & pid=$!; sleep 1; kill -INT $pid; wait $pid; exit $?'";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 128 + 2);
  EXPECT_NE(read_file(json).find("\"interrupted\": true"), std::string::npos) << read_file(json);
  const std::string rows = read_file(csv);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back(), '\n');
  EXPECT_GE(lines_of(rows), 2);  // the header and at least one point
  EXPECT_LT(lines_of(rows), 17);
  EXPECT_FALSE(std::filesystem::exists(csv + ".part"));
}

TEST(RoverSimWheelBench, WhatNeedsARoverIsBadInput) {
  const std::string dir = temp_file("bench_frames_probe", "");
  for (const std::string& option :
       {"--frames " + dir, "--video " + dir + ".mp4", "--replay " + dir + ".glb", "--replay-html " + dir + ".html",
        std::string("--view"), std::string("--camera side"), std::string("--rover osr"), "--sensors-out " + dir,
        std::string("--fps 10")}) {
    const Result r = run_cli("--quiet --world wheel_bench " + option);
    expect_bad_input(r, "option " + option.substr(0, option.find(' ')) + ": ");
    EXPECT_NE(r.err.find("is a wheel bench world: it has no rover"), std::string::npos) << r.err;
  }
}

TEST(RoverSimWheelBench, BadBenchWorldsExit2WithFileAndLine) {
  const std::string both =
      temp_file("both.world", "<world>\n<soil type=\"dry_sand\"/>\n<wheel_bench/>\n<rover urdf=\"" +
                                  source_path("urdf/rover.urdf") + "\"/>\n</world>\n");
  expect_bad_input(run_cli("--quiet --world " + both), "both.world:4: <rover> has no place in a wheel bench world");
  const std::string bare = temp_file("bare.world", "<world>\n<physics/>\n<wheel_bench load=\"60\"/>\n</world>\n");
  expect_bad_input(run_cli("--quiet --world " + bare), "bare.world:3: <wheel_bench> needs a <soil> to run on");
  const std::string range =
      temp_file("range.world", "<world>\n<soil type=\"dry_sand\"/>\n<wheel_bench slip_step=\"2\"/>\n</world>\n");
  expect_bad_input(run_cli("--quiet --world " + range),
                   "range.world:3: attribute 'slip_step' of <wheel_bench>: 2 is out of range [0.001, 0.95]");
  expect_bad_input(run_cli("--quiet --world wheel_bench --set bench.load=0"),
                   "option --set: bench.load=0 is out of range [0.1, 100000]");
}

}  // namespace
}  // namespace mobmanip::sim::test
