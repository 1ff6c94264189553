// Writing the replay page (rover_sim --replay-html, docs/viewer.md) at the end of a run: a minute of
// rocks.world at 30 fps simulated once, then the page built from what the writer collected (the .glb, its
// base64, the series' JSON, a viewer script of the bundle's size). Reports the page's size ("MB").
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "mobmanip/render/replay_html.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/world.hpp"

namespace {

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

// the run, once: 60 s of rocks.world with the speed that makes its mission last the minute
const mr::ReplayHtmlWriter& rocks_minute() {
  static const std::unique_ptr<mr::ReplayHtmlWriter> writer = [] {
    auto w = std::make_unique<mr::ReplayHtmlWriter>(std::string(670000, 'x'), "rocks.world", 30.0,
                                                    [](const std::string&) {});
    ms::RunOptions run;
    run.world_path = ms::find_world("rocks", "rocks");
    run.duration = 60.0;
    run.overrides.emplace_back("speed", "0.15");
    run.progress = false;
    run.fps = 30.0;
    run.frame_sink = w.get();
    ms::run_simulation(run);
    return w;
  }();
  return *writer;
}

void BM_ReplayHtmlPage(benchmark::State& state) {
  const mr::ReplayHtmlWriter& writer = rocks_minute();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string page = writer.html();
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["keys"] = static_cast<double>(writer.series().time.size());
}
BENCHMARK(BM_ReplayHtmlPage)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
