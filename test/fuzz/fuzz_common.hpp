#pragma once
// Shared by the fuzz harnesses (docs/fuzzing.md): the repository's folders, a scratch folder per
// process, the checks a harness makes (a failed check aborts, which libFuzzer and the replay driver
// report as a crash), and the common last stage: a few ODE steps of whatever a loader accepted.

#include <cstddef>
#include <cstdint>
#include <string>

#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::fuzz {

/// The repository (set at build time).
const std::string& source_dir();

/// The input bytes as a string.
std::string as_text(const std::uint8_t* data, std::size_t size);

/// Writes `text` to `path` (truncating); aborts when it cannot.
void write_file(const std::string& path, const std::string& text);

/// A folder of its own for this process, `<tmp>/mobmanip_fuzz_<name>_<pid>`, made on first use and removed at exit.
const std::string& scratch_dir(const std::string& name);

/// Prints `what` and aborts.
[[noreturn]] void fail(const std::string& what);

/// \brief Checks the message of an InputError: it starts with `prefix`, says more than that, and holds no
/// line break (the promise of error.hpp).
void check_message(const std::string& message, const std::string& prefix);

/// \brief The last stage of every harness: builds `world` with `model` in ODE and steps it a little,
/// driving the wheels. An InputError (the two cannot be combined) is fine when its message is one
/// line; anything else (an ODE assertion, a sanitizer report, another exception) is a finding. The
/// world is made cheaper first, not milder: rock fields keep at most 8 rocks, value-noise heightfields at
/// most 65 x 65 samples; every size, position and setting stays as given.
void simulate_briefly(sim::WorldDescription world, const sim::RoverModel& model);

/// \brief The URDF harnesses' run: writes `urdf` to `<scratch>/urdf/input.urdf`, beside `<scratch>/meshes`,
/// a link to the repository's meshes/ (so the mesh names of urdf/rover.urdf resolve), loads it with
/// load_rover_model, checks the message of an InputError (one line, starting with the file's path) and
/// simulates an accepted model on flat ground (simulate_briefly).
void check_urdf(const std::string& urdf);

}  // namespace mobmanip::fuzz
