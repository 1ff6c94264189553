// The steppable simulator of the Python package (simulator.hpp).

#include "simulator.hpp"

#include <nanobind/stl/string.h>

#include <stdexcept>

#include "bindings.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::python {

PythonController::PythonController(nb::object target)
    : target_(std::move(target)), has_update_(nb::hasattr(target_, "update")) {
  if (!has_update_ && !PyCallable_Check(target_.ptr()))
    throw nb::type_error(
        "controller: expected \"mission\", None, a callable f(state) or an object with "
        "update(state, command)");
}

void PythonController::start(const sim::RoverModel& model, const sim::WorldDescription& world) {
  (void)world;
  if (nb::hasattr(target_, "start")) target_.attr("start")(nb::cast(model, nb::rv_policy::reference));
}

void PythonController::update(const sim::RoverState& state, sim::RoverCommand& command) {
  nb::object py_state = nb::cast(state, nb::rv_policy::copy);
  if (has_update_) {
    nb::object py_command = nb::cast(command, nb::rv_policy::copy);
    target_.attr("update")(py_state, py_command);
    command = nb::cast<sim::RoverCommand>(py_command);
  } else {
    nb::object result = target_(py_state);
    if (!result.is_none()) command = nb::cast<sim::RoverCommand>(result);
  }
}

bool PythonController::flag(const char* name) const {
  if (!nb::hasattr(target_, name)) return false;
  return nb::cast<bool>(target_.attr(name)());
}

bool PythonController::finished() const {
  return flag("finished");
}

bool PythonController::driving() const {
  return flag("driving");
}

std::string find_world_or_raise(const std::string& name) {
  try {
    return sim::find_world(name, "world");
  } catch (const sim::InputError& e) {
    PyErr_SetString(PyExc_FileNotFoundError, e.what());
    throw nb::python_error();
  }
}

Simulator::Simulator(SimulatorSpec spec, nb::object controller) : spec_(std::move(spec)) {
  world_path_ = find_world_or_raise(spec_.world);
  if (nb::isinstance<nb::str>(controller)) {
    const std::string name = nb::cast<std::string>(controller);
    if (name != "mission")
      throw nb::value_error(
          ("controller: '" + name + "' is not \"mission\" (or None, or a Python controller)").c_str());
    owned_controller_ = std::make_unique<sim::MissionController>();
    controller_ = owned_controller_.get();
  } else if (!controller.is_none()) {
    python_controller_ = std::make_unique<PythonController>(controller);
    controller_ = python_controller_.get();
  }
  sim::RunOptions options;
  options.world_path = world_path_;
  options.rover = spec_.rover;
  options.overrides = spec_.overrides;
  options.seed = spec_.seed;
  options.dt = spec_.dt;
  options.duration = spec_.duration;
  world_ = sim::load_run_world(options);
  if (world_.wheel_bench.enabled) {
    throw sim::InputError(world_path_ + ":" + std::to_string(world_.wheel_bench.line) +
                          ": a <wheel_bench> world has no rover to step; run it with mobmanip.run()");
  }
  model_ = sim::load_rover_model(world_.rover.urdf);
  build();
}

void Simulator::build() {
  loop_.reset();
  sim_.reset();
  // the world's cameras or the rover's (merged by the Simulation)
  const bool cameras = !world_.sensors.cameras.empty() || !model_.sensors.cameras.empty();
  if (cameras && !cameras_) cameras_ = std::make_unique<render::SensorCameraRenderer>();
  sim_ = std::make_unique<sim::Simulation>(world_, model_, cameras_.get());
  static long built = 0;  // under the GIL: unique over every Simulator of the process
  generation_ = ++built;
  command_ = sim::RoverCommand{};
  command_.arm_q = sim_->state().arm_q;
  command_.arm_qd = sim::ArmVector::Zero(command_.arm_q.size());
  sim_->set_command(command_);
  if (controller_) {
    if (owned_controller_) {  // a mission starts afresh with the world
      owned_controller_ = std::make_unique<sim::MissionController>();
      controller_ = owned_controller_.get();
    }
    controller_->start(sim_->model(), sim_->world());
    loop_ = std::make_unique<sim::ControlLoop>(*sim_, *controller_);
  }
}

void Simulator::reset(long long seed) {
  if (seed >= 0) world_.seed = static_cast<std::uint64_t>(seed);
  build();
}

long Simulator::step(long n) {
  if (n < 0) throw nb::value_error(("n: must be >= 0, not " + std::to_string(n)).c_str());
  long taken = 0;
  for (; taken < n; ++taken) {
    if (loop_) {
      if (controller_->finished()) break;
      loop_->step();
    } else {
      sim_->step();
    }
  }
  return taken;
}

void Simulator::set_command(const sim::RoverCommand& command) {
  if (loop_) throw nb::value_error("set_command: this simulator runs a controller (make it with controller=None)");
  require_finite(Eigen::Map<const Eigen::Matrix<double, kWheelCount, 1>>(command.wheel_rate.data()),
                 "command.wheel_rate");
  require_finite(Eigen::Map<const Eigen::Matrix<double, kWheelCount, 1>>(command.steer.data()), "command.steer");
  require_finite(command.arm_q, "command.arm_q");
  require_finite(command.arm_qd, "command.arm_qd");
  try {
    sim_->set_command(command);
  } catch (const std::invalid_argument& e) {
    throw nb::value_error(e.what());
  }
  command_ = command;
}

}  // namespace mobmanip::python
