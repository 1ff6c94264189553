// Tests of stability.hpp: the force-angle measure on flat and tilted ground against hand-computed values,
// a COM outside the polygon, inertial force and moment at the tip-over boundary, hull ordering, statuses.
#include "mobmanip/stability.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mobmanip/detail/random.hpp"
#include "mobmanip/paper_arm.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"

namespace {

using Eigen::Vector3d;
using mobmanip::MassPoint;
using mobmanip::StabilityResult;
using mobmanip::StabilityStatus;

constexpr double kG = 9.81;

// The six wheel contacts of the default geometry (a = c = 0.4, b = 0.7) on flat ground z = 0.
std::array<Vector3d, 6> flat_contacts() {
  const mobmanip::RockerBogieGeometry g;
  std::array<Vector3d, 6> p;
  for (int i = 0; i < 6; ++i) p[i] = Vector3d(g.wheel_position(i).x(), g.wheel_position(i).y(), 0.0);
  return p;
}

bool right_side(const mobmanip::StabilityEdge& e) {
  return e.from >= 3 && e.to >= 3;
}  // wheels 4, 5, 6

TEST(Stability, FlatGroundSymmetricComKnownValue) {
  const double h = 0.5, m = 50.0;
  const StabilityResult r = mobmanip::force_angle_stability(flat_contacts(), MassPoint{m, Vector3d(0, 0, h)});
  ASSERT_EQ(r.status, StabilityStatus::Ok);
  EXPECT_EQ(r.edge_count, 4);  // middle wheels lie on the side edges
  for (int i = 0; i < r.edge_count; ++i) {
    const auto& e = r.edges[i];
    const bool side = std::fabs(e.axis.x()) > 0.5;
    const double w = side ? 0.35 : 0.4;
    EXPECT_NEAR(e.force_angle, std::atan(w / h), 1e-14) << i;
    EXPECT_NEAR(e.distance, w, 1e-14);
    EXPECT_NEAR(e.measure, std::atan(w / h) * w * m * kG, 1e-11);
  }
  EXPECT_NEAR(r.min_force_angle, std::atan(0.35 / h), 1e-14);
  EXPECT_NEAR(r.min_measure, std::atan(0.35 / h) * 0.35 * m * kG, 1e-11);
  EXPECT_GT(std::fabs(r.edges[r.weakest_edge].axis.x()), 0.5);  // a side edge
  EXPECT_FALSE(r.tipping());
}

TEST(Stability, TiltedGroundLowersTheDownhillEdgeByTheTilt) {
  const double h = 0.5, m = 50.0, roll = 0.2;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(roll, Vector3d::UnitX()).toRotationMatrix();  // left side up
  std::array<Vector3d, 6> p = flat_contacts();
  for (auto& q : p) q = R * q;
  const StabilityResult r = mobmanip::force_angle_stability(p, MassPoint{m, R * Vector3d(0, 0, h)});
  ASSERT_EQ(r.status, StabilityStatus::Ok);
  const double base = std::atan(0.35 / h), len = std::hypot(0.35, h);
  EXPECT_NEAR(r.min_force_angle, base - roll, 1e-14);
  const auto& weak = r.edges[r.weakest_edge];
  EXPECT_TRUE(right_side(weak));
  EXPECT_NEAR(weak.distance, len * std::sin(base - roll), 1e-14);
  EXPECT_NEAR(r.min_measure, (base - roll) * len * std::sin(base - roll) * m * kG, 1e-11);
  for (int i = 0; i < r.edge_count; ++i)
    if (r.edges[i].from < 3 && r.edges[i].to < 3) {
      EXPECT_NEAR(r.edges[i].force_angle, base + roll, 1e-14);
    }
  // past the tip angle atan(w / h) the measure turns negative
  const Eigen::Matrix3d steep = Eigen::AngleAxisd(base + 0.05, Vector3d::UnitX()).toRotationMatrix();
  std::array<Vector3d, 6> q = flat_contacts();
  for (auto& x : q) x = steep * x;
  const StabilityResult t = mobmanip::force_angle_stability(q, MassPoint{m, steep * Vector3d(0, 0, h)});
  EXPECT_NEAR(t.min_force_angle, -0.05, 1e-14);
  EXPECT_TRUE(t.tipping());
}

TEST(Stability, ComOutsideThePolygonIsNegative) {
  const StabilityResult r = mobmanip::force_angle_stability(flat_contacts(), MassPoint{30.0, Vector3d(0, 0.5, 0.3)});
  ASSERT_EQ(r.status, StabilityStatus::Ok);
  EXPECT_NEAR(r.min_force_angle, -std::atan(0.15 / 0.3), 1e-14);
  EXPECT_LT(r.min_measure, 0.0);
  EXPECT_TRUE(r.tipping());
  EXPECT_FALSE(right_side(r.edges[r.weakest_edge]));  // the left edge
}

TEST(Stability, CombinedCentreOfMassOfBodyAndArm) {
  const std::array<MassPoint, 2> parts{{{40.0, Vector3d(0, 0, 0.4)}, {10.0, Vector3d(0.3, 0, 0.8)}}};
  const MassPoint c = mobmanip::combined_center_of_mass(parts.data(), 2);
  EXPECT_DOUBLE_EQ(c.mass, 50.0);
  EXPECT_NEAR((c.position - Vector3d(0.06, 0, 0.48)).norm(), 0.0, 1e-15);
  const StabilityResult r = mobmanip::force_angle_stability(flat_contacts(), c);
  // the front edge is 0.4 - 0.06 ahead of the COM
  for (int i = 0; i < r.edge_count; ++i)
    if (r.edges[i].axis.y() > 0.5) {
      EXPECT_NEAR(r.edges[i].force_angle, std::atan(0.34 / 0.48), 1e-14);
    }
}

TEST(Stability, AccelerationTiltsTheNetForce) {
  const double m = 50.0, h = 0.5, acc = 2.0;
  // accelerating forward: the inertial force -m acc x at the COM loads the rear edge
  const StabilityResult r = mobmanip::force_angle_stability(flat_contacts(), MassPoint{m, Vector3d(0, 0, h)},
                                                            Vector3d(0, 0, -kG), Vector3d(-m * acc, 0, 0));
  ASSERT_EQ(r.status, StabilityStatus::Ok);
  for (int i = 0; i < r.edge_count; ++i)
    if (r.edges[i].axis.y() < -0.5) {
      EXPECT_NEAR(r.edges[i].force_angle, std::atan(0.4 / h) - std::atan(acc / kG), 1e-14);
    }
}

TEST(Stability, MomentThatBalancesGravityAboutAnAxisIsTheBoundary) {
  const double m = 50.0, h = 0.5;
  // gravity's moment about the right edge is m g 0.35 (restoring); an equal moment about +x cancels it
  const Vector3d tau(m * kG * 0.35, 0, 0);
  const StabilityResult r = mobmanip::force_angle_stability(flat_contacts(), MassPoint{m, Vector3d(0, 0, h)},
                                                            Vector3d(0, 0, -kG), Vector3d::Zero(), tau);
  ASSERT_EQ(r.status, StabilityStatus::Ok);
  EXPECT_TRUE(right_side(r.edges[r.weakest_edge]));
  EXPECT_NEAR(r.edges[r.weakest_edge].force_angle, 0.0, 1e-14);
  const StabilityResult more = mobmanip::force_angle_stability(flat_contacts(), MassPoint{m, Vector3d(0, 0, h)},
                                                               Vector3d(0, 0, -kG), Vector3d::Zero(), 1.1 * tau);
  EXPECT_TRUE(more.tipping());
}

TEST(Stability, HullIsCounterClockwiseWhateverTheInputOrder) {
  std::array<Vector3d, 7> p{{{0.0, 0.0, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 1, 0}, {-1, -1, 0}, {0.2, 0.3, 0}, {1, 0, 0}}};
  const StabilityResult r = mobmanip::force_angle_stability(p, MassPoint{1.0, Vector3d(0, 0, 1)});
  ASSERT_EQ(r.status, StabilityStatus::Ok);
  ASSERT_EQ(r.edge_count, 4);  // interior and collinear points dropped
  for (int i = 0; i < 4; ++i) {
    const Vector3d& a = r.edges[i].axis;
    const Vector3d& b = r.edges[(i + 1) % 4].axis;
    EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0.0);  // left turns only
    EXPECT_NEAR(r.edges[i].force_angle, std::atan(1.0), 1e-14);
  }
}

