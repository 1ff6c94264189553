// The mission's tasks from the world's descriptions, and their time budgets.

#include "task_factory.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "arm_joints_task.hpp"
#include "arm_line_task.hpp"
#include "drive_to_task.hpp"
#include "mobmanip/constants.hpp"
#include "reach_task.hpp"
#include "teleop_task.hpp"
#include "turn_in_place_task.hpp"
#include "wait_task.hpp"

namespace mobmanip::sim::tasks {
namespace {

constexpr double kMaxArmLineLength = 2.0;  // m, longer than any line the arm can follow (twice its reach)

// A <teleop> task's input when the run gives one (the live viewer's keys): that device, together with a
// joystick when the task's device is auto or joystick and one opens; nothing for device="none"
std::unique_ptr<TeleopDevice> given_device_and_joystick(TeleopDevice& given, const std::string& kind) {
  if (kind == "none") return nullptr;
  std::unique_ptr<TeleopDevice> joystick = kind == "keyboard" ? nullptr : TeleopDevice::open("joystick");
  auto borrowed = std::make_unique<BorrowedTeleopDevice>(given);
  if (!joystick) return borrowed;
  std::vector<std::unique_ptr<TeleopDevice>> both;
  both.push_back(std::move(borrowed));
  both.push_back(std::move(joystick));
  return std::make_unique<CombinedTeleopDevice>(std::move(both));
}

}  // namespace

std::unique_ptr<Task> make_task(const MissionTask& t, const WorldDescription& world, TeleopDevice* teleop_device) {
  switch (t.type) {
    case MissionTask::Type::DriveTo: {
      const double cruise = t.speed > 0.0 ? t.speed : world.rover.speed;
      return std::make_unique<DriveToTask>(t.point.head<2>(), cruise, t.tolerance, true);
    }
    case MissionTask::Type::TurnInPlace: return std::make_unique<TurnInPlaceTask>(t.heading, t.tolerance, t.rate);
    case MissionTask::Type::ArmLine: return std::make_unique<ArmLineTask>(t);
    case MissionTask::Type::ArmJoints: return std::make_unique<ArmJointsTask>(t.q);
    case MissionTask::Type::Reach: return std::make_unique<ReachTask>(t.point, t.tolerance, t.speed, world.rover.speed);
    case MissionTask::Type::Wait: return std::make_unique<WaitTask>(t.duration);
    case MissionTask::Type::Teleop:
      if (!teleop_device) return std::make_unique<TeleopTask>(t, world.path);
      return std::make_unique<TeleopTask>(t, world.path, [teleop_device](const std::string& kind) {
        return given_device_and_joystick(*teleop_device, kind);
      });
  }
  return std::make_unique<WaitTask>(0.0);
}

const char* element_name(MissionTask::Type type) {
  switch (type) {
    case MissionTask::Type::DriveTo: return "drive_to";
    case MissionTask::Type::TurnInPlace: return "turn_in_place";
    case MissionTask::Type::ArmLine: return "arm_line";
    case MissionTask::Type::ArmJoints: return "arm_joints";
    case MissionTask::Type::Reach: return "reach";
    case MissionTask::Type::Wait: return "wait";
    case MissionTask::Type::Teleop: return "teleop";
  }
  return "task";
}

bool needs_arm(MissionTask::Type type) {
  return type == MissionTask::Type::ArmLine || type == MissionTask::Type::ArmJoints || type == MissionTask::Type::Reach;
}

double task_timeout(const MissionTask& t, const WorldDescription& world, const RoverState& s) {
  if (t.timeout > 0.0) return t.timeout;
  switch (t.type) {
    case MissionTask::Type::DriveTo: {
      const double v = t.speed > 0.0 ? t.speed : std::max(0.05, world.rover.speed);
      return 3.0 * (t.point.head<2>() - s.body.translation.head<2>()).norm() / v + 20.0;
    }
    case MissionTask::Type::TurnInPlace: return 2.0 * kPi / t.rate + 10.0;
    case MissionTask::Type::Reach: return 120.0;
    // tasks of a given length never time out before it has passed
    case MissionTask::Type::Wait:
    case MissionTask::Type::Teleop: return t.duration + 1.0;
    case MissionTask::Type::ArmJoints: return t.duration + 30.0;
    case MissionTask::Type::ArmLine: return kMaxArmLineLength / t.speed + 60.0;
  }
  return 60.0;
}

}  // namespace mobmanip::sim::tasks
