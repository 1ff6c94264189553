// Arm benchmarks: FK, Jacobian, iterative IK (position, pose) and closed-form IK on the reference chain.
#include <benchmark/benchmark.h>

#include "bench_targets.hpp"
#include "mobmanip/analytic_ik.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/ik_seed_cache.hpp"
#include "mobmanip/paper_arm_batch.hpp"
#include "mobmanip/seeded_ik.hpp"

namespace {

using mobmanip::bench::kTargetCount;
using mobmanip::bench::targets;

void BM_ForwardKinematics(benchmark::State& state) {
  const auto& t = targets();
  std::size_t i = 0;
  for (auto _ : state) {
    mobmanip::Frame f = t.arm.tool_pose(t.q[i]);
    benchmark::DoNotOptimize(f);
    if (++i == t.q.size()) i = 0;
  }
}
BENCHMARK(BM_ForwardKinematics);

// The general DH chain on the same arm (no structure exploited), for comparison.
void BM_ForwardKinematicsGeneralDh(benchmark::State& state) {
  const auto& t = targets();
  const auto& chain = t.arm.chain();
  std::size_t i = 0;
  for (auto _ : state) {
    mobmanip::Frame f = chain.tool_pose(t.q[i]);
    benchmark::DoNotOptimize(f);
    if (++i == t.q.size()) i = 0;
  }
}
BENCHMARK(BM_ForwardKinematicsGeneralDh);

// Throughput over the whole target set: the single FK in a loop, and the batched FK (paper_arm_batch.hpp);
// the ns_per_pose counters compare.
void BM_ForwardKinematicsLoop(benchmark::State& state) {
  const auto& t = targets();
  for (auto _ : state) {
    for (const auto& q : t.q) {
      mobmanip::Frame f = t.arm.tool_pose(q);
      benchmark::DoNotOptimize(f);
    }
  }
  state.counters["ns_per_pose"] = benchmark::Counter(static_cast<double>(state.iterations() * t.q.size()) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ForwardKinematicsLoop)->Unit(benchmark::kMicrosecond);

void BM_ForwardKinematicsBatch(benchmark::State& state) {
  const auto& t = targets();
  mobmanip::PaperArmBatch batch;
  batch.resize(t.q.size());
  for (std::size_t k = 0; k < t.q.size(); ++k) {
    for (int i = 0; i < 5; ++i) batch.q[i][k] = t.q[k][i];
  }
  for (auto _ : state) {
    mobmanip::tool_poses(t.arm, batch);
    benchmark::DoNotOptimize(batch.p[0].data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_pose"] = benchmark::Counter(static_cast<double>(state.iterations() * t.q.size()) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ForwardKinematicsBatch)->Unit(benchmark::kMicrosecond);

void BM_Jacobian(benchmark::State& state) {
  const auto& t = targets();
  std::size_t i = 0;
  mobmanip::PaperArm::Jacobian J;
  mobmanip::Frame f;
  for (auto _ : state) {
    t.arm.pose_and_jacobian(t.q[i], f, J);
    benchmark::DoNotOptimize(J);
    benchmark::DoNotOptimize(f);
    if (++i == t.q.size()) i = 0;
  }
}
BENCHMARK(BM_Jacobian);

void BM_JacobianGeneralDh(benchmark::State& state) {
  const auto& t = targets();
  const auto& chain = t.arm.chain();
  std::size_t i = 0;
  mobmanip::DhChain<5>::Jacobian J;
  mobmanip::Frame f;
  for (auto _ : state) {
    chain.pose_and_jacobian(t.q[i], f, J);
    benchmark::DoNotOptimize(J);
    if (++i == t.q.size()) i = 0;
  }
}
BENCHMARK(BM_JacobianGeneralDh);

// One solve per iteration over the whole target set; success_rate by the independent FK check, median_us and
// p99_us the median and 99th percentile of the per-solve times (the distribution is skewed by the solves
// that restart); the benchmark's own time is the mean.
template <class Model, class Solve>
void run_ik(benchmark::State& state, const mobmanip::bench::TargetSet<Model>& t, mobmanip::IkTask task, Solve&& solve) {
  mobmanip::IkOptions o;
  o.task = task;
  o.tolerance = mobmanip::bench::kTolerance;
  std::size_t i = 0;
  long ok = 0, n = 0, iterations = 0;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(state.max_iterations));
  for (auto _ : state) {
    mobmanip::IkResult<Model::kDof> r;
    times.push_back(mobmanip::bench::timed([&] { r = solve(t.arm, t.pose[i], Model::JointVector::Zero(), o); }));
    benchmark::DoNotOptimize(r);
    ok += r.ok() && mobmanip::bench::reaches(t.arm, r.q, t.pose[i], task == mobmanip::IkTask::Pose);
    iterations += r.iterations;
    ++n;
    if (++i == t.q.size()) i = 0;
  }
  mobmanip::bench::report_solves(state, ok, n, std::move(times));
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(n);
}

// the general solver (no closed form)
const auto general = [](const auto&... args) { return mobmanip::solve_ik(args...); };
// seeded from the closed form (seeded_ik.hpp)
const auto seeded = [](const auto&... args) { return mobmanip::solve_ik_seeded(args...); };
// seeded from a cache of configurations (ik_seed_cache.hpp, its defaults), built once (one per model type)
// before the first timed solve
template <class Model>
auto cached(const mobmanip::bench::TargetSet<Model>& t) {
  static const mobmanip::IkSeedCache<Model> cache(t.arm);
  return [](const Model&, const auto& target, const auto& q0, const auto& o) { return cache.solve(target, q0, o); };
}

// The arm's IK as the library solves it for this chain: seeded from its closed form (seeded_ik.hpp), the
// rows DESIGN names; the general solver's own rows (no closed form used) have the suffix General.
void BM_IkPosition(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::Position, seeded);
}
BENCHMARK(BM_IkPosition)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPositionAxis(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::PositionAxis, seeded);
}
BENCHMARK(BM_IkPositionAxis)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPose(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::Pose, seeded);
}
BENCHMARK(BM_IkPose)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPositionGeneral(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::Position, general);
}
BENCHMARK(BM_IkPositionGeneral)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPositionAxisGeneral(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::PositionAxis, general);
}
BENCHMARK(BM_IkPositionAxisGeneral)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPoseGeneral(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::Pose, general);
}
BENCHMARK(BM_IkPoseGeneral)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

