#pragma once
// What the kinematics bindings share across their files: array arguments, joint vectors per model, the
// options of an IK call.

#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>

#include <Eigen/Core>
#include <optional>

#include "bindings.hpp"
#include "mobmanip/dh.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/joint_chain.hpp"
#include "mobmanip/paper_arm.hpp"

namespace mobmanip::python {

/// `value` as a float64 numpy array (numpy.asarray), TypeError naming `name` for what is not numbers.
nb::object float_array(nb::handle value, const char* name);
/// A model's joint vector from `q`: its dof values, finite (ValueError naming `name` otherwise).
Eigen::Matrix<double, 5, 1> joint_arg(const PaperArm&, nb::handle q, const char* name);
Eigen::Matrix<double, 5, 1> joint_arg(const DhChain<5>&, nb::handle q, const char* name);
JointChain::JointVector joint_arg(const JointChain& chain, nb::handle q, const char* name);
/// The options of a call: `options` (or the defaults) with the task set (None: options.task).
IkOptions ik_options(const IkOptions* options, const std::optional<IkTask>& task);

}  // namespace mobmanip::python
