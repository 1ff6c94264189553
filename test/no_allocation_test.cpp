// Proves that the per-call paths of the library never touch the heap: FK, Jacobians, iterative and
// closed-form IK (with restarts and the time budget, and the seed cache), the wheel model, the ICR solver and the
// stability measure. Two independent counters: every global operator new of this binary, and every Eigen heap
// allocation (EIGEN_RUNTIME_NO_MALLOC routes Eigen's malloc check through eigen_assert, which this file
// turns into a counter so that it works in release builds). Both counters are checked to see allocations.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

namespace {
std::atomic<long> g_news{0};
std::atomic<long> g_eigen_asserts{0};
}  // namespace

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) ((x) ? (void)0 : (void)++g_eigen_asserts)

#include <gtest/gtest.h>

#include "mobmanip/mobmanip.hpp"

void* operator new(std::size_t size) {
  ++g_news;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

using mobmanip::Frame;
using mobmanip::PaperArm;
using Q = PaperArm::JointVector;

// Runs f with Eigen's heap forbidden and returns how many heap allocations (new or Eigen) it made.
template <class F>
long allocations_of(F&& f) {
  const long before = g_news.load() + g_eigen_asserts.load();
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  return g_news.load() + g_eigen_asserts.load() - before;
}

TEST(NoAllocation, CountersSeeAllocations) {
  EXPECT_EQ(allocations_of([] {
              int* volatile p = new int(3);
              delete p;
            }),
            1);
  EXPECT_GE(allocations_of([] {
              Eigen::MatrixXd m(4, 4);  // a dynamic Eigen matrix allocates through Eigen's aligned malloc
              m.setZero();
            }),
            1);
}

TEST(NoAllocation, ArmKinematicsAndIk) {
  const PaperArm arm;
  const auto& chain = arm.chain();
  Q q;
  q << 0.3, -0.4, 1.1, 0.2, -0.7;
  const mobmanip::Frame target = arm.tool_pose(q);
  mobmanip::PaperArmBatch batch;
  batch.resize(19);                                  // allocates here, not in tool_poses
  const mobmanip::IkSeedCache<PaperArm> cache(arm);  // likewise
  volatile double sink = 0;
  const long n = allocations_of([&] {
    mobmanip::tool_poses(arm, batch);
    sink = sink + batch.p[0][18];
    mobmanip::DhData<5> data;
    PaperArm::Jacobian J;
    mobmanip::Frame f;
    mobmanip::forward_kinematics(chain, data, q);
    mobmanip::jacobian(chain, data, q, J);
    arm.pose_and_jacobian(q, f, J);
    sink = sink + f.translation.x() + J(0, 0) + chain.tool_pose(q).translation.y();
    for (auto task : {mobmanip::IkTask::Position, mobmanip::IkTask::PositionAxis, mobmanip::IkTask::Pose}) {
      for (auto method : {mobmanip::IkMethod::LevenbergMarquardt, mobmanip::IkMethod::NewtonRaphson}) {
        mobmanip::IkOptions o;
        o.task = task;
        o.method = method;
        sink = sink + mobmanip::solve_ik(arm, target, Q::Zero(), o).q[0];
        sink = sink + mobmanip::solve_ik(chain, target, Q::Zero(), o).q[0];
        sink = sink + mobmanip::solve_ik_seeded(arm, target, Q::Zero(), o).q[0];
        sink = sink + cache.solve(target, Q::Zero(), o).q[0];
      }
    }
    // restarts (an unreachable pose: every attempt fails) and the time-budget path
    Frame tilted = target;
    tilted.rotation = Eigen::AngleAxisd(0.5, target.rotation.col(0)).toRotationMatrix() * target.rotation;
    mobmanip::IkOptions restarts;
    restarts.max_attempts = 5;
    sink = sink + mobmanip::solve_ik(arm, tilted, Q::Zero(), restarts).q[1];
    sink = sink + mobmanip::solve_ik_seeded(arm, tilted, Q::Zero(), restarts).q[1];  // its fallback
    restarts.max_attempts = 1000;
    restarts.time_budget_s = 1e-4;
    sink = sink + mobmanip::solve_ik(arm, tilted, Q::Zero(), restarts).q[1];
    sink = sink + mobmanip::solve_pose(arm, target).q[0][0];
    sink = sink + cache.solve(tilted, Q::Zero(), restarts).q[3];  // its fallback, on the time budget
    sink = sink + mobmanip::solve_position_pitch(arm, target.translation, 0.3).count;
  });
  EXPECT_EQ(n, 0);
}

TEST(NoAllocation, JointChainKinematicsAndIk) {
  std::vector<mobmanip::ChainJoint> joints(7);  // the chain itself may allocate while it is built
  joints[1].axis = Eigen::Vector3d::UnitY();
  joints[1].origin.translation << 0.0, 0.0, 0.3;
  joints[2].type = mobmanip::JointType::Fixed;
  joints[2].origin.translation << 0.25, 0.0, 0.0;
  joints[3].axis = Eigen::Vector3d::UnitY();
  joints[4].type = mobmanip::JointType::Prismatic;
  joints[4].axis = Eigen::Vector3d::UnitX();
  joints[4].lower = 0.0;
  joints[4].upper = 0.2;
  joints[5].axis = Eigen::Vector3d(0.0, 0.6, 0.8);
  const mobmanip::JointChain chain(joints);
  using CQ = mobmanip::JointChain::JointVector;
  CQ q(chain.dof());
  q << 0.3, -0.4, 1.1, 0.1, -0.7, 0.2;
  const Frame target = chain.tool_pose(q);
  const mobmanip::IkSeedCache<mobmanip::JointChain> cache(chain);  // built (allocating) outside
  volatile double sink = 0;
  const long n = allocations_of([&] {
    mobmanip::JointChainData data;
    mobmanip::JointChain::Jacobian J;
    mobmanip::JointChain::PositionJacobian Jp;
    Frame f;
    mobmanip::jacobian(chain, data, q, J);
    mobmanip::position_jacobian(chain, data, q, Jp);
    chain.pose_and_jacobian(q, f, J);
    sink = sink + f.translation.x() + J(0, 0) + Jp(1, 1) + chain.tool_pose(q).translation.y();
    for (auto task : {mobmanip::IkTask::Position, mobmanip::IkTask::PositionAxis, mobmanip::IkTask::Pose}) {
      for (auto method : {mobmanip::IkMethod::LevenbergMarquardt, mobmanip::IkMethod::NewtonRaphson}) {
        mobmanip::IkOptions o;
        o.task = task;
        o.method = method;
        o.max_attempts = 3;  // restarts included
        sink = sink + mobmanip::solve_ik(chain, target, CQ::Zero(chain.dof()), o).q[0];
        sink = sink + cache.solve(target, CQ::Zero(chain.dof()), o).q[1];
      }
    }
  });
  EXPECT_EQ(n, 0);
}

TEST(NoAllocation, WheelsIcrAndStability) {
  const mobmanip::RockerBogieModel model{mobmanip::RockerBogieGeometry{}};
  volatile double sink = 0;
  const long n = allocations_of([&] {
    const auto cmd = mobmanip::wheel_commands_from_twist(model, Eigen::Vector3d(0.3, 0.0, 0.2));
    const auto odo = mobmanip::twist_from_wheels(model, cmd);
    const auto icr = mobmanip::solve_icr(Eigen::Vector3d(0, 0, 0.1), Eigen::Vector2d(2.0, 1.0));
    const auto steer = mobmanip::icr_steering(model, icr, 0.3);
    std::array<Eigen::Vector3d, 6> contacts;
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector2d p = model.geometry().wheel_position(i);
      contacts[static_cast<std::size_t>(i)] = Eigen::Vector3d(p.x(), p.y(), 0.0);
    }
    mobmanip::MassPoint com;
    com.mass = 30.0;
    com.position = Eigen::Vector3d(0.05, 0.0, 0.3);
    const auto st = mobmanip::force_angle_stability(contacts, com);
    sink = sink + odo.twist[0] + steer.rate[0] + st.min_measure;
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
