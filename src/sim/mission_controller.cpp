// The mission controller: the sequencer of a world's <mission>, one task object at a time (src/sim/tasks/).

#include <memory>
#include <string>
#include <vector>

#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/error.hpp"
#include "tasks/motion.hpp"
#include "tasks/task.hpp"
#include "tasks/task_factory.hpp"

namespace mobmanip::sim {

struct MissionController::Impl {
  RoverModel model;
  WorldDescription world;
  RockerBogieModel wheels{RockerBogieGeometry{}};
  double control_dt = 0.01;

  std::vector<std::unique_ptr<tasks::Task>> mission;  // one object per <mission> task, made at start
  std::size_t current = 0;                            // index of the running task
  double task_time = 0.0;                             // s since the current task became current
  double timeout = 0.0;                               // s, the current task's budget
  bool budgeted = false;                              // the current task's budget is known
  tasks::Vec5 arm_q = tasks::Vec5::Zero();            // rad, the arm's commanded joints, across tasks
  bool arm_initialised = false;
  std::vector<GoalReport> reports;
  RoverState last_state;  // for overlays()
  bool have_state = false;
  TeleopDevice* teleop_device = nullptr;  // the teleop tasks' input, not owned; null = TeleopDevice::open

  bool finished() const { return current >= mission.size(); }
  tasks::Task& task() const { return *mission[current]; }

  // the current task ends: its report, then the next one
  void next(bool reached, double error) {
    reports.push_back(GoalReport{world.mission[current].name, reached, error});
    ++current;
    task_time = 0.0;
    budgeted = false;
  }

  void update(const RoverState& s, RoverCommand& c) {
    if (model.has_arm()) {
      if (!arm_initialised) {
        arm_q = s.arm_q;
        arm_initialised = true;
      }
      tasks::hold_arm(arm_q, c);
    }
    if (finished()) {
      tasks::stop_wheels(c);
      return;
    }
    const MissionTask& t = world.mission[current];
    if (!budgeted) {  // at the task's first step
      timeout = tasks::task_timeout(t, world, s);
      budgeted = true;
    }
    if (task_time > timeout) {
      tasks::stop_wheels(c);
      next(false, task().error(s));
      return;
    }
    tasks::TaskContext ctx{model, wheels, control_dt, s, c, arm_q};
    const tasks::TaskResult r = task().run(ctx);
    if (r.status != tasks::TaskStatus::Running) next(r.status == tasks::TaskStatus::Done, r.error_m);
  }

  // time passes for the current task, one that has just become current included
  void advance() {
    task_time += control_dt;
    if (!finished()) task().advance(control_dt);
  }
};

MissionController::MissionController() : impl_(std::make_unique<Impl>()) {}
MissionController::MissionController(TeleopDevice* teleop_device) : MissionController() {
  impl_->teleop_device = teleop_device;
}
MissionController::~MissionController() = default;

void MissionController::start(const RoverModel& model, const WorldDescription& world) {
  impl_->model = model;
  impl_->world = world;
  impl_->wheels = RockerBogieModel(model.geometry);
  impl_->control_dt = 1.0 / world.rover.control_rate;
  impl_->mission.clear();
  for (const MissionTask& t : world.mission) {
    if (!model.has_arm() && tasks::needs_arm(t.type))
      throw InputError(world.path + ":" + std::to_string(t.line) + ": <" + tasks::element_name(t.type) +
                       "> moves the arm, and the rover (" + model.urdf_path + ") has none");
    impl_->mission.push_back(tasks::make_task(t, world, impl_->teleop_device));
  }
  impl_->reports.reserve(world.mission.size());
}

void MissionController::update(const RoverState& state, RoverCommand& command) {
  impl_->last_state = state;
  impl_->have_state = true;
  impl_->update(state, command);
  impl_->advance();
}

bool MissionController::finished() const {
  return impl_->finished();
}

bool MissionController::real_time() const {
  return !finished() && impl_->task().real_time();
}

bool MissionController::driving() const {
  return !finished() && impl_->task().drives();
}

Eigen::Vector3d MissionController::tool_target() const {
  return finished() ? Eigen::Vector3d::Constant(tasks::kNaN) : impl_->task().tool_target();
}

std::vector<GoalReport> MissionController::goals() const {
  return impl_->reports;
}

void MissionController::overlays(std::vector<std::vector<Eigen::Vector3d>>& lines) const {
  lines.clear();
  if (finished() || !impl_->have_state) return;
  impl_->task().overlays(impl_->model, impl_->last_state, lines);
}

}  // namespace mobmanip::sim