// The middle wheels of a flat rover lie on its side edges; placed anywhere in the world (turned, moved,
// scaled), rounding moves them off those edges by ~1e-16 of the coordinates, and they must still be dropped:
// the polygon is the four corners and the measure that of the rover at the origin.
TEST(Stability, MiddleContactsCollinearUpToRoundingAreDropped) {
  const std::array<Vector3d, 6> p0 = flat_contacts();
  mobmanip::detail::SplitMix64 rng(71);
  for (const double scale : {1e-3, 1.0, 1e3}) {
    const double h = 0.5 * scale, m = 50.0;
    const StabilityResult ref =
        mobmanip::force_angle_stability(std::array<Vector3d, 6>{{scale * p0[0], scale * p0[1], scale * p0[2],
                                                                 scale * p0[3], scale * p0[4], scale * p0[5]}},
                                        MassPoint{m, Vector3d(0, 0, h)});
    ASSERT_EQ(ref.edge_count, 4);
    for (int k = 0; k < 500; ++k) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vector3d::UnitZ()).toRotationMatrix();
      const Vector3d t(rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0), rng.uniform(-1.0, 1.0));
      std::array<Vector3d, 6> p;
      for (int i = 0; i < 6; ++i) p[i] = R * (scale * p0[i]) + scale * t;
      const StabilityResult r = mobmanip::force_angle_stability(p, MassPoint{m, R * Vector3d(0, 0, h) + scale * t});
      ASSERT_EQ(r.status, StabilityStatus::Ok);
      ASSERT_EQ(r.edge_count, 4) << "scale " << scale << ", case " << k;
      for (int i = 0; i < 4; ++i) {  // only corner wheels (1, 3, 4, 6: indices 0, 2, 3, 5) are vertices
        EXPECT_NE(r.edges[i].from, 1);
        EXPECT_NE(r.edges[i].from, 4);
      }
      EXPECT_NEAR(r.min_measure, ref.min_measure, 1e-9 * std::fabs(ref.min_measure));
      EXPECT_NEAR(r.min_force_angle, ref.min_force_angle, 1e-9);
    }
  }
}

