#pragma once
// The simulator as Python steps it: a world and a rover loaded once, a Simulation rebuilt by reset(), and
// the controller (the world's mission, a Python object, or none) called at the control rate by step().

#include <nanobind/nanobind.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mobmanip/render/sensor_camera_renderer.hpp"
#include "mobmanip/sim/control_loop.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"

namespace mobmanip::python {

namespace nb = nanobind;

/// \brief A Controller whose update() calls a Python object: `update(state, command)` (writing into the
/// command) or, for a plain callable, `command = f(state)` (None keeps the command). Optional methods:
/// `start(model)`, `finished()`, `driving()`. Called with the GIL held; a Python exception propagates.
class PythonController : public sim::Controller {
 public:
  explicit PythonController(nb::object target);
  void start(const sim::RoverModel& model, const sim::WorldDescription& world) override;
  void update(const sim::RoverState& state, sim::RoverCommand& command) override;
  bool finished() const override;
  bool driving() const override;

 private:
  bool flag(const char* name) const;
  nb::object target_;
  bool has_update_ = false;
};

/// What a Simulator is built from (the Python constructor's arguments).
struct SimulatorSpec {
  std::string world;  ///< a world file or name, looked up as --world does
  std::string rover;  ///< a URDF or preset; empty: the world's
  long long seed = -1;
  double dt = -1.0, duration = -1.0;
  std::vector<std::pair<std::string, std::string>> overrides;  ///< --set KEY=VALUE, in order
};

class Simulator {
 public:
  /// `controller`: the string "mission" (the world's mission), None (commands by set_command), or a
  /// Python controller (PythonController).
  Simulator(SimulatorSpec spec, nb::object controller);

  /// Rebuilds the world (same file, rover and overrides) with `seed` (< 0: the current one) at t = 0.
  void reset(long long seed);
  /// Advances `n` physics steps, the controller at its rate; stops early when the controller finishes.
  /// \return the steps taken.
  long step(long n);

  const sim::RoverState& state() const { return sim_->state(); }
  const sim::RoverCommand& command() const { return command_; }
  /// Replaces the held command (checked: sizes, finite values).
  void set_command(const sim::RoverCommand& command);
  bool finished() const { return controller_ && controller_->finished(); }

  sim::Simulation& simulation() { return *sim_; }
  const sim::Simulation& simulation() const { return *sim_; }
  const sim::WorldDescription& world() const { return world_; }
  const std::string& world_path() const { return world_path_; }
  long long seed() const { return static_cast<long long>(world_.seed); }
  /// A number no other Simulation of the process has had (reset() makes a new one): a renderer re-uploads
  /// the scene when it changes.
  long generation() const { return generation_; }
  /// The controller's goals so far (empty without a controller).
  std::vector<sim::GoalReport> goals() const {
    return controller_ ? controller_->goals() : std::vector<sim::GoalReport>{};
  }
  /// Whether step() may release the GIL (no Python code runs inside it).
  bool releases_gil() const { return !python_controller_; }

 private:
  void build();

  SimulatorSpec spec_;
  std::string world_path_;
  sim::WorldDescription world_;
  sim::RoverModel model_;
  /// draws the world's <camera> sensors (made for a world that has any; outlives sim_)
  std::unique_ptr<render::SensorCameraRenderer> cameras_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<sim::Controller> owned_controller_;
  std::unique_ptr<PythonController> python_controller_;
  sim::Controller* controller_ = nullptr;
  std::unique_ptr<sim::ControlLoop> loop_;
  sim::RoverCommand command_;
  long generation_ = 0;
};

/// The world path `name` names (as --world), raising FileNotFoundError when there is none.
std::string find_world_or_raise(const std::string& name);

}  // namespace mobmanip::python
