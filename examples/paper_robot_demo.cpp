// The paper's robot through the library: FK (eqs. 1-6), IK (eqs. 13-14 done right, and closed form),
// the straight-line arm motion (Fig. 12), the 6-wheel model (eqs. 7-10), the ICR (eqs. 11-12) and the
// tip-over stability measure. Exits non-zero if any round trip fails.
#include <cstdio>
#include <cstring>

#include "mobmanip/mobmanip.hpp"

namespace {

bool check(bool ok, const char* what) {
  if (!ok) std::printf("FAILED: %s\n", what);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mobmanip;
  if (argc > 1) {
    const bool help = !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h");
    std::fprintf(help ? stdout : stderr,
                 "%susage: paper_robot_demo\n"
                 "Prints FK, IK (iterative and closed form), a straight line, wheel, ICR and stability results for\n"
                 "the paper's robot (Table 1 arm, Table 2 platform); exits 1 if a round trip fails.\n",
                 help ? "" : "paper_robot_demo: takes no arguments\n");
    return help ? 0 : 2;
  }
  bool ok = true;
  const PaperArm arm;
  const auto& p = arm.parameters();
  std::printf("arm (Table 1, as in urdf/rover.urdf): l1..l5 = %.2f %.2f %.2f %.2f %.2f m\n", p.l1, p.l2, p.l3, p.l4,
              p.l5);

  PaperArm::JointVector q;
  q << 0.4, 0.5, -1.0, 0.3, 0.2;
  const Frame tool = arm.tool_pose(q);
  std::printf("FK   q = [%.2f %.2f %.2f %.2f %.2f] rad -> p = (%.4f, %.4f, %.4f) m, tool axis (%.3f, %.3f, %.3f)\n",
              q[0], q[1], q[2], q[3], q[4], tool.translation.x(), tool.translation.y(), tool.translation.z(),
              tool.rotation(0, 2), tool.rotation(1, 2), tool.rotation(2, 2));

  for (IkTask task : {IkTask::Position, IkTask::PositionAxis, IkTask::Pose}) {
    IkOptions o;
    o.task = task;
    const auto r = solve_ik(arm, tool, PaperArm::JointVector::Zero(), o);
    const char* name = task == IkTask::Position       ? "position (3D)"
                       : task == IkTask::PositionAxis ? "position+axis (5D)"
                                                      : "pose (6D)";
    std::printf("IK   %-18s from q = 0: %s, %d iterations, %d attempts, error %.1e m / %.1e rad\n", name,
                to_string(r.status), r.iterations, r.attempts, r.position_error, r.orientation_error);
    ok &= check(r.ok(), "iterative IK");
  }
  const auto closed = solve_pose(arm, tool);
  std::printf("IK   closed form: %s, %d solutions within limits\n", to_string(closed.status), closed.count);
  for (int i = 0; i < closed.count; ++i) {
    const auto& s = closed.q[static_cast<std::size_t>(i)];
    std::printf("       [%7.4f %7.4f %7.4f %7.4f %7.4f]  shoulder %s, elbow %s\n", s[0], s[1], s[2], s[3], s[4],
                closed.branch[static_cast<std::size_t>(i)].shoulder_back ? "back " : "front",
                closed.branch[static_cast<std::size_t>(i)].elbow_up ? "up" : "down");
  }
  ok &= check(closed.ok(), "closed-form IK");

  PaperArm::JointVector q_line;
  q_line << -0.5, 0.6, -1.2, 0.3, 0.0;  // tool in front of the rover, to the right: moves 0.3 m to the left
  const auto line = plan_cartesian_line(arm, q_line, arm.tool_position(q_line) + Eigen::Vector3d(0, 0.3, 0),
                                        PaperArm::JointVector::Constant(1.0));
  std::printf("Line 0.3 m along +Y (Fig. 12): %s, %.2f s, %zu samples, max deviation %.2e m\n", to_string(line.status),
              line.duration, line.samples.size(), line.max_deviation);
  ok &= check(line.ok(), "straight line");

  const RockerBogieGeometry g;
  const RockerBogieModel wheels(g);
  std::printf(
      "platform (the paper's Table 2, RockerBogieGeometry's defaults): a = %.2f m, c = %.2f m, b = %.2f m, "
      "r = %.2f m\n"
      "         (the simulated rover of urdf/rover.urdf has its own geometry, c = 0.38 m: docs/robot.md)\n",
      g.a, g.c, g.b, g.wheel_radius[0]);
  const Eigen::Vector3d twist(0.3, 0.0, 0.25);
  const auto cmd = wheel_commands_from_twist(wheels, twist);
  std::printf("Wheels twist (vx %.2f m/s, vy %.2f, omega %.2f rad/s): %s\n", twist[0], twist[1], twist[2],
              to_string(cmd.status));
  for (int i = 0; i < kWheelCount; ++i) {
    std::printf("       wheel %d: gamma %7.3f rad, phi_dot %7.3f rad/s\n", i + 1,
                cmd.steering[static_cast<std::size_t>(i)], cmd.rate[static_cast<std::size_t>(i)]);
  }
  const auto odo = twist_from_wheels(wheels, cmd);
  std::printf("       forward model (eq. 10, least squares): (%.4f, %.4f, %.4f), slip rms %.1e m/s\n", odo.twist[0],
              odo.twist[1], odo.twist[2], odo.slip_rms);
  ok &= check((odo.twist - twist).norm() < 1e-9, "wheel round trip");

  const auto icr = solve_icr(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector2d(2.0, 1.0));
  std::printf("ICR  pose (0, 0, 0) -> goal (2, 1): %s, centre (%.3f, %.3f), radius %.3f m, arc %.3f m\n",
              to_string(icr.status), icr.centre.x(), icr.centre.y(), icr.radius, icr.arc_length);
  const auto steer = icr_steering(wheels, icr, 0.3);
  std::printf("       Ackermann: front-left %.3f, front-right %.3f, rear-left %.3f, rear-right %.3f rad\n",
              steer.steering[0], steer.steering[5], steer.steering[2], steer.steering[3]);
  ok &= check(icr.ok() && steer.ok(), "ICR steering");

  std::array<Eigen::Vector3d, kWheelCount> contacts;
  for (int i = 0; i < kWheelCount; ++i) {
    const Eigen::Vector2d w = g.wheel_position(i);
    contacts[static_cast<std::size_t>(i)] = Eigen::Vector3d(w.x(), w.y(), 0.0);
  }
  MassPoint com;
  com.mass = 30.0;
  com.position = Eigen::Vector3d(0.1, 0.0, 0.35);
  const auto st = force_angle_stability(contacts, com);
  std::printf("Stability (force-angle), COM (0.10, 0, 0.35) m: margin %.2f, weakest edge %d\n", st.min_measure,
              st.weakest_edge);
  ok &= check(st.ok() && !st.tipping(), "stability");
  std::printf(ok ? "all checks passed\n" : "some checks FAILED\n");
  return ok ? 0 : 1;
}
