// The <teleop> task: the operator's twist through the inverse wheel model, the tool jogged through the IK.

#include "teleop_task.hpp"

#include <algorithm>
#include <utility>

#include "mobmanip/sim/error.hpp"
#include "motion.hpp"

namespace mobmanip::sim::tasks {

TeleopTask::TeleopTask(const MissionTask& task, std::string world_path, Opener open)
    : task_(task), world_path_(std::move(world_path)), open_(std::move(open)) {}

void TeleopTask::start(TaskContext& ctx) {
  device_ = open_(task_.device);
  if (!device_ && task_.device != "none")  // never a silent "completed" without an operator
    throw InputError(world_path_ + ":" + std::to_string(task_.line) + ": <teleop> '" + task_.name +
                     "' needs an input device (device=\"" + task_.device +
                     "\"): " + teleop_unavailable_reason(task_.device) +
                     "; run rover_sim in a terminal, plug in a joystick, or give device=\"none\" to skip the task");
  input_ = TeleopInput{};
  jog_target_ = to_arm(ctx.model, ctx.state, ctx.state.tool);
}

TaskResult TeleopTask::step(TaskContext& ctx) {
  const RoverState& s = ctx.state;
  RoverCommand& c = ctx.command;
  if (!device_) {  // device="none": the task is skipped, its goal not reached
    stop_wheels(c);
    return TaskResult::failed("no input device (device=\"none\")");
  }
  input_.arm_joints = ctx.model.has_arm() ? static_cast<int>(ctx.arm_q.size()) : 0;
  device_->poll(input_);
  if (input_.quit || time_ >= task_.duration) {
    stop_wheels(c);
    device_.reset();
    return TaskResult::done();
  }
  apply_wheels(wheel_commands_from_twist(ctx.wheels,
                                         Eigen::Vector3d(input_.forward * task_.speed, 0.0, input_.turn * task_.rate)),
               c);
  if (steer_error(s, c) > 0.05) stop_wheels(c);  // let the steering turn first
  if (!ctx.model.has_arm()) {                    // the tool and joint keys do nothing
    input_.tool_step.setZero();
    input_.joint_step = 0.0;
    input_.joint_mode = false;
    input_.joint = 0;
    return TaskResult::running();
  }
  // steps asked for in either mode are all applied (a jog key and m in one poll), the rates in the mode now
  if (!input_.joint_mode || !input_.tool_step.isZero()) jog_tool(ctx);
  if (input_.joint_mode || input_.joint_step != 0.0) turn_joint(ctx);
  hold_arm(ctx.arm_q, c);
  tool_target_ = to_world(ctx.model, s, jog_target_);
  return TaskResult::running();
}

void TeleopTask::jog_tool(TaskContext& ctx) {
  const Eigen::Vector3d rate = input_.joint_mode ? Eigen::Vector3d::Zero() : input_.tool_rate;
  const Eigen::Vector3d next = jog_target_ + input_.tool_step + 0.1 * ctx.control_dt * rate;
  input_.tool_step.setZero();
  Vec5 q;
  if (next != jog_target_ && arm_ik(ctx.model, next, ctx.arm_q, q, false)) {  // out of reach: the tool stays
    jog_target_ = next;
    ctx.arm_q = q;
  }
}

void TeleopTask::turn_joint(TaskContext& ctx) {
  const int n = static_cast<int>(ctx.arm_q.size());
  input_.joint = (input_.joint % n + n) % n;
  const int j = input_.joint;
  const double lower = ctx.model.arm.joint(j).lower, upper = ctx.model.arm.joint(j).upper;
  const double rate = input_.joint_mode ? input_.tool_rate.x() : 0.0;
  const double turned = ctx.arm_q[j] + input_.joint_step + kJointRate * ctx.control_dt * rate;
  input_.joint_step = 0.0;
  ctx.arm_q[j] = std::clamp(turned, lower, upper);
  jog_target_ = ctx.model.arm.tool_pose(ctx.arm_q).translation;  // tool mode goes on from here
}

}  // namespace mobmanip::sim::tasks
