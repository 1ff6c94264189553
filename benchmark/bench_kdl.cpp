// Orocos KDL on the same chain and targets as bench_arm.cpp (built only when KDL is found).
#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <memory>

#include "bench_targets.hpp"

namespace {

using mobmanip::bench::kTargetCount;
using mobmanip::bench::targets;

// KDL segment: joint rotation about z, then the DH frame: Rz(q) Tz(d) Tx(a) Rx(alpha)
template <int N>
KDL::Chain kdl_chain(const mobmanip::DhChain<N>& dh) {
  KDL::Chain chain;
  for (const auto& j : dh.joints()) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(j.a, j.alpha, j.d, j.theta)));
  }
  return chain;
}

KDL::Chain kdl_chain() {
  return kdl_chain(targets().arm.chain());
}

KDL::Frame to_kdl(const mobmanip::Frame& f) {
  const auto& R = f.rotation;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(f.translation.x(), f.translation.y(), f.translation.z()));
}

template <int N>
Eigen::Matrix<double, N, 1> from_kdl(const KDL::JntArray& q) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = q(static_cast<unsigned>(i));
  return v;
}

template <int N>
KDL::JntArray to_kdl(const Eigen::Matrix<double, N, 1>& q) {
  KDL::JntArray a(N);
  for (int i = 0; i < N; ++i) a(static_cast<unsigned>(i)) = q[i];
  return a;
}

void BM_KDL_ForwardKinematics(benchmark::State& state) {
  const auto& t = targets();
  const KDL::Chain chain = kdl_chain();
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::vector<KDL::JntArray> qs;
  for (const auto& q : t.q) qs.push_back(to_kdl(q));
  KDL::Frame f;
  std::size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(qs[i], f);
    benchmark::DoNotOptimize(f);
    if (++i == qs.size()) i = 0;
  }
}
BENCHMARK(BM_KDL_ForwardKinematics);

template <class Model, class Solver>
void run_kdl_ik(benchmark::State& state, const mobmanip::bench::TargetSet<Model>& t, Solver& solver, bool orientation) {
  std::vector<KDL::Frame> goals;
  for (const auto& p : t.pose) goals.push_back(to_kdl(p));
  KDL::JntArray q0(Model::kDof), q(Model::kDof);
  std::size_t i = 0;
  long ok = 0, n = 0;
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(state.max_iterations));
  for (auto _ : state) {
    int rc = 0;
    times.push_back(mobmanip::bench::timed([&] { rc = solver.CartToJnt(q0, goals[i], q); }));
    benchmark::DoNotOptimize(q);
    ok += rc >= 0 && mobmanip::bench::reaches(t.arm, from_kdl<Model::kDof>(q), t.pose[i], orientation);
    ++n;
    if (++i == goals.size()) i = 0;
  }
  mobmanip::bench::report_solves(state, ok, n, std::move(times));
}

void BM_KDL_IkNRJL(benchmark::State& state) {
  const KDL::Chain chain = kdl_chain();
  // the same limits as our solver gets
  const KDL::JntArray lo = to_kdl(targets().arm.lower_limits()), hi = to_kdl(targets().arm.upper_limits());
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::ChainIkSolverPos_NR_JL solver(chain, lo, hi, fk, vel, 100, mobmanip::bench::kTolerance);
  run_kdl_ik(state, targets(), solver, true);
}
BENCHMARK(BM_KDL_IkNRJL)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

// KDL's Levenberg-Marquardt with task weights L (rows x y z rx ry rz).
template <class Model>
void run_kdl_lma(benchmark::State& state, const mobmanip::bench::TargetSet<Model>& t, const KDL::Chain& chain,
                 const Eigen::Matrix<double, 6, 1>& L, bool orientation) {
  KDL::ChainIkSolverPos_LMA solver(chain, L, mobmanip::bench::kTolerance);
  run_kdl_ik(state, t, solver, orientation);
}

void run_kdl_lma(benchmark::State& state, const Eigen::Matrix<double, 6, 1>& L, bool orientation) {
  run_kdl_lma(state, targets(), kdl_chain(), L, orientation);
}

void BM_KDL_IkLMA(benchmark::State& state) {
  run_kdl_lma(state, (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 1, 1, 1).finished(), true);
}
BENCHMARK(BM_KDL_IkLMA)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_KDL_IkLMAPosition(benchmark::State& state) {
  run_kdl_lma(state, (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 0, 0, 0).finished(), false);
}
BENCHMARK(BM_KDL_IkLMAPosition)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

// the other arms of bench_targets.hpp, 6D, as BM_IkPoseUr5 / BM_IkPose7Dof
void BM_KDL_IkLMAUr5(benchmark::State& state) {
  const auto& t = mobmanip::bench::ur5_targets();
  run_kdl_lma(state, t, kdl_chain(t.arm), Eigen::Matrix<double, 6, 1>::Ones(), true);
}
BENCHMARK(BM_KDL_IkLMAUr5)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

void BM_KDL_IkLMA7Dof(benchmark::State& state) {
  const auto& t = mobmanip::bench::arm7_targets();
  run_kdl_lma(state, t, kdl_chain(t.arm), Eigen::Matrix<double, 6, 1>::Ones(), true);
}
BENCHMARK(BM_KDL_IkLMA7Dof)->Iterations(kTargetCount)->Unit(benchmark::kMicrosecond);

}  // namespace