// A middle contact off the edge by a physical amount (1e-6 of the edge, 0.8 um on this rover) is a vertex
// when outside and dropped when inside; three contacts collinear up to rounding are no polygon.
TEST(Stability, CollinearToleranceIsRelativeToTheEdge) {
  for (const double scale : {1e-3, 1.0, 1e3}) {
    std::array<Vector3d, 6> p = flat_contacts();
    for (auto& x : p) x *= scale;
    const double off = 1e-6 * 0.8 * scale;
    p[1].y() += off;  // left middle wheel pushed out
    p[4].y() += off;  // right middle wheel pushed in
    const StabilityResult r = mobmanip::force_angle_stability(p, MassPoint{1.0, Vector3d(0, 0, scale)});
    ASSERT_EQ(r.status, StabilityStatus::Ok);
    EXPECT_EQ(r.edge_count, 5) << scale;
    bool left_middle = false;
    for (int i = 0; i < r.edge_count; ++i) {
      left_middle = left_middle || r.edges[i].from == 1;
      EXPECT_NE(r.edges[i].from, 4);
    }
    EXPECT_TRUE(left_middle);
  }
  // three points on a line turned by 1 rad: collinear up to rounding
  const Vector3d d(std::cos(1.0), std::sin(1.0), 0.0);
  std::array<Vector3d, 3> line{{Vector3d(3, 4, 0), Vector3d(3, 4, 0) + 0.7 * d, Vector3d(3, 4, 0) + 1.3 * d}};
  EXPECT_EQ(mobmanip::force_angle_stability(line, MassPoint{1.0, Vector3d(3, 4, 1)}).status,
            StabilityStatus::DegenerateSupport);
}

