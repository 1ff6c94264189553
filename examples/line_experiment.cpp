// The paper's Fig. 12 in kinematics: the tool moved along a straight line by plan_cartesian_line(), with
// the joint trajectory and the tool's distance from the line at every sample.
//
// usage: line_experiment [--csv FILE] [--q q1 q2 q3 q4 q5 (rad)] [--delta dx dy dz (m)] [--speed V (m/s)]
// Defaults: q = (-0.5, 0.6, -1.2, 0.3, 0) rad, a 0.3 m move along +y of the arm frame (DH frame 0) at up
// to 0.05 m/s under the arm's joint velocity limits (1.5, 1.5, 1.5, 2, 2 rad/s).
// Prints the start and goal (m, arm frame), the status, duration and max deviation; with --csv writes one
// row per sample: time_s, q1..q5 (rad), qd1..qd5 (rad/s), commanded and actual tool position (m),
// deviation from the segment (m). Exits 1 if the line could not be planned or deviates by 1 mm or more.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "mobmanip/mobmanip.hpp"

namespace {

bool read_numbers(int argc, char** argv, int& i, int n, double* out) {
  if (i + n >= argc) return false;
  for (int k = 0; k < n; ++k) {
    char* end = nullptr;
    out[k] = std::strtod(argv[i + 1 + k], &end);
    if (end == argv[i + 1 + k] || *end != '\0') return false;
  }
  i += n;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mobmanip;
  const PaperArm arm;
  PaperArm::JointVector q_start;
  q_start << -0.5, 0.6, -1.2, 0.3, 0.0;
  Eigen::Vector3d delta(0.0, 0.3, 0.0);
  CartesianLineOptions options;
  options.max_tool_speed = 0.05;
  std::string csv_path;
  const char* usage =
      "usage: line_experiment [--csv FILE] [--q q1 q2 q3 q4 q5] [--delta dx dy dz] [--speed V]\n"
      "Plans the Fig. 12 straight tool line of the paper's arm: from the joints --q (rad, default\n"
      "-0.5 0.6 -1.2 0.3 0) along --delta (m, default 0 0.3 0) at --speed (m/s, default 0.05); prints the\n"
      "deviation from the line and, with --csv, writes the samples (scripts/experiments/arm_line.py plots them).\n";
  for (int i = 1; i < argc; ++i) {
    bool ok = true;
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
      std::fputs(usage, stdout);
      return 0;
    } else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc) {
      csv_path = argv[++i];
    } else if (!std::strcmp(argv[i], "--q")) {
      ok = read_numbers(argc, argv, i, 5, q_start.data());
    } else if (!std::strcmp(argv[i], "--delta")) {
      ok = read_numbers(argc, argv, i, 3, delta.data());
    } else if (!std::strcmp(argv[i], "--speed")) {
      ok = read_numbers(argc, argv, i, 1, &options.max_tool_speed) && options.max_tool_speed > 0.0;
    } else {
      ok = false;
    }
    if (!ok) {
      std::fprintf(stderr, "line_experiment: bad argument '%s' (see --help)\n", argv[i]);
      return 2;
    }
  }

  const Eigen::Vector3d start = arm.tool_position(q_start);
  const Eigen::Vector3d goal = start + delta;
  PaperArm::JointVector vmax;
  const auto& limits = arm.parameters().max_velocity;
  for (int k = 0; k < 5; ++k) vmax[k] = limits[static_cast<std::size_t>(k)];
  const auto line = plan_cartesian_line(arm, q_start, goal, vmax, options);
  std::printf("start %.6f %.6f %.6f\n", start.x(), start.y(), start.z());
  std::printf("goal %.6f %.6f %.6f\n", goal.x(), goal.y(), goal.z());
  std::printf("status %s\nduration_s %.4f\nsamples %zu\nmax_deviation_m %.3e\n", to_string(line.status), line.duration,
              line.samples.size(), line.max_deviation);

  if (!csv_path.empty()) {
    std::FILE* f = std::fopen(csv_path.c_str(), "w");
    if (!f) {
      std::fprintf(stderr, "line_experiment: cannot write %s\n", csv_path.c_str());
      return 2;
    }
    std::fprintf(f,
                 "time_s,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,qd1_rad_s,qd2_rad_s,qd3_rad_s,qd4_rad_s,qd5_rad_s,"
                 "cmd_x_m,cmd_y_m,cmd_z_m,tool_x_m,tool_y_m,tool_z_m,deviation_m\n");
    for (const auto& s : line.samples) {
      std::fprintf(f, "%.4f", s.time);
      for (int k = 0; k < 5; ++k) std::fprintf(f, ",%.9f", s.q[k]);
      for (int k = 0; k < 5; ++k) std::fprintf(f, ",%.9f", s.qd[k]);
      std::fprintf(f, ",%.9f,%.9f,%.9f,%.9f,%.9f,%.9f,%.3e\n", s.commanded.x(), s.commanded.y(), s.commanded.z(),
                   s.actual.x(), s.actual.y(), s.actual.z(), distance_to_segment(s.actual, start, goal));
    }
    std::fclose(f);
  }
  return line.ok() && line.max_deviation < 1e-3 ? 0 : 1;
}
