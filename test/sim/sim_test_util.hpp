#pragma once
// Helpers shared by the simulator tests: worlds from XML text, a recording controller.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "mobmanip/sim/control_loop.hpp"
#include "mobmanip/sim/controller.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim::test {

inline std::string source_path(const std::string& rel) {
  return std::string(MOBMANIP_SOURCE_DIR) + "/" + rel;
}

/// A world parsed from text as if it lived in worlds/ (so ../urdf/rover.urdf resolves).
inline WorldDescription world_from_text(const std::string& body, const std::string& name = "test.world") {
  const std::string xml = "<world name=\"" + name + "\" duration=\"10\">\n" + body + "\n</world>\n";
  return parse_world(xml, source_path("worlds/" + name));
}

/// The rover line every test world uses.
inline std::string rover_line(const std::string& extra = "") {
  return "<rover urdf=\"../urdf/rover.urdf\" " + extra + "/>";
}

/// Writes text into a fresh temporary file and returns its path.
inline std::string temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("mobmanip_sim_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

/// Runs a controller in the simulation for `seconds` through the run's own control loop (ControlLoop),
/// calling on_step(state) after every step; stops early when the controller finishes.
template <class OnStep>
void run_steps(Simulation& sim, Controller& controller, double seconds, OnStep on_step) {
  ControlLoop loop(sim, controller);
  const long n = std::lround(seconds / sim.dt());
  for (long i = 0; i < n; ++i) {
    loop.step();
    ASSERT_TRUE(sim.finite()) << "diverged at t = " << sim.state().time;
    on_step(sim.state());
    if (controller.finished()) return;
  }
}

/// A controller that plays a fixed command (e.g. from the inverse wheel model).
class FixedCommand : public Controller {
 public:
  RoverCommand command;
  void update(const RoverState&, RoverCommand& out) override { out = command; }
};

}  // namespace mobmanip::sim::test
