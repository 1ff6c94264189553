// Downstream check: FK then IK on the installed library; exits non-zero if the round trip fails.
#include <cstdio>
#include <mobmanip/mobmanip.hpp>

int main() {
  const mobmanip::PaperArm arm;
  mobmanip::PaperArm::JointVector q;
  q << 0.3, 0.4, -0.6, 0.2, 0.1;
  const mobmanip::Frame target = arm.tool_pose(q);
  mobmanip::IkOptions options;
  options.task = mobmanip::IkTask::Position;
  const auto r = mobmanip::solve_ik(arm, target, mobmanip::PaperArm::JointVector::Zero(), options);
  std::printf("ik: %s after %d iterations, error %.3g m\n", mobmanip::to_string(r.status), r.iterations,
              r.position_error);
  return r.ok() && r.position_error < 1e-6 ? 0 : 1;
}
