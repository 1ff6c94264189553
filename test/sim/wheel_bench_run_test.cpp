// A wheel bench world's run (src/sim/wheel_bench_run.cpp, run_simulation()): the bench the world describes
// gives exactly what run_wheel_bench() gives for the same spec set up by hand, one telemetry row per slip and
// the curve in the summary; the duration cuts it short between points, an interrupt keeps the rows written,
// the same world gives bit-identical telemetry, and what needs a rover is refused.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/wheel_bench.hpp"
#include "world_test_util.hpp"

namespace mobmanip::sim::test {
namespace {

// a bench with every number away from its default: a loader that drops one or reads it into another field
// runs another bench than the spec below
const char* const kBench =
    "<world name=\"bench_run\">\n<physics dt=\"0.002\" gravity=\"0 0 -9.5\"/>\n<soil type=\"sandy_loam\"/>\n"
    "<wheel_bench radius=\"0.12\" width=\"0.1\" wheel_mass=\"1.5\" load=\"60\" speed=\"0.06\" settle=\"1\" "
    "measure=\"0.5\" slip_min=\"0.1\" slip_max=\"0.5\" slip_step=\"0.2\"/>\n</world>\n";

WheelBenchSpec by_hand() {
  WheelBenchSpec spec;
  spec.wheel = WheelShape{0.12, 0.1};
  spec.wheel_mass = 1.5;
  spec.load = 60.0;
  spec.speed = 0.06;
  spec.settle = 1.0;
  spec.measure = 0.5;
  spec.gravity = 9.5;
  spec.dt = 0.002;
  EXPECT_TRUE(soil_preset("sandy_loam", spec.soil.params));
  spec.soil.type = "sandy_loam";
  return spec;
}

RunOptions options(const std::string& world, const std::string& name) {
  RunOptions opt;
  opt.world_path = world;
  opt.telemetry_path = temp_file(name + ".csv", "");
  opt.summary_path = temp_file(name + ".json", "");
  return opt;
}

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(WheelBenchRun, TheWorldsBenchIsTheDirectCall) {
  const RunOptions opt = options(temp_file("bench_run.world", kBench), "direct");
  const RunSummary sum = run_simulation(opt);
  const std::vector<double> slips = {0.1, 0.1 + 0.2, 0.5};
  const std::vector<WheelBenchPoint> want = run_wheel_bench(by_hand(), slips);
  EXPECT_EQ(sum.outcome, Outcome::Completed);
  ASSERT_TRUE(sum.wheel_bench);
  ASSERT_EQ(sum.wheel_bench->points.size(), want.size());
  std::string csv = wheel_bench_csv_header() + "\n";
  for (std::size_t i = 0; i < want.size(); ++i) {
    for (const WheelBenchColumn& c : wheel_bench_columns())
      EXPECT_EQ(sum.wheel_bench->points[i].*c.value, want[i].*c.value) << c.name << " at slip " << slips[i];
    csv += wheel_bench_csv_row(want[i]);
  }
  EXPECT_GT(want.back().drawbar_pull, want.front().drawbar_pull);  // the curve rises with slip: not a constant
  EXPECT_EQ(read_whole(opt.telemetry_path), csv);
  EXPECT_EQ(sum.telemetry_rows, 3);
  EXPECT_EQ(sum.steps, 3 * 750);  // (1 s + 0.5 s) / 2 ms per point
  EXPECT_DOUBLE_EQ(sum.sim_time_s, 4.5);
  EXPECT_NEAR(sum.distance_m, 0.06 * 4.5, 1e-6);  // the carriage ran at its speed
  EXPECT_NEAR(sum.final_z, 0.12 - want.back().sinkage, 2e-3);

  const std::string json = read_whole(opt.summary_path);
  for (const char* key :
       {"\"world\": \"bench_run\"", "\"seed\": 1", "\"dt\": 0.002", "\"steps\": 2250", "\"sim_time_s\"",
        "\"wall_time_s\"", "\"real_time_factor\"", "\"outcome\": \"completed\"", "\"interrupted\": false",
        "\"distance_m\"", "\"final_pose\"", "\"goals\": []", "\"frames_written\": 0", "\"telemetry_rows\": 3",
        "\"wheel_bench\": {\"soil\": \"sandy_loam\", \"radius_m\": 0.12, \"width_m\": 0.1, \"wheel_mass_kg\": 1.5, "
        "\"load_n\": 60, \"speed_m_s\": 0.06, \"settle_s\": 1, \"measure_s\": 0.5, \"points_planned\": 3"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  EXPECT_EQ(json.find("\"max_roll_deg\""), std::string::npos);                  // the rover's keys do not apply
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), 1 + 1 + 1 + 3) << json;  // top, final_pose, bench, points
}

TEST(WheelBenchRun, TheDurationCutsTheRunShortBeforeAPoint) {
  RunOptions opt = options(temp_file("bench_run.world", kBench), "short");
  opt.duration = 3.2;  // two points of 1.5 s; the third would end at 4.5 s
  const RunSummary sum = run_simulation(opt);
  EXPECT_EQ(sum.outcome, Outcome::Timeout);
  EXPECT_FALSE(sum.interrupted);
  EXPECT_EQ(sum.wheel_bench->points.size(), 2u);
  EXPECT_EQ(sum.steps, 2 * 750);
  const std::string csv = read_whole(opt.telemetry_path);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2);
  opt.duration = 3.0;  // exactly two points
  EXPECT_EQ(run_simulation(opt).wheel_bench->points.size(), 2u);
}

TEST(WheelBenchRun, TheSameWorldGivesBitIdenticalTelemetry) {
  const std::string world = temp_file("bench_run.world", kBench);
  const RunOptions a = options(world, "same_a"), b = options(world, "same_b");
  run_simulation(a);
  run_simulation(b);
  EXPECT_EQ(read_whole(a.telemetry_path), read_whole(b.telemetry_path));
  RunOptions other = options(world, "same_c");
  other.overrides = {{"bench.load", "61"}};
  run_simulation(other);
  EXPECT_NE(read_whole(other.telemetry_path), read_whole(a.telemetry_path));
}

// An interrupt after the first row (the rows are flushed as they are measured): the run ends between two
// steps as an interruption, and the rows written so far are kept whole.
TEST(WheelBenchRun, AnInterruptedRunKeepsItsRows) {
  RunOptions opt = options(source_path("worlds/wheel_bench.world"), "interrupted");
  opt.overrides = {{"bench.settle", "30"}};  // 16 points of 31 s
  std::atomic<bool> stop{false};
  opt.interrupt = &stop;
  std::thread watcher([&] {
    const std::string part = OutputFile::temporary_path(opt.telemetry_path);
    for (int i = 0; i < 20000 && !stop; ++i) {
      const std::string rows = read_whole(part);
      if (std::count(rows.begin(), rows.end(), '\n') >= 2) stop = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    stop = true;
  });
  const RunSummary sum = run_simulation(opt);
  watcher.join();
  EXPECT_EQ(sum.outcome, Outcome::Timeout);
  EXPECT_TRUE(sum.interrupted);
  const std::size_t rows = sum.wheel_bench->points.size();
  EXPECT_GE(rows, 1u);
  EXPECT_LT(rows, 16u);
  const std::string csv = read_whole(opt.telemetry_path);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(1 + rows));
  EXPECT_NE(read_whole(opt.summary_path).find("\"interrupted\": true"), std::string::npos);
}

TEST(WheelBenchRun, WhatNeedsARoverIsRefused) {
  const std::string world = source_path("worlds/wheel_bench.world");
  RunOptions opt = options(world, "refused");
  opt.rover = "osr";
  EXPECT_THROW(run_simulation(opt), InputError);
  opt.rover.clear();
  opt.sensors_out_dir = temp_file("refused_dir", "");
  EXPECT_THROW(run_simulation(opt), InputError);
  try {
    check_world_options(world, {"--video", "--frames"});
    ADD_FAILURE() << "--video was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("option --video: " + world + " is a wheel bench world: it has no rover", 0),
              0u)
        << e.what();
  }
  check_world_options(world, {});
  check_world_options(source_path("worlds/flat.world"), {"--video"});  // a rover world takes them
}

}  // namespace
}  // namespace mobmanip::sim::test
