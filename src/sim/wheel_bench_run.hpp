#pragma once
// Internal: the run of a wheel bench world (<wheel_bench>, docs/terramechanics.md), which run_simulation()
// (runner.cpp) hands such a world to.

#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/world.hpp"

namespace mobmanip::sim::detail {

/// \brief Runs the bench of `world` (already loaded with the run's overrides) at each of its slips in turn:
/// a progress line per point on stderr (options.progress), one telemetry row per point, flushed as it is
/// measured; the summary at the end. `options.duration` (when >= 0) cuts the run short before the first
/// point that would end beyond it (outcome timeout); an interrupt stops it within a step (outcome timeout,
/// interrupted); a point that is not finite ends it as diverged. What was written is kept on a failure.
/// \throws InputError for a world the bench refuses or options it cannot take (a rover, a controller,
/// frames, sensor outputs); OutputError when an output cannot be written.
RunSummary run_wheel_bench_world(const RunOptions& options, const WorldDescription& world);

}  // namespace mobmanip::sim::detail