// the general solver seeded from a cache (no closed form used), on the same chain
void BM_IkPoseCached(benchmark::State& state) {
  run_ik(state, targets(), mobmanip::IkTask::Pose, cached(targets()));
}
BENCHMARK(BM_IkPoseCached)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

// the general solver on other arms (bench_targets.hpp): a UR5-like 6-DOF arm and a 7-DOF arm
void BM_IkPoseUr5(benchmark::State& state) {
  run_ik(state, mobmanip::bench::ur5_targets(), mobmanip::IkTask::Pose, general);
}
BENCHMARK(BM_IkPoseUr5)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPose7Dof(benchmark::State& state) {
  run_ik(state, mobmanip::bench::arm7_targets(), mobmanip::IkTask::Pose, general);
}
BENCHMARK(BM_IkPose7Dof)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPoseUr5Cached(benchmark::State& state) {
  run_ik(state, mobmanip::bench::ur5_targets(), mobmanip::IkTask::Pose, cached(mobmanip::bench::ur5_targets()));
}
BENCHMARK(BM_IkPoseUr5Cached)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkPose7DofCached(benchmark::State& state) {
  run_ik(state, mobmanip::bench::arm7_targets(), mobmanip::IkTask::Pose, cached(mobmanip::bench::arm7_targets()));
}
BENCHMARK(BM_IkPose7DofCached)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_IkAnalytic(benchmark::State& state) {
  const auto& t = targets();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto s = mobmanip::solve_pose(t.arm, t.pose[i], 1e-9);
    benchmark::DoNotOptimize(s);
    if (++i == t.q.size()) i = 0;
  }
  // success over the whole target set, checked outside the timed loop (FK of each solution)
  long ok = 0;
  for (std::size_t k = 0; k < t.q.size(); ++k) {
    const auto s = mobmanip::solve_pose(t.arm, t.pose[k], 1e-9);
    bool hit = false;
    for (int j = 0; j < s.count && !hit; ++j) {
      hit = mobmanip::bench::reaches(t.arm, s.q[static_cast<std::size_t>(j)], t.pose[k], true);
    }
    ok += hit;
  }
  state.counters["success_rate"] = static_cast<double>(ok) / static_cast<double>(t.q.size());
}
BENCHMARK(BM_IkAnalytic);

}  // namespace
