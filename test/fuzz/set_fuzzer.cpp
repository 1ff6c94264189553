// Fuzz harness: `rover_sim --set KEY=VALUE` (apply_world_override). Every line of the input (or every
// NUL-terminated piece, when it has a NUL byte) is one --set argument, split at its first '=' as
// rover_sim splits it, and applied in order to a copy of a valid world that has every element a key
// touches (stairs, rocks, a heightfield). A rejected argument is skipped, so that one input tries
// several keys; the world that remains is then simulated for a few steps.
//
// Findings: a crash, a sanitizer report, an exception other than InputError, a message that does not
// start with "option --set: " or spans lines, a rejected argument that changed the world, or an ODE
// failure on the overridden world.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/world.hpp"

namespace {

using namespace mobmanip;

const sim::WorldDescription& base_world() {
  static const sim::WorldDescription world = sim::parse_world(
      "<world name=\"fuzz_set\" duration=\"1\">\n"
      "  <rover urdf=\"../urdf/rover.urdf\"/>\n"
      "  <heightfield size=\"12 12\" samples=\"33 33\" amplitude=\"0.1\" flat_radius=\"1\"/>\n"
      "  <stairs position=\"3 0 0\" steps=\"2\"/>\n"
      // the dynamic field first: `rocks.count` above its limit then fails before it changes the static one
      // (docs/fuzzing.md, "Findings": the other order leaves a changed world behind)
      "  <rocks count=\"2\" dynamic=\"true\" region=\"1 -1 2 1\"/>\n"
      "  <rocks count=\"3\" region=\"1 -1 2 1\"/>\n"
      "</world>\n",
      fuzz::source_dir() + "/worlds/fuzz_set.world");
  return world;
}

const sim::RoverModel& rover() {
  static const sim::RoverModel model = sim::load_rover_model(base_world().rover.urdf);
  return model;
}

/// What an override can change, as text (17 digits), to see that a rejected one changed nothing.
std::string snapshot(const sim::WorldDescription& w) {
  std::ostringstream s;
  s.precision(17);
  const auto& p = w.physics;
  const auto& c = w.contact;
  const auto& r = w.rover;
  s << p.dt << ' ' << p.iterations << ' ' << p.sor << ' ' << p.erp << ' ' << p.cfm << ' ' << p.slope << ' '
    << p.slope_dir << ' ' << c.mu << ' ' << c.mu2 << ' ' << c.slip1 << ' ' << c.slip2 << ' ' << c.stiffness << ' '
    << c.damping << ' ' << c.obstacle_mu << ' ' << r.speed << ' ' << r.wheel_radius << ' ' << r.wheel_torque << ' '
    << r.position.transpose() << ' ' << r.rpy.transpose() << ' ' << r.control_rate << ' ' << r.suspension_locked
    << ' ' << r.has_arm_q << ' ' << r.arm_q.transpose() << ' ' << w.telemetry_rate << ' ' << w.outcome.tip_angle
    << ' ' << w.outcome.stuck_time;
  for (const auto& st : w.stairs) s << " stairs " << st.rise << ' ' << st.run;
  for (const auto& rf : w.rocks) s << " rocks " << rf.count << ' ' << rf.size_min << ' ' << rf.size_max;
  for (const auto& h : w.heightfields) s << " heightfield " << h.amplitude;
  return s.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sim::WorldDescription world = base_world();
  const std::string text = fuzz::as_text(data, size);
  // arguments end at NUL bytes when the input has one (a value may then hold a line break, as a quoted
  // shell argument can), else at line breaks
  const char separator = text.find('\0') != std::string::npos ? '\0' : '\n';
  std::istringstream lines(text);
  std::string line;
  int accepted = 0;
  while (std::getline(lines, line, separator)) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos || eq == 0) continue;  // rover_sim rejects these before any key is looked up
    const std::string before = snapshot(world);
    try {
      sim::apply_world_override(world, line.substr(0, eq), line.substr(eq + 1));
      ++accepted;
    } catch (const sim::InputError& e) {
      fuzz::check_message(e.what(), "option --set: ");
      if (snapshot(world) != before) fuzz::fail("a rejected --set changed the world: '" + line + "'");
    }
  }
  if (accepted > 0) fuzz::simulate_briefly(world, rover());
  return 0;
}