TEST(Stability, DegenerateAndInvalidInputs) {
  std::array<Vector3d, 3> line{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}};
  EXPECT_EQ(mobmanip::force_angle_stability(line, MassPoint{1.0, Vector3d(0, 0, 1)}).status,
            StabilityStatus::DegenerateSupport);
  EXPECT_EQ(mobmanip::force_angle_stability(flat_contacts(), MassPoint{0.0, Vector3d(0, 0, 1)}).status,
            StabilityStatus::InvalidInput);
  EXPECT_EQ(mobmanip::force_angle_stability(flat_contacts(), MassPoint{1.0, Vector3d(0, std::nan(""), 1)}).status,
            StabilityStatus::InvalidInput);
  EXPECT_EQ(
      mobmanip::force_angle_stability(flat_contacts(), MassPoint{1.0, Vector3d(0, 0, 1)}, Vector3d::Zero()).status,
      StabilityStatus::ZeroForce);
  EXPECT_STREQ(mobmanip::to_string(StabilityStatus::DegenerateSupport), "degenerate_support");
}

TEST(ChainCenterOfMass, MatchesHandComputedStretchedArm) {
  // the paper's arm stretched along x at q = 0: link i's COM at the middle of its DH link, hand-placed
  const mobmanip::PaperArm arm;
  const auto& p = arm.parameters();
  std::array<mobmanip::MassPoint, 5> links;
  // in DH frame i the link from o_{i-1} to o_i lies along -x_i (a_i) or -z_{i-1} (d_i): put each COM at
  // the middle of that segment, expressed in frame i
  links[0] = {2.0, Eigen::Vector3d(0.0, -0.5 * p.l1, 0.0)};  // frame 1: z0 = y1 at q = 0
  links[1] = {1.5, Eigen::Vector3d(-0.5 * p.l2, 0.0, 0.0)};
  links[2] = {1.0, Eigen::Vector3d(-0.5 * p.l3, 0.0, 0.0)};
  links[3] = {0.5, Eigen::Vector3d(-0.5 * p.l4, 0.0, 0.0)};
  links[4] = {0.2, Eigen::Vector3d(0.0, 0.0, -0.5 * p.l5)};
  const mobmanip::MassPoint body{20.0, Eigen::Vector3d(-0.1, 0.0, -0.2)};
  const auto com = mobmanip::chain_center_of_mass(arm.chain(), mobmanip::PaperArm::JointVector::Zero(), links, body);
  // world positions at q = 0: (0,0,l1/2), (l2/2,0,l1), (l2+l3/2,0,l1), (l2+l3+l4/2,0,l1), (l2+l3+l4,0,l1+l5/2)
  const double x = (1.5 * 0.5 * p.l2 + 1.0 * (p.l2 + 0.5 * p.l3) + 0.5 * (p.l2 + p.l3 + 0.5 * p.l4) +
                    0.2 * (p.l2 + p.l3 + p.l4) + 20.0 * -0.1) /
                   25.2;
  const double z = (2.0 * 0.5 * p.l1 + (1.5 + 1.0 + 0.5) * p.l1 + 0.2 * (p.l1 + 0.5 * p.l5) + 20.0 * -0.2) / 25.2;
  EXPECT_NEAR(com.mass, 25.2, 1e-12);
  EXPECT_LT((com.position - Eigen::Vector3d(x, 0.0, z)).norm(), 1e-12);
}

TEST(ChainCenterOfMass, ReachingOutLowersTheMarginOverThatEdge) {
  // a 30 kg rover on flat ground: extending a 5 kg arm forward moves the COM towards the front edge
  const mobmanip::PaperArm arm;
  std::array<mobmanip::MassPoint, 5> links;
  for (auto& l : links) l = {1.0, Eigen::Vector3d::Zero()};
  const mobmanip::MassPoint body{25.0, Eigen::Vector3d(0.0, 0.0, 0.3)};
  std::array<Eigen::Vector3d, 4> contacts{Eigen::Vector3d(0.4, 0.35, 0), Eigen::Vector3d(-0.4, 0.35, 0),
                                          Eigen::Vector3d(-0.4, -0.35, 0), Eigen::Vector3d(0.4, -0.35, 0)};
  mobmanip::PaperArm::JointVector stowed, reaching;
  stowed << 0.0, 2.0, -2.5, 0.5, 0.0;    // folded back over the body
  reaching << 0.0, -0.3, 0.0, 0.0, 0.0;  // stretched forward and down
  const auto a =
      mobmanip::force_angle_stability(contacts, mobmanip::chain_center_of_mass(arm.chain(), stowed, links, body));
  const auto b =
      mobmanip::force_angle_stability(contacts, mobmanip::chain_center_of_mass(arm.chain(), reaching, links, body));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT(b.min_measure, a.min_measure);
}

}  // namespace
