#pragma once
// What the two line planners' tests share: the start of the paper's Fig. 12 motion.

#include "mobmanip/paper_arm.hpp"

namespace mobmanip::test {

/// The arm's start for the straight-line tests: the tool in front of the arm, the elbow bent (Fig. 12).
inline PaperArm::JointVector line_start_configuration() {
  PaperArm::JointVector q;
  q << -0.5, 0.6, -1.2, 0.3, 0.0;
  return q;
}

}  // namespace mobmanip::test
