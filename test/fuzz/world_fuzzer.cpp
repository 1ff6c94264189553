// Fuzz harness: a world file (parse_world on the input bytes), then a few ODE steps of the rover in the
// worlds it accepts. The input is read as if it were worlds/fuzz_input.world in the repository, so a
// world naming ../urdf/rover.urdf (as every shipped world does) gets the real rover.
//
// Findings: a crash, a sanitizer report, an exception other than InputError, an InputError message that
// does not start with "FILE:" or spans lines, or an ODE failure on a world the loader accepted.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "fuzz_common.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/world.hpp"

namespace {

using namespace mobmanip;

/// The rover a world names, loaded once per file; null when that file is not a rover URDF.
const sim::RoverModel* rover_for(const std::string& urdf_path) {
  static std::map<std::string, std::unique_ptr<sim::RoverModel>> cache;
  const auto it = cache.find(urdf_path);
  if (it != cache.end()) return it->second.get();
  if (cache.size() >= 32) cache.clear();  // the fuzzer may name many files; keep the memory bounded
  std::unique_ptr<sim::RoverModel> model;
  try {
    model = std::make_unique<sim::RoverModel>(sim::load_rover_model(urdf_path));
  } catch (const sim::InputError& e) {
    fuzz::check_message(e.what(), urdf_path + ":");
  }
  return (cache[urdf_path] = std::move(model)).get();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = fuzz::source_dir() + "/worlds/fuzz_input.world";
  sim::WorldDescription world;
  try {
    world = sim::parse_world(fuzz::as_text(data, size), path);
  } catch (const sim::InputError& e) {
    fuzz::check_message(e.what(), path + ":");
    return 0;
  }
  if (world.rover.urdf.empty()) fuzz::fail("an accepted world has no rover URDF");
  if (const sim::RoverModel* model = rover_for(world.rover.urdf)) fuzz::simulate_briefly(world, *model);
  return 0;
}
