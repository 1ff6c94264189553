// Tests of dh.hpp: the DH transform, FK against the paper's eqs. (1)-(5) and a long-double reference,
// hand-computed poses, and the Jacobian against central finite differences.
#include "mobmanip/dh.hpp"

#include <gtest/gtest.h>

#include "mobmanip/paper_arm.hpp"
#include "test_util.hpp"

namespace {

using Eigen::Matrix4d;
using Eigen::Vector3d;
using mobmanip::DhChain;
using mobmanip::DhJoint;
using mobmanip::Frame;
using Q5 = DhChain<5>::JointVector;

const mobmanip::PaperArmParameters kP{};

Matrix4d to_matrix(const Frame& f) {
  Matrix4d m = Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = f.rotation;
  m.topRightCorner<3, 1>() = f.translation;
  return m;
}

// The paper's eqs. (1), (2), (3), (5) as printed, and eq. (4) as it must read for alpha4 = -90 deg.
Matrix4d paper_T(int i, double q) {
  const double c = std::cos(q), s = std::sin(q);
  Matrix4d T;
  switch (i) {
    case 1: T << c, 0, s, 0, s, 0, -c, 0, 0, 1, 0, kP.l1, 0, 0, 0, 1; break;
    case 2: T << c, -s, 0, kP.l2 * c, s, c, 0, kP.l2 * s, 0, 0, 1, 0, 0, 0, 0, 1; break;
    case 3: T << c, -s, 0, kP.l3 * c, s, c, 0, kP.l3 * s, 0, 0, 1, 0, 0, 0, 0, 1; break;
    case 4: T << c, 0, -s, kP.l4 * c, s, 0, c, kP.l4 * s, 0, -1, 0, 0, 0, 0, 0, 1; break;  // corrected
    default: T << c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, kP.l5, 0, 0, 0, 1; break;
  }
  return T;
}

// Eq. (4) exactly as printed.
Matrix4d paper_T34_as_printed(double q) {
  const double c = std::cos(q), s = std::sin(q);
  Matrix4d T;
  T << 0, -s, c, kP.l4 * c, 0, c, s, kP.l4 * s, -1, 0, 0, 0, 0, 0, 0, 1;
  return T;
}

// FK in long double from the DH formula, as an independent accuracy reference.
Eigen::Matrix<long double, 4, 4> fk_long_double(const DhChain<5>& chain, const Q5& q) {
  using M = Eigen::Matrix<long double, 4, 4>;
  M T = M::Identity();
  for (int i = 0; i < 5; ++i) {
    const DhJoint& j = chain.joint(i);
    const long double th = static_cast<long double>(j.theta) + q[i];
    const long double al = j.alpha;
    const long double ct = std::cos(th), st = std::sin(th), ca = std::cos(al), sa = std::sin(al);
    M A;
    A << ct, -st * ca, st * sa, j.a * ct, st, ct * ca, -ct * sa, j.a * st, 0, sa, ca, j.d, 0, 0, 0, 1;
    T = T * A;
  }
  return T;
}

TEST(DhTransform, MatchesTheDhFormulaAndThePaperRows) {
  mobmanip::detail::SplitMix64 rng(11);
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  for (int k = 0; k < 200; ++k) {
    const double q = rng.uniform(-3.0, 3.0);
    for (int i = 1; i <= 5; ++i) {
      const Matrix4d T = to_matrix(mobmanip::dh_transform(chain.joint(i - 1), q));
      EXPECT_LT((T - paper_T(i, q)).norm(), 1e-15) << "T" << i - 1 << i << " q=" << q;
    }
  }
}

TEST(DhTransform, PaperEq4AsPrintedIsNotTheDhTransform) {
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  for (double q : {0.0, 0.4, -1.3}) {
    const Matrix4d dh = to_matrix(mobmanip::dh_transform(chain.joint(3), q));
    EXPECT_GT((dh - paper_T34_as_printed(q)).norm(), 0.9) << q;
    // the printed rotation part is not even a function of the DH rotation Rz(q) Rx(-90)
    EXPECT_NEAR(dh(2, 1), -1.0, 1e-15);
    EXPECT_NEAR(paper_T34_as_printed(q)(2, 0), -1.0, 1e-15);
  }
}

TEST(DhChainFk, EqualsTheProductOfEqs1To5) {
  mobmanip::detail::SplitMix64 rng(12);
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  for (int k = 0; k < 2000; ++k) {
    const Q5 q = mobmanip::test::random_in<5>(rng, chain.lower_limits(), chain.upper_limits());
    Matrix4d T = Matrix4d::Identity();
    for (int i = 1; i <= 5; ++i) T = T * paper_T(i, q[i - 1]);
    EXPECT_LT((to_matrix(chain.tool_pose(q)) - T).norm(), 1e-13);
  }
}

TEST(DhChainFk, AgreesWithLongDoubleWithin1e12) {
  mobmanip::detail::SplitMix64 rng(13);
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  const mobmanip::PaperArm arm(kP);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const Q5 q = mobmanip::test::random_in<5>(rng, chain.lower_limits(), chain.upper_limits());
    const auto ref = fk_long_double(chain, q);
    const Vector3d p_ref = ref.topRightCorner<3, 1>().cast<double>();
    worst = std::max(worst, (chain.tool_pose(q).translation - p_ref).norm());
    worst = std::max(worst, (arm.tool_pose(q).translation - p_ref).norm());
    EXPECT_LT((arm.tool_pose(q).rotation - ref.topLeftCorner<3, 3>().cast<double>()).norm(), 1e-14);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(DhChainFk, HandComputedPoses) {
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  // q = 0: arm stretched along x0, tool axis z5 pointing up: p = (l2 + l3 + l4, 0, l1 + l5)
  Frame f = chain.tool_pose(Q5::Zero());
  EXPECT_LT((f.translation - Vector3d(kP.l2 + kP.l3 + kP.l4, 0, kP.l1 + kP.l5)).norm(), 1e-15);
  EXPECT_LT((f.rotation.col(2) - Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((f.rotation.col(1) - Vector3d::UnitY()).norm(), 1e-15);  // y4 = -z3 = -(0, -1, 0)
  // q2 = 90 deg: arm straight up, tool axis pointing back along -x
  Q5 q = Q5::Zero();
  q[1] = M_PI / 2;
  f = chain.tool_pose(q);
  EXPECT_LT((f.translation - Vector3d(-kP.l5, 0, kP.l1 + kP.l2 + kP.l3 + kP.l4)).norm(), 1e-15);
  EXPECT_LT((f.rotation.col(2) - Vector3d(-1, 0, 0)).norm(), 1e-15);
  // q1 = 90 deg turns everything about z0 to +y
  q = Q5::Zero();
  q[0] = M_PI / 2;
  f = chain.tool_pose(q);
  EXPECT_LT((f.translation - Vector3d(0, kP.l2 + kP.l3 + kP.l4, kP.l1 + kP.l5)).norm(), 1e-15);
  // elbow at 90 deg: forearm up from the elbow at (l2, 0, l1)
  q = Q5::Zero();
  q[2] = M_PI / 2;
  f = chain.tool_pose(q);
  EXPECT_LT((f.translation - Vector3d(kP.l2 - kP.l5, 0, kP.l1 + kP.l3 + kP.l4)).norm(), 1e-15);
}

TEST(DhChainFk, AllFramesMatchPartialProducts) {
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  mobmanip::DhData<5> data;
  Q5 q;
  q << 0.3, -0.7, 1.1, 0.4, -2.0;
  mobmanip::forward_kinematics(chain, data, q);
  Matrix4d T = Matrix4d::Identity();
  EXPECT_LT((to_matrix(data.frames[0]) - T).norm(), 1e-15);
  for (int i = 1; i <= 5; ++i) {
    T = T * paper_T(i, q[i - 1]);
    EXPECT_LT((to_matrix(data.frames[static_cast<std::size_t>(i)]) - T).norm(), 1e-14) << i;
  }
}

// The angular velocity from dR/dt R^T = [w]x, by central differences.
Vector3d angular_from_fd(const Eigen::Matrix3d& Rp, const Eigen::Matrix3d& Rm, const Eigen::Matrix3d& R, double h) {
  const Eigen::Matrix3d W = (Rp - Rm) / (2 * h) * R.transpose();
  return Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) * 0.5;
}

template <class Model, class Q, class J>
void check_jacobian_fd(const Model& model, const Q& q, const J& jac, double tol) {
  const double h = 1e-6;
  const Frame f0 = model.tool_pose(q);
  for (int i = 0; i < Q::RowsAtCompileTime; ++i) {
    Q qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Frame fp = model.tool_pose(qp), fm = model.tool_pose(qm);
    const Vector3d v = (fp.translation - fm.translation) / (2 * h);
    const Vector3d w = angular_from_fd(fp.rotation, fm.rotation, f0.rotation, h);
    EXPECT_LT((jac.template block<3, 1>(0, i) - v).norm(), tol) << "column " << i;
    EXPECT_LT((jac.template block<3, 1>(3, i) - w).norm(), tol) << "column " << i;
  }
}

TEST(DhChainJacobian, MatchesCentralFiniteDifferences) {
  mobmanip::detail::SplitMix64 rng(14);
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  mobmanip::DhData<5> data;
  for (int k = 0; k < 500; ++k) {
    const Q5 q = mobmanip::test::random_in<5>(rng, chain.lower_limits(), chain.upper_limits());
    DhChain<5>::Jacobian J, J2;
    mobmanip::jacobian(chain, data, q, J);
    check_jacobian_fd(chain, q, J, 1e-8);
    Frame pose;
    chain.pose_and_jacobian(q, pose, J2);
    EXPECT_LT((J - J2).norm(), 1e-14);
    DhChain<5>::PositionJacobian Jp;
    mobmanip::position_jacobian(chain, data, q, Jp);
    EXPECT_LT((Jp - J.topRows<3>()).norm(), 1e-15);
  }
}

TEST(DhChainJacobian, PrismaticJointsAndBaseToolFrames) {
  // a Cartesian-like chain: revolute about z, prismatic along the new z, revolute; with base and tool
  std::array<DhJoint, 3> j{};
  j[0].alpha = -M_PI / 2;
  j[0].a = 0.1;
  j[1].type = mobmanip::JointType::Prismatic;
  j[1].d = 0.2;
  j[1].alpha = M_PI / 2;
  j[2].a = 0.3;
  j[2].theta = 0.25;
  Frame base, tool;
  base.rotation = Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  base.translation = Vector3d(0.5, -0.2, 0.1);
  tool.translation = Vector3d(0.0, 0.05, 0.1);
  const DhChain<3> chain(j, base, tool);
  mobmanip::DhData<3> data;
  mobmanip::detail::SplitMix64 rng(15);
  for (int k = 0; k < 200; ++k) {
    DhChain<3>::JointVector q(rng.uniform(-3, 3), rng.uniform(-0.5, 0.5), rng.uniform(-3, 3));
    DhChain<3>::Jacobian J;
    mobmanip::jacobian(chain, data, q, J);
    check_jacobian_fd(chain, q, J, 1e-8);
  }
  // the prismatic joint moves the tool along z1 by exactly its value
  DhChain<3>::JointVector q0(0.2, 0.0, -0.4), q1(0.2, 0.07, -0.4);
  mobmanip::forward_kinematics(chain, data, q0);
  const Vector3d z1 = data.frames[1].rotation.col(2);
  EXPECT_LT(((chain.tool_pose(q1).translation - chain.tool_pose(q0).translation) - 0.07 * z1).norm(), 1e-15);
}

TEST(DhChain, LimitsAndReach) {
  const DhChain<5> chain = mobmanip::PaperArm::make_chain(kP);
  Q5 q = Q5::Zero();
  EXPECT_TRUE(chain.within_limits(q));
  q[2] = 2.7;
  EXPECT_FALSE(chain.within_limits(q));
  q[2] = std::nan("");
  EXPECT_FALSE(chain.within_limits(q));
  // d1 is fixed under joint 1, so it moves the centre; every other link adds sqrt(a^2 + d^2)
  EXPECT_LT((chain.reach_centre() - Vector3d(0, 0, kP.l1)).norm(), 1e-15);
  EXPECT_NEAR(chain.reach_bound(), kP.l2 + kP.l3 + kP.l4 + kP.l5, 1e-15);
}

TEST(DhChain, ReachBoundHoldsForRandomChainsAndConfigurations) {
  mobmanip::detail::SplitMix64 rng(16);
  for (int k = 0; k < 200; ++k) {
    std::array<DhJoint, 4> j{};
    for (auto& row : j) {
      row.type = rng.uniform() < 0.25 ? mobmanip::JointType::Prismatic : mobmanip::JointType::Revolute;
      row.a = rng.uniform(-0.5, 0.5);
      row.d = rng.uniform(-0.5, 0.5);
      row.alpha = rng.uniform(-3, 3);
      row.theta = rng.uniform(-3, 3);
      row.lower = row.type == mobmanip::JointType::Prismatic ? -0.3 : -3.0;
      row.upper = -row.lower;
    }
    Frame base, tool;
    base.rotation = Eigen::AngleAxisd(rng.uniform(-3, 3), Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    base.translation = Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    tool.translation = Vector3d(rng.uniform(-0.2, 0.2), 0.1, rng.uniform(-0.2, 0.2));
    const DhChain<4> chain(j, base, tool);
    for (int n = 0; n < 200; ++n) {
      const auto q = mobmanip::test::random_in<4>(rng, chain.lower_limits(), chain.upper_limits());
      EXPECT_LE((chain.tool_pose(q).translation - chain.reach_centre()).norm(), chain.reach_bound() + 1e-12);
    }
  }
}

TEST(DhChain, DefaultChainIsValid) {
  const DhChain<2> chain;
  const Frame f = chain.tool_pose(DhChain<2>::JointVector(0.3, -0.2));
  EXPECT_NEAR(f.rotation.determinant(), 1.0, 1e-15);
  EXPECT_LT((f.rotation - Eigen::AngleAxisd(0.1, Vector3d::UnitZ()).toRotationMatrix()).norm(), 1e-15);
}

// A continuous joint is a revolute joint without limits: the same FK and Jacobian, limits (-inf, inf).
TEST(DhChainJointTypes, ContinuousIsRevoluteWithoutLimits) {
  std::array<DhJoint, 5> rows = mobmanip::PaperArm::make_chain(kP).joints();
  rows[4].type = mobmanip::JointType::Continuous;
  const DhChain<5> revolute = mobmanip::PaperArm::make_chain(kP), continuous(rows);
  EXPECT_EQ(continuous.joint(4).lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(continuous.joint(4).upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(continuous.joint(3).upper, kP.upper[3]);  // the other rows keep theirs
  Q5 q(0.3, -0.7, 1.1, 0.4, 2.5);
  EXPECT_TRUE(continuous.within_limits((Q5() << 0.3, -0.7, 1.1, 0.4, 40.0).finished()));
  for (double q5 : {-7.0, 0.0, 2.5, 40.0}) {
    q[4] = q5;
    DhChain<5>::Jacobian Jr, Jc;
    Frame fr, fc;
    revolute.pose_and_jacobian(q, fr, Jr);
    continuous.pose_and_jacobian(q, fc, Jc);
    EXPECT_LT((to_matrix(fr) - to_matrix(fc)).norm(), 1e-15);
    EXPECT_LT((Jr - Jc).norm(), 1e-15);
    EXPECT_LT((to_matrix(mobmanip::dh_transform(rows[4], q5)) - paper_T(5, q5)).norm(), 1e-12);
  }
}

// A fixed joint has no variable: q_i changes nothing, its Jacobian column is zero, its limits are [0, 0], and
// the chain equals the revolute one frozen at theta.
TEST(DhChainJointTypes, FixedHasNoJointVariable) {
  std::array<DhJoint, 5> rows = mobmanip::PaperArm::make_chain(kP).joints();
  rows[3].type = mobmanip::JointType::Fixed;
  rows[3].theta = 0.4;  // the fixed angle
  const DhChain<5> fixed(rows), arm = mobmanip::PaperArm::make_chain(kP);
  EXPECT_EQ(fixed.joint(3).lower, 0.0);
  EXPECT_EQ(fixed.joint(3).upper, 0.0);
  EXPECT_FALSE(fixed.within_limits((Q5() << 0.1, 0.2, 0.3, 0.01, 0.5).finished()));
  mobmanip::detail::SplitMix64 rng(17);
  for (int k = 0; k < 100; ++k) {
    Q5 q = mobmanip::test::random_in<5>(rng, arm.lower_limits(), arm.upper_limits());
    Q5 frozen = q;
    frozen[3] = 0.4;  // the revolute arm at the fixed angle
    const Frame expected = arm.tool_pose(frozen);
    DhChain<5>::Jacobian J;
    Frame f;
    fixed.pose_and_jacobian(q, f, J);
    EXPECT_LT((to_matrix(f) - to_matrix(expected)).norm(), 1e-14);
    EXPECT_EQ(J.col(3).norm(), 0.0);
    check_jacobian_fd(fixed, q, J, 1e-8);
    EXPECT_LT((to_matrix(mobmanip::dh_transform(rows[3], q[3])) - paper_T(4, 0.4)).norm(), 1e-12);
    EXPECT_LE((f.translation - fixed.reach_centre()).norm(), fixed.reach_bound() + 1e-12);
  }
}

TEST(DhChainJointTypes, NamesAreTheUrdfSpellings) {
  EXPECT_STREQ(mobmanip::to_string(mobmanip::JointType::Fixed), "fixed");
  EXPECT_STREQ(mobmanip::to_string(mobmanip::JointType::Revolute), "revolute");
  EXPECT_STREQ(mobmanip::to_string(mobmanip::JointType::Continuous), "continuous");
  EXPECT_STREQ(mobmanip::to_string(mobmanip::JointType::Prismatic), "prismatic");
  EXPECT_TRUE(mobmanip::is_rotational(mobmanip::JointType::Continuous));
  EXPECT_FALSE(mobmanip::is_rotational(mobmanip::JointType::Fixed));
}

}  // namespace
