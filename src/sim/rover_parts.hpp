#pragma once
// Internal to the model loader: the semantic parts of a rover read from its links and joints (the roles
// of the wheel, steering, rocker, bogie and arm joints, checked), the arm's DH chain and the rocker-bogie
// geometry (docs/robot.md).

#include <vector>

#include "mobmanip/sim/rover_model.hpp"
#include "urdf_index.hpp"

namespace mobmanip::sim::urdf_detail {

/// \brief Fills `model`'s wheel_joints, steer_joints, rocker_joints, bogie_joints, arm_joints, tool_link,
/// arm, arm_base and geometry from its links and joints.
/// \param[in] zero_pose Every link's frame in the body frame at the zero configuration.
/// \throws InputError through `src`, at the line `index` gives: a missing or mistyped joint, an axis
///         that is not the role's, a rocker differential without its mimic, an arm that is not one
///         serial chain in DH form, a wheel without a centred collision cylinder, a wheel layout that
///         is not Table 2's.
void derive_rover_parts(const Source& src, const XmlIndex& index, const std::vector<Frame>& zero_pose,
                        RoverModel& model);

}  // namespace mobmanip::sim::urdf_detail
