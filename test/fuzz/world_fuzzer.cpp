// Fuzz harness: a world file (parse_world on the input bytes), then a few ODE steps of the rover in the
// worlds it accepts (of the single-wheel bench in a wheel bench world). The input is read as if it were
// worlds/fuzz_input.world in the repository, so a world naming ../urdf/rover.urdf (as every shipped world
// does) gets the real rover.
//
// Findings: a crash, a sanitizer report, an exception other than InputError, an InputError message that
// does not start with "FILE:" or spans lines, or an ODE failure on a world the loader accepted.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_common.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/model_loader.hpp"
#include "mobmanip/sim/wheel_bench.hpp"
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

// A bench world: its rig for a few steps at its first slip (the same set-up, a shorter point).
void bench_briefly(const sim::WorldDescription& world) {
  sim::WheelBenchSpec spec;
  try {
    spec = sim::wheel_bench_spec(world);
  } catch (const sim::InputError& e) {
    fuzz::fail(std::string("an accepted wheel bench world is refused: ") + e.what());
  }
  spec.settle = spec.measure = 10.0 * spec.dt;
  const std::vector<double> slips = sim::wheel_bench_slips(world.wheel_bench);
  if (slips.empty()) fuzz::fail("an accepted wheel bench world has no slip point");
  sim::WheelBench bench(spec, slips.size());
  const std::optional<sim::WheelBenchPoint> p = bench.run_point(slips.front());
  if (!p || !std::isfinite(p->drawbar_pull) || !std::isfinite(p->torque) || !std::isfinite(p->sinkage))
    fuzz::fail("the wheel bench of an accepted world diverged");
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
  if (world.wheel_bench.enabled) {
    bench_briefly(world);
    return 0;
  }
  if (world.rover.urdf.empty()) fuzz::fail("an accepted world has no rover URDF");
  if (const sim::RoverModel* model = rover_for(world.rover.urdf)) fuzz::simulate_briefly(world, *model);
  return 0;
}
