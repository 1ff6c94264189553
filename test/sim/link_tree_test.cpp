// Tests of the link tree: poses against the arm's DH chain, composites against hand-derived values, the
// parallel-axis theorem and docs/robot.md's totals.
#include "mobmanip/sim/link_tree.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <string>

#include "mobmanip/constants.hpp"
#include "mobmanip/sim/model_loader.hpp"

namespace mobmanip::sim {
namespace {

const std::string kUrdf = std::string(MOBMANIP_SOURCE_DIR) + "/urdf/rover.urdf";

const RoverModel& rover() {
  static const RoverModel model = load_rover_model(kUrdf);
  return model;
}

Frame random_frame(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  return Frame{q.toRotationMatrix(), Eigen::Vector3d(u(rng), u(rng), u(rng)) * 5.0};
}

Frame rot_z(double angle) {
  return Frame{Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero()};
}

void expect_frame_near(const Frame& a, const Frame& b, double tol, const std::string& what) {
  EXPECT_TRUE(a.rotation.isApprox(b.rotation, tol)) << what << "\n" << a.rotation << "\nvs\n" << b.rotation;
  EXPECT_LT((a.translation - b.translation).norm(), tol) << what;
}

int child_of(const RoverModel& m, const char* joint) {
  return m.joints[static_cast<std::size_t>(m.joint_index(joint))].child_link;
}

// ---- poses ------------------------------------------------------------------------------------------------

// The arm links and the tool placed by the tree agree with the DH chain derived from the same URDF: link i
// is DH frame i-1 turned by q_i about its z, the tool is DH frame 5, all behind arm_base and the base pose.
TEST(LinkTree, ArmPosesMatchTheDhChainAtRandomConfigurations) {
  const RoverModel& m = rover();
  const LinkTree tree(m);
  LinkTreeData data(tree);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    DhChain<5>::JointVector qa;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(tree.joint_count);
    for (int i = 0; i < 5; ++i) {
      std::uniform_real_distribution<double> u(m.arm.joint(i).lower, m.arm.joint(i).upper);
      qa[i] = u(rng);
      q[m.arm_joints[static_cast<std::size_t>(i)]] = qa[i];
    }
    const Frame base = random_frame(rng);
    forward_kinematics(tree, data, q, base);
    DhData<5> dh;
    m.arm.forward_kinematics(qa, dh);
    const Frame arm0 = base * m.arm_base;
    for (int i = 0; i < 5; ++i) {
      const int link = m.joints[static_cast<std::size_t>(m.arm_joints[static_cast<std::size_t>(i)])].child_link;
      expect_frame_near(data.pose[static_cast<std::size_t>(link)],
                        arm0 * dh.frames[static_cast<std::size_t>(i)] * rot_z(qa[i]), 1e-12,
                        "arm link " + std::to_string(i + 1));
    }
    expect_frame_near(data.pose[static_cast<std::size_t>(m.tool_link)], arm0 * dh.tool, 1e-12, "tool");
  }
}

TEST(LinkTree, ZeroConfigurationIsTheZeroVectorAndJointsAtZeroLeavePosesUnturned) {
  const RoverModel& m = rover();
  const LinkTree tree(m);
  LinkTreeData a(tree), b(tree);
  std::mt19937 rng(3);
  const Frame base = random_frame(rng);
  forward_kinematics(tree, a, base);
  forward_kinematics(tree, b, Eigen::VectorXd::Zero(tree.joint_count), base);
  for (int l = 0; l < tree.size(); ++l) {
    EXPECT_EQ(a.pose[static_cast<std::size_t>(l)].rotation, b.pose[static_cast<std::size_t>(l)].rotation);
    EXPECT_EQ(a.pose[static_cast<std::size_t>(l)].translation, b.pose[static_cast<std::size_t>(l)].translation);
  }
  // at zero, wheel 1's centre is the geometry's a ahead of wheel 2's, at the same y (body frame)
  const Frame& w1 = a.pose[static_cast<std::size_t>(child_of(m, "wheel_1_joint"))];
  const Frame& w2 = a.pose[static_cast<std::size_t>(child_of(m, "wheel_2_joint"))];
  const Eigen::Vector3d d = base.rotation.transpose() * (w1.translation - w2.translation);
  EXPECT_NEAR(d.x(), m.geometry.a, 1e-12);
  EXPECT_NEAR(d.y(), 0.0, 1e-12);
}

TEST(LinkTree, OrderPutsEveryParentFirstAndSubtreesHoldTheirDescendants) {
  const RoverModel& m = rover();
  const LinkTree tree(m);
  ASSERT_EQ(tree.order.size(), m.links.size());
  std::vector<int> seen(m.links.size(), 0);
  for (const int l : tree.order) {
    const int p = tree.nodes[static_cast<std::size_t>(l)].parent;
    if (p >= 0) {
      EXPECT_EQ(seen[static_cast<std::size_t>(p)], 1) << m.links[static_cast<std::size_t>(l)].name;
    }
    seen[static_cast<std::size_t>(l)] = 1;
  }
  // the left rocker carries the bogie, steer_1, and wheels 1-3: rocker, bogie, steer_1, steer_3, 3 wheels
  const std::vector<int> left = tree.subtree(m.link_index("rocker_left"));
  EXPECT_EQ(left.size(), 7u);
  EXPECT_EQ(left.front(), m.link_index("rocker_left"));
  for (const char* name : {"bogie_left", "steer_1", "steer_3", "wheel_1", "wheel_2", "wheel_3"}) {
    EXPECT_NE(std::find(left.begin(), left.end(), m.link_index(name)), left.end()) << name;
  }
  EXPECT_EQ(tree.subtree(0).size(), m.links.size());
  EXPECT_EQ(tree.subtree(m.tool_link), std::vector<int>{m.tool_link});
}

// ---- composites -------------------------------------------------------------------------------------------

/// Two links: the root (2 kg at its origin, diag(0.1, 0.2, 0.3)) and a child on joint `type` 1 m along the
/// root's x with axis `axis` (1 kg, com 0.5 m along its x, diag(0.01, 0.02, 0.03)).
RoverModel two_links(JointType type, const Eigen::Vector3d& axis) {
  RoverModel m;
  m.links.resize(2);
  m.links[0].name = "base_link";
  m.links[0].inertial.mass = 2.0;
  m.links[0].inertial.inertia = Eigen::Vector3d(0.1, 0.2, 0.3).asDiagonal();
  m.links[1].name = "arm";
  m.links[1].parent_joint = 0;
  m.links[1].inertial.mass = 1.0;
  m.links[1].inertial.com = Eigen::Vector3d(0.5, 0.0, 0.0);
  m.links[1].inertial.inertia = Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal();
  Joint j;
  j.name = "joint";
  j.type = type;
  j.parent_link = 0;
  j.child_link = 1;
  j.origin.translation = Eigen::Vector3d(1.0, 0.0, 0.0);
  j.axis = axis;
  m.joints.push_back(j);
  return m;
}

// q = 90 deg about z: the child's com at (1, 0.5, 0). By hand: com = (2 * 0 + 1 * (1, 0.5, 0)) / 3; the
// inertia is the two own inertias (the child's turned: diag(0.02, 0.01, 0.03)) plus the reduced mass
// 2/3 kg times (|r|^2 1 - r r^T), r = (1, 0.5, 0): xx 1/6, yy 2/3, zz 5/6, xy -1/3.
TEST(LinkTree, TwoLinkCompositeMatchesTheHandDerivedValues) {
  const RoverModel m = two_links(JointType::Revolute, Eigen::Vector3d::UnitZ());
  const LinkTree tree(m);
  LinkTreeData data(tree);
  forward_kinematics(tree, data, Eigen::VectorXd::Constant(1, 0.5 * kPi));
  const CompositeInertial c = composite_inertial(tree, data);
  EXPECT_DOUBLE_EQ(c.mass, 3.0);
  EXPECT_TRUE(c.com.isApprox(Eigen::Vector3d(1.0 / 3.0, 1.0 / 6.0, 0.0), 1e-14)) << c.com.transpose();
  Eigen::Matrix3d expected;
  expected << 0.1 + 0.02 + 1.0 / 6.0, -1.0 / 3.0, 0.0,  //
      -1.0 / 3.0, 0.2 + 0.01 + 2.0 / 3.0, 0.0,          //
      0.0, 0.0, 0.3 + 0.03 + 5.0 / 6.0;
  EXPECT_TRUE(c.inertia.isApprox(expected, 1e-14)) << c.inertia;
}

// A prismatic joint along x at q = 0.25 m: the child's com at 1.25 + 0.5 m, its inertia unturned.
TEST(LinkTree, PrismaticJointTranslatesAlongItsAxis) {
  const RoverModel m = two_links(JointType::Prismatic, Eigen::Vector3d(2.0, 0.0, 0.0));  // normalised
  const LinkTree tree(m);
  LinkTreeData data(tree);
  forward_kinematics(tree, data, Eigen::VectorXd::Constant(1, 0.25));
  EXPECT_TRUE(data.pose[1].translation.isApprox(Eigen::Vector3d(1.25, 0.0, 0.0), 1e-15));
  const CompositeInertial child = composite_inertial(tree, data.pose, tree.subtree(1));
  EXPECT_DOUBLE_EQ(child.mass, 1.0);
  EXPECT_TRUE(child.com.isApprox(Eigen::Vector3d(1.75, 0.0, 0.0), 1e-15));
  EXPECT_TRUE(child.inertia.isApprox(m.links[1].inertial.inertia, 1e-15));
}

TEST(LinkTree, EmptySetHasNoMass) {
  const LinkTree tree(rover());
  LinkTreeData data(tree);
  forward_kinematics(tree, data);
  const CompositeInertial c = composite_inertial(tree, data.pose, {});
  EXPECT_EQ(c.mass, 0.0);
  EXPECT_TRUE(c.com.isZero(0.0));
  EXPECT_TRUE(c.inertia.isZero(0.0));
}

// The rover at random q and base pose: the composite inertia moved to the world origin by the
// parallel-axis theorem equals the sum of every link's inertia about that origin, taken link by link.
TEST(LinkTree, CompositeInertiaObeysTheParallelAxisTheorem) {
  const RoverModel& m = rover();
  const LinkTree tree(m);
  LinkTreeData data(tree);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto about_origin = [](double mass, const Eigen::Vector3d& p) {
    return Eigen::Matrix3d(mass * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose()));
  };
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(tree.joint_count);
    for (int k = 0; k < tree.joint_count; ++k) q[k] = u(rng);
    forward_kinematics(tree, data, q, random_frame(rng));
    const CompositeInertial c = composite_inertial(tree, data);
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (std::size_t l = 0; l < m.links.size(); ++l) {
      const Inertial& in = m.links[l].inertial;
      const Frame& f = data.pose[l];
      sum +=
          f.rotation * in.inertia * f.rotation.transpose() + about_origin(in.mass, f.rotation * in.com + f.translation);
    }
    const Eigen::Matrix3d moved = c.inertia + about_origin(c.mass, c.com);
    EXPECT_TRUE(moved.isApprox(sum, 1e-12)) << moved << "\nvs\n" << sum;
    // and the composite of the parts (the base link, each child subtree) is the composite of the whole
    double mass = m.links[0].inertial.mass;
    Eigen::Vector3d moment = mass * (data.pose[0].rotation * m.links[0].inertial.com + data.pose[0].translation);
    for (const Joint& j : m.joints) {
      if (j.parent_link != 0) continue;
      const CompositeInertial part = composite_inertial(tree, data.pose, tree.subtree(j.child_link));
      mass += part.mass;
      moment += part.mass * part.com;
    }
    EXPECT_NEAR(mass, c.mass, 1e-12);
    EXPECT_TRUE((moment / mass).isApprox(c.com, 1e-12));
  }
}

// docs/robot.md: 28.9 kg; the centre of mass at the zero configuration (0.078451, 0, -0.009778) m.
TEST(LinkTree, RoverTotalsAreTheDocumentedOnes) {
  const RoverModel& m = rover();
  const LinkTree tree(m);
  LinkTreeData data(tree);
  forward_kinematics(tree, data);
  const CompositeInertial c = composite_inertial(tree, data);
  EXPECT_NEAR(tree.total_mass(), 28.9, 1e-12);
  EXPECT_NEAR(c.mass, 28.9, 1e-12);
  EXPECT_NEAR(c.com.x(), 0.078451, 1e-6);
  EXPECT_NEAR(c.com.y(), 0.0, 1e-12);
  EXPECT_NEAR(c.com.z(), -0.009778, 1e-6);
  EXPECT_EQ(m.total_mass, tree.total_mass());  // the loader's totals come from the tree
  EXPECT_EQ(m.com_zero, c.com);
}

}  // namespace
}  // namespace mobmanip::sim
