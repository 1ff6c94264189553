#pragma once
// The mission's tasks from the world's descriptions (internal).

#include <memory>

#include "mobmanip/sim/teleop.hpp"
#include "mobmanip/sim/world.hpp"
#include "task.hpp"

namespace mobmanip::sim::tasks {

/// The task a <mission> element describes, its defaults resolved from the world (the rover's speed).
/// `teleop_device`: the input of <teleop> tasks instead of a joystick or the terminal (device="none" still
/// skips the task); null = TeleopDevice::open.
std::unique_ptr<Task> make_task(const MissionTask& task, const WorldDescription& world,
                                TeleopDevice* teleop_device = nullptr);

/// The task's element name in a world file's <mission> ("drive_to", ...).
const char* element_name(MissionTask::Type type);

/// True for the tasks that move the arm (arm_line, arm_joints, reach).
bool needs_arm(MissionTask::Type type);

/// \brief s, how long the task may take before it fails: its `timeout`, else three times the expected time
/// (from the pose of `state` for a drive) plus a margin; a task of a given length never before it has passed.
double task_timeout(const MissionTask& task, const WorldDescription& world, const RoverState& state);

}  // namespace mobmanip::sim::tasks
