// Tests of load_rover_model() against urdf/rover.urdf and docs/robot.md, and of its input errors.
#include "mobmanip/sim/model_loader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

#include "mobmanip/paper_arm.hpp"
#include "mobmanip/sim/error.hpp"
#include "urdf_test_util.hpp"

namespace mobmanip::sim {
namespace {

namespace fs = std::filesystem;

const std::string kSourceDir = MOBMANIP_SOURCE_DIR;
const std::string kUrdf = kSourceDir + "/urdf/rover.urdf";

const RoverModel& rover() {
  static const RoverModel model = load_rover_model(kUrdf);
  return model;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

using test::pose_through_tree;

// ---- the arm ----------------------------------------------------------------------------------------------

TEST(ModelLoader, ArmFkThroughUrdfTreeEqualsTable1) {
  const RoverModel& m = rover();
  const PaperArm paper;  // Table 1 with l1..l5 = 0.15 0.35 0.30 0.08 0.12
  const DhChain<5> table1 = PaperArm::make_chain(PaperArmParameters{});
  // documented in docs/robot.md: DH frame 0 on the deck at (0.20, 0, 0.13), axes of base_link
  Eigen::Isometry3d arm_base = Eigen::Isometry3d::Identity();
  arm_base.translation() = Eigen::Vector3d(0.20, 0.0, 0.13);
  EXPECT_TRUE(m.arm_base.isometry().isApprox(arm_base, 1e-12));

  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> angle(-2.6, 2.6);
  for (int trial = 0; trial < 500; ++trial) {
    PaperArm::JointVector q;
    std::map<int, double> by_joint;
    for (int i = 0; i < 5; ++i) {
      q[i] = angle(rng);
      by_joint[m.arm_joints[static_cast<std::size_t>(i)]] = q[i];
    }
    const Eigen::Isometry3d through_tree = pose_through_tree(m, m.tool_link, by_joint);
    const Eigen::Isometry3d closed_form = arm_base * paper.tool_pose(q).isometry();
    const Eigen::Isometry3d dh = arm_base * table1.tool_pose(q).isometry();
    const Eigen::Isometry3d derived = m.arm_base.isometry() * m.arm.tool_pose(q).isometry();
    ASSERT_LT((through_tree.matrix() - closed_form.matrix()).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    ASSERT_LT((through_tree.matrix() - dh.matrix()).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    ASSERT_LT((derived.matrix() - dh.matrix()).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

TEST(ModelLoader, ArmRowsAreTable1) {
  const RoverModel& m = rover();
  constexpr double kHalfPi = 1.57079632679489661923;
  const double d[5] = {0.15, 0, 0, 0, 0.12}, a[5] = {0, 0.35, 0.30, 0.08, 0}, alpha[5] = {kHalfPi, 0, 0, -kHalfPi, 0};
  const double velocity[5] = {1.5, 1.5, 1.5, 2.0, 2.0};
  for (int i = 0; i < 5; ++i) {
    const DhJoint& row = m.arm.joint(i);
    EXPECT_NEAR(row.theta, 0.0, 1e-12) << i;
    EXPECT_NEAR(row.d, d[i], 1e-12) << i;
    EXPECT_NEAR(row.a, a[i], 1e-12) << i;
    EXPECT_NEAR(row.alpha, alpha[i], 1e-12) << i;
    EXPECT_DOUBLE_EQ(row.lower, -2.6) << i;
    EXPECT_DOUBLE_EQ(row.upper, 2.6) << i;
    EXPECT_DOUBLE_EQ(row.max_velocity, velocity[i]) << i;
  }
}

// ---- geometry and conventions -----------------------------------------------------------------------------

TEST(ModelLoader, DerivedGeometryEqualsDocumentedNumbers) {
  const RockerBogieGeometry& g = rover().geometry;
  EXPECT_NEAR(g.a, 0.40, 1e-12);
  EXPECT_NEAR(g.b, 0.70, 1e-12);
  EXPECT_NEAR(g.c, 0.38, 1e-12);
  for (double r : g.wheel_radius) EXPECT_DOUBLE_EQ(r, 0.10);
  EXPECT_DOUBLE_EQ(g.steer_min, -1.2);
  EXPECT_DOUBLE_EQ(g.steer_max, 1.2);
  // the wheel centres through the tree at zero: Table 2 layout, 0.25 m below the base_link origin
  const double x[6] = {0.40, 0.0, -0.38, -0.38, 0.0, 0.40}, y[6] = {0.35, 0.35, 0.35, -0.35, -0.35, -0.35};
  for (std::size_t i = 0; i < 6; ++i) {
    const int wheel = rover().joints[static_cast<std::size_t>(rover().wheel_joints[i])].child_link;
    const Eigen::Vector3d c = pose_through_tree(rover(), wheel, {}).translation();
    EXPECT_TRUE(c.isApprox(Eigen::Vector3d(x[i], y[i], -0.25), 1e-12)) << "wheel " << i + 1 << ": " << c.transpose();
    EXPECT_NEAR(c.x(), g.wheel_position(static_cast<int>(i)).x(), 1e-12);
    EXPECT_NEAR(c.y(), g.wheel_position(static_cast<int>(i)).y(), 1e-12);
  }
}

TEST(ModelLoader, PivotsGiveTheDocumentedClimbingLayout) {
  const RoverModel& m = rover();
  // rocker pivot 0.05 m ahead of the middle axle, 0.25 m above the wheel centres; bogie pivot midway
  // between the middle and front axles, 0.12 m above them
  const Eigen::Vector3d rocker = pose_through_tree(m, m.joints[m.rocker_joints[kLeft]].child_link, {}).translation();
  const Eigen::Vector3d bogie = pose_through_tree(m, m.joints[m.bogie_joints[kLeft]].child_link, {}).translation();
  EXPECT_TRUE(rocker.isApprox(Eigen::Vector3d(0.05, 0.27, 0.0), 1e-12)) << rocker.transpose();
  EXPECT_TRUE(bogie.isApprox(Eigen::Vector3d(0.20, 0.27, -0.13), 1e-12)) << bogie.transpose();
}

TEST(ModelLoader, ContractNamesArePresent) {
  const RoverModel& m = rover();
  for (const char* name :
       {"base_link",  "rocker_left", "rocker_right", "bogie_left", "bogie_right", "steer_1", "steer_3", "steer_4",
        "steer_6",    "wheel_1",     "wheel_2",      "wheel_3",    "wheel_4",     "wheel_5", "wheel_6", "arm_base",
        "arm_link_1", "arm_link_2",  "arm_link_3",   "arm_link_4", "arm_link_5",  "tool"})
    EXPECT_GE(m.link_index(name), 0) << name;
  const std::map<std::string, JointType> joints = {{"rocker_left_joint", JointType::Revolute},
                                                   {"rocker_right_joint", JointType::Revolute},
                                                   {"bogie_left_joint", JointType::Revolute},
                                                   {"bogie_right_joint", JointType::Revolute},
                                                   {"steer_1_joint", JointType::Revolute},
                                                   {"steer_3_joint", JointType::Revolute},
                                                   {"steer_4_joint", JointType::Revolute},
                                                   {"steer_6_joint", JointType::Revolute},
                                                   {"wheel_1_joint", JointType::Continuous},
                                                   {"wheel_2_joint", JointType::Continuous},
                                                   {"wheel_3_joint", JointType::Continuous},
                                                   {"wheel_4_joint", JointType::Continuous},
                                                   {"wheel_5_joint", JointType::Continuous},
                                                   {"wheel_6_joint", JointType::Continuous},
                                                   {"arm_mount_joint", JointType::Fixed},
                                                   {"arm_joint_1", JointType::Revolute},
                                                   {"arm_joint_2", JointType::Revolute},
                                                   {"arm_joint_3", JointType::Revolute},
                                                   {"arm_joint_4", JointType::Revolute},
                                                   {"arm_joint_5", JointType::Revolute},
                                                   {"tool_joint", JointType::Fixed}};
  for (const auto& [name, type] : joints) {
    const int j = m.joint_index(name);
    ASSERT_GE(j, 0) << name;
    EXPECT_EQ(m.joints[static_cast<std::size_t>(j)].type, type) << name;
  }
  EXPECT_EQ(m.tool_link, m.link_index("tool"));
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(m.arm_joints[i], m.joint_index("arm_joint_" + std::to_string(i + 1)));
  EXPECT_EQ(m.bogie_joints[kLeft], m.joint_index("bogie_left_joint"));
  EXPECT_EQ(m.bogie_joints[kRight], m.joint_index("bogie_right_joint"));
  EXPECT_EQ(m.urdf_path, kUrdf);
}

TEST(ModelLoader, JointConventions) {
  const RoverModel& m = rover();
  ASSERT_FALSE(m.links.empty());
  EXPECT_EQ(m.links[0].name, "base_link");
  EXPECT_EQ(m.links[0].parent_joint, -1);
  EXPECT_EQ(m.links.size(), 22u);
  EXPECT_EQ(m.joints.size(), 21u);
  for (std::size_t k = 0; k < m.joints.size(); ++k) {
    const Joint& j = m.joints[k];
    EXPECT_LT(j.parent_link, j.child_link) << j.name << ": links are not in topological order";
    EXPECT_EQ(m.links[static_cast<std::size_t>(j.child_link)].parent_joint, static_cast<int>(k)) << j.name;
  }
  // the differential
  const Joint& right = m.joints[static_cast<std::size_t>(m.rocker_joints[kRight])];
  EXPECT_EQ(right.name, "rocker_right_joint");
  EXPECT_EQ(right.mimic_joint, m.rocker_joints[kLeft]);
  EXPECT_EQ(right.mimic_multiplier, -1.0);
  // a positive wheel rate drives forward: with the axis a, rolling without slip on the contact point
  // (0, 0, -r) below the centre needs v_centre = -(a x (0, 0, -r)) = (+r, 0, 0) per rad/s
  for (std::size_t i = 0; i < 6; ++i) {
    const Joint& w = m.joints[static_cast<std::size_t>(m.wheel_joints[i])];
    EXPECT_EQ(w.name, "wheel_" + std::to_string(i + 1) + "_joint");
    EXPECT_EQ(w.type, JointType::Continuous);
    EXPECT_GT(w.effort, 0.0);
    EXPECT_GT(w.velocity, 0.0);
    const Eigen::Vector3d axis = pose_through_tree(m, w.child_link, {}).linear() * w.axis;
    const double r = m.geometry.wheel_radius[i];
    const Eigen::Vector3d v_centre = -axis.cross(Eigen::Vector3d(0, 0, -r));
    EXPECT_TRUE(v_centre.isApprox(Eigen::Vector3d(r, 0, 0), 1e-12)) << w.name << ": " << v_centre.transpose();
    const bool steerable = i == 0 || i == 2 || i == 3 || i == 5;
    EXPECT_EQ(m.steer_joints[i] >= 0, steerable) << i;
    if (steerable) {
      const Joint& s = m.joints[static_cast<std::size_t>(m.steer_joints[i])];
      EXPECT_EQ(s.name, "steer_" + std::to_string(i + 1) + "_joint");
      EXPECT_EQ(s.type, JointType::Revolute);
      EXPECT_TRUE((pose_through_tree(m, s.child_link, {}).linear() * s.axis).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
      // the steering axis passes through the wheel centre: steering does not move the contact point
      const Eigen::Vector3d axis_point = pose_through_tree(m, s.child_link, {}).translation();
      const Eigen::Vector3d centre = pose_through_tree(m, w.child_link, {}).translation();
      EXPECT_NEAR((axis_point - centre).head<2>().norm(), 0.0, 1e-12) << s.name;
      // steered by gamma > 0 (to the left), the wheel rolls along +(cos gamma, sin gamma)
      const double gamma = 0.7;
      const Eigen::Isometry3d steered = pose_through_tree(m, w.child_link, {{m.steer_joints[i], gamma}});
      const Eigen::Vector3d rolling = -(steered.linear() * w.axis).cross(Eigen::Vector3d(0, 0, -1.0));
      EXPECT_TRUE(rolling.isApprox(Eigen::Vector3d(std::cos(gamma), std::sin(gamma), 0), 1e-12)) << rolling.transpose();
      EXPECT_TRUE(steered.translation().isApprox(centre, 1e-12)) << s.name << ": steering moved the wheel centre";
    }
  }
  for (const Joint& j : m.joints) {
    if (j.type == JointType::Revolute) {
      EXPECT_LT(j.lower, j.upper) << j.name;
      EXPECT_GT(j.effort, 0.0) << j.name;
      EXPECT_GT(j.velocity, 0.0) << j.name;
    }
  }
}

/// An oriented box in base_link: centre, axes (columns), half extents.
struct Obb {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;
  Eigen::Vector3d half;
};

/// True when the boxes overlap by more than `margin` (separating-axis test over the 15 candidate axes).
bool overlap(const Obb& a, const Obb& b, double margin) {
  std::vector<Eigen::Vector3d> candidates;
  for (int i = 0; i < 3; ++i) {
    candidates.push_back(a.axes.col(i));
    candidates.push_back(b.axes.col(i));
    for (int j = 0; j < 3; ++j) candidates.push_back(a.axes.col(i).cross(b.axes.col(j)));
  }
  for (const Eigen::Vector3d& axis : candidates) {
    if (axis.norm() < 1e-9) continue;
    const Eigen::Vector3d l = axis.normalized();
    const double ra = (a.axes.transpose() * l).cwiseAbs().dot(a.half);
    const double rb = (b.axes.transpose() * l).cwiseAbs().dot(b.half);
    if (std::fabs((b.centre - a.centre).dot(l)) > ra + rb - margin) return false;
  }
  return true;
}

TEST(ModelLoader, CollisionShapesOfUnjointedLinksDoNotOverlapAtZero) {
  // the simulator starts from the zero configuration: only parent-child pairs (which share a pivot)
  // may touch; a cylinder is taken as its bounding box, which can only make the test stricter
  const RoverModel& m = rover();
  std::vector<std::vector<Obb>> boxes(m.links.size());
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const Eigen::Isometry3d pose = pose_through_tree(m, static_cast<int>(l), {});
    for (const Geometry& g : m.links[l].collisions) {
      const Eigen::Isometry3d t = pose * g.origin.isometry();
      const Eigen::Vector3d half = g.type == GeometryType::Box ? Eigen::Vector3d(0.5 * g.box_size)
                                                               : Eigen::Vector3d(g.radius, g.radius, 0.5 * g.length);
      boxes[l].push_back(Obb{t.translation(), t.linear(), half});
    }
  }
  for (std::size_t a = 0; a < m.links.size(); ++a) {
    for (std::size_t b = a + 1; b < m.links.size(); ++b) {
      const int ja = m.links[a].parent_joint, jb = m.links[b].parent_joint;
      const bool jointed = (jb >= 0 && m.joints[static_cast<std::size_t>(jb)].parent_link == static_cast<int>(a)) ||
                           (ja >= 0 && m.joints[static_cast<std::size_t>(ja)].parent_link == static_cast<int>(b));
      if (jointed) continue;
      for (const Obb& x : boxes[a])
        for (const Obb& y : boxes[b])
          EXPECT_FALSE(overlap(x, y, 1e-6)) << m.links[a].name << " and " << m.links[b].name;
    }
  }
}

// ---- meshes ---------------------------------------------------------------------------------------------

TEST(ModelLoader, EveryMeshLoadsWithTrianglesAndUnitNormals) {
  const RoverModel& m = rover();
  EXPECT_EQ(m.meshes.size(), 14u);  // every file in meshes/ once
  for (const Mesh& mesh : m.meshes) {
    SCOPED_TRACE(mesh.path);
    EXPECT_TRUE(fs::is_regular_file(mesh.path));
    ASSERT_FALSE(mesh.indices.empty());
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
    for (std::uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
    for (const Eigen::Vector3f& n : mesh.normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-5f);
    // outward winding: the normals agree with the triangles' own orientation
    int agree = 0, triangles = 0;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3, ++triangles) {
      const Eigen::Vector3f& p0 = mesh.vertices[mesh.indices[t]];
      const Eigen::Vector3f face =
          (mesh.vertices[mesh.indices[t + 1]] - p0).cross(mesh.vertices[mesh.indices[t + 2]] - p0);
      if (face.dot(mesh.normals[mesh.indices[t]]) > 0.0f) ++agree;
    }
    EXPECT_EQ(agree, triangles);
  }
  for (const Link& l : m.links) {
    EXPECT_FALSE(l.visuals.empty()) << l.name;
    EXPECT_FALSE(l.collisions.empty()) << l.name;
    for (const Geometry& v : l.visuals) {
      ASSERT_EQ(v.type, GeometryType::Mesh) << l.name;
      ASSERT_GE(v.mesh, 0);
      ASSERT_LT(v.mesh, static_cast<int>(m.meshes.size()));
    }
    for (const Geometry& c : l.collisions)
      EXPECT_TRUE(c.type == (l.name.rfind("wheel_", 0) == 0 ? GeometryType::Cylinder : GeometryType::Box)) << l.name;
  }
  // units are metres: the wheel mesh's grouser tips are at the wheel radius, 0.10 m from the axle
  const Link& wheel =
      m.links[static_cast<std::size_t>(m.joints[static_cast<std::size_t>(m.wheel_joints[0])].child_link)];
  const Mesh& w = m.meshes[static_cast<std::size_t>(wheel.visuals[0].mesh)];
  float outer = 0.0f, half_width = 0.0f;
  for (const Eigen::Vector3f& p : w.vertices) {
    outer = std::max(outer, std::hypot(p.x(), p.z()));
    half_width = std::max(half_width, std::fabs(p.y()));
  }
  EXPECT_NEAR(outer, 0.10f, 1e-3f);
  EXPECT_NEAR(half_width, 0.05f, 1e-6f);  // the hub is 0.10 m wide
}

// ---- mass properties ---------------------------------------------------------------------------------------

TEST(ModelLoader, TotalMassAndComAsDocumented) {
  const RoverModel& m = rover();
  // docs/robot.md, the mass table
  const std::map<std::string, double> documented = {
      {"base_link", 12.0}, {"rocker_left", 1.5}, {"rocker_right", 1.5}, {"bogie_left", 0.8}, {"bogie_right", 0.8},
      {"steer_1", 0.4},    {"steer_3", 0.4},     {"steer_4", 0.4},      {"steer_6", 0.4},    {"wheel_1", 1.0},
      {"wheel_2", 1.0},    {"wheel_3", 1.0},     {"wheel_4", 1.0},      {"wheel_5", 1.0},    {"wheel_6", 1.0},
      {"arm_base", 0.8},   {"arm_link_1", 1.0},  {"arm_link_2", 1.2},   {"arm_link_3", 0.9}, {"arm_link_4", 0.4},
      {"arm_link_5", 0.3}, {"tool", 0.1}};
  double documented_total = 0.0;
  for (const auto& [name, mass] : documented) documented_total += mass;
  EXPECT_NEAR(documented_total, 28.9, 1e-12);
  EXPECT_NEAR(m.total_mass, documented_total, 1e-12);

  double total = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Link& l : m.links) {
    ASSERT_TRUE(documented.count(l.name)) << l.name;
    EXPECT_DOUBLE_EQ(l.inertial.mass, documented.at(l.name)) << l.name;
    total += l.inertial.mass;
    moment += l.inertial.mass * (pose_through_tree(m, m.link_index(l.name), {}) * l.inertial.com);
    // physically valid inertia: symmetric, positive definite, triangle inequality
    const Eigen::Matrix3d& inertia = l.inertial.inertia;
    EXPECT_TRUE(inertia.isApprox(inertia.transpose(), 1e-15)) << l.name;
    const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
    EXPECT_GT(p[0], 0.0) << l.name;
    EXPECT_GE(p[0] + p[1], p[2]) << l.name;
  }
  EXPECT_NEAR(total, m.total_mass, 1e-12);
  EXPECT_TRUE((moment / total).isApprox(m.com_zero, 1e-12));
  // docs/robot.md: COM at the zero configuration (arm stretched forward), body frame, to 1e-6 m
  EXPECT_NEAR(m.com_zero.x(), 0.078451, 1e-6);
  EXPECT_NEAR(m.com_zero.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.com_zero.z(), -0.009778, 1e-6);
}

TEST(ModelLoader, WheelInertiaIsTheSolidCylinderOfItsCollisionShape) {
  const RoverModel& m = rover();
  const Link& w = m.links[static_cast<std::size_t>(m.link_index("wheel_2"))];
  const double mass = 1.0, r = 0.10, h = 0.08;
  EXPECT_NEAR(w.inertial.inertia(1, 1), 0.5 * mass * r * r, 1e-12);                // about the axle (y)
  EXPECT_NEAR(w.inertial.inertia(0, 0), mass * (3 * r * r + h * h) / 12.0, 1e-9);  // the rounded 1e-10
  EXPECT_NEAR(w.inertial.inertia(2, 2), mass * (3 * r * r + h * h) / 12.0, 1e-9);
}

// ---- the file as other tools see it ----------------------------------------------------------------------

TEST(ModelLoader, CheckUrdfAcceptsTheFile) {
  if (std::system("command -v check_urdf > /dev/null 2>&1") != 0) GTEST_SKIP() << "check_urdf is not installed";
  const std::string command = "check_urdf '" + kUrdf + "' > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

TEST(ModelLoader, CommittedUrdfAndMeshesAreWhatTheGeneratorWrites) {
  if (std::system("command -v python3 > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 is not installed";
  const fs::path out = fs::temp_directory_path() / ("mobmanip_meshes_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command =
      "python3 '" + kSourceDir + "/scripts/generate_rover.py' paper --quiet --out '" + out.string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  EXPECT_TRUE(read_file((out / "urdf" / "rover.urdf").string()) == read_file(kUrdf)) << kUrdf << " differs";
  int files = 0;
  for (const auto& e : fs::directory_iterator(out / "meshes")) {
    ++files;
    const std::string committed = kSourceDir + "/meshes/" + e.path().filename().string();
    EXPECT_TRUE(read_file(e.path().string()) == read_file(committed))
        << committed << " differs from the script's output";
  }
  EXPECT_EQ(files, 14);
  fs::remove_all(out);
}

// ---- mesh path forms -------------------------------------------------------------------------------------

using ModelLoaderFiles = test::UrdfFileTest;

TEST_F(ModelLoaderFiles, AbsoluteFileAndPackagePathsResolve) {
  EXPECT_EQ(load_error(absolute_, "absolute.urdf"), "");
  EXPECT_EQ(load_error(replace_all(text_, "\"../meshes/", "\"file://" + kSourceDir + "/meshes/"), "file.urdf"), "");
  // package://mobmanip/ is the folder above the URDF's folder
  fs::create_directories(dir_ / "share" / "meshes");
  for (const auto& e : fs::directory_iterator(kSourceDir + "/meshes"))  // the paper rover's (not meshes/NAME/)
    if (e.is_regular_file()) fs::copy_file(e.path(), dir_ / "share" / "meshes" / e.path().filename());
  const std::string package = replace_all(text_, "\"../meshes/", "\"package://mobmanip/meshes/");
  EXPECT_EQ(load_error(package, "share/urdf/rover.urdf"), "");
  const RoverModel m = load_rover_model(path_);
  ASSERT_FALSE(m.meshes.empty());
  EXPECT_EQ(fs::path(m.meshes[0].path).parent_path(), (dir_ / "share" / "meshes").lexically_normal());
}

// ---- bad input: one clear error naming the file and the element -------------------------------------------

TEST_F(ModelLoaderFiles, MissingMeshFile) {
  const std::string broken = replace_once(absolute_, "meshes/bogie_right.ply", "meshes/bogie_gone.ply");
  expect_error(load_error(broken), line_of(broken, "bogie_gone.ply"),
               {"link 'bogie_right'", "bogie_gone.ply", "not found"});
}

TEST_F(ModelLoaderFiles, LinkWithTwoParents) {
  const std::string broken = replace_once(absolute_, "<child link=\"bogie_right\"/>", "<child link=\"bogie_left\"/>");
  expect_error(load_error(broken), line_of(broken, "<joint name=\"bogie_right_joint\""),
               {"joint 'bogie_right_joint'", "link 'bogie_left'", "two parent joints"});
}

TEST_F(ModelLoaderFiles, JointCycle) {
  // arm_base hangs on tool instead of base_link: arm_base -> ... -> tool -> arm_base
  const std::string from = "<parent link=\"base_link\"/>\n    <child link=\"arm_base\"/>";
  const std::string broken = replace_once(absolute_, from, "<parent link=\"tool\"/>\n    <child link=\"arm_base\"/>");
  expect_error(load_error(broken), line_of(broken, "<joint name=\"arm_mount_joint\""),
               {"joint 'arm_mount_joint'", "cycle"});
}

TEST_F(ModelLoaderFiles, UnknownChildLink) {
  const std::string broken = replace_once(absolute_, "<child link=\"wheel_5\"/>", "<child link=\"wheel_7\"/>");
  expect_error(load_error(broken), line_of(broken, "<child link=\"wheel_7\"/>"),
               {"joint 'wheel_5_joint'", "unknown child link 'wheel_7'"});
}

TEST_F(ModelLoaderFiles, NonPositiveDefiniteInertia) {
  const std::string broken = replace_once(absolute_, "ixx=\"0.2192\"", "ixx=\"-0.2192\"");
  expect_error(load_error(broken), line_of(broken, "ixx=\"-0.2192\""), {"link 'base_link'", "not positive definite"});
}

TEST_F(ModelLoaderFiles, InertiaViolatingTheTriangleInequality) {
  const std::string broken = replace_once(absolute_, "ixx=\"0.2192\" ixy=\"0\" ixz=\"0\" iyy=\"0.5156\"",
                                          "ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\"");
  expect_error(load_error(broken), line_of(broken, "ixx=\"0.1\""), {"link 'base_link'", "triangle inequality"});
}

TEST_F(ModelLoaderFiles, NonPositiveMass) {
  const std::string broken = replace_once(absolute_, "<mass value=\"12\"/>", "<mass value=\"0\"/>");
  expect_error(load_error(broken), line_of(broken, "<mass value=\"0\"/>"),
               {"link 'base_link'", "mass must be positive"});
}

TEST_F(ModelLoaderFiles, NonFiniteNumber) {
  const std::string from = "<origin xyz=\"-0.2 0.08 -0.12\" rpy=\"0 0 0\"/>";
  const std::string broken = replace_once(absolute_, from, "<origin xyz=\"-0.2 nan -0.12\" rpy=\"0 0 0\"/>");
  expect_error(load_error(broken), line_of(broken, "nan"), {"joint 'wheel_2_joint'", "<origin>", "finite"});
}

// A joint renamed in its definition (and in the <mimic> naming it) but not in <mobmanip_rover>: the error
// names the role's line.
TEST_F(ModelLoaderFiles, MissingRoleJoints) {
  for (const std::string name :
       {"wheel_4_joint", "steer_6_joint", "rocker_left_joint", "bogie_right_joint", "arm_joint_3"}) {
    SCOPED_TRACE(name);
    std::string broken = replace_once(absolute_, "<joint name=\"" + name + "\"", "<joint name=\"renamed\"");
    broken = replace_all(broken, "<mimic joint=\"" + name + "\"", "<mimic joint=\"renamed\"");
    expect_error(load_error(broken), line_of(broken, "\"" + name + "\""), {"missing joint '" + name + "'"});
  }
}

TEST_F(ModelLoaderFiles, ArmNotInDhForm) {
  // an offset along y of frame 2 cannot be written as a DH row
  const std::string from = "<origin xyz=\"0.35 0 0\" rpy=\"0 0 0\"/>";
  const std::string broken = replace_once(absolute_, from, "<origin xyz=\"0.35 0.01 0\" rpy=\"0 0 0\"/>");
  expect_error(load_error(broken), line_of(broken, "<joint name=\"arm_joint_3\""), {"joint 'arm_joint_3'", "DH form"});
}

TEST_F(ModelLoaderFiles, RightRockerWithoutTheDifferential) {
  const std::string broken =
      replace_once(absolute_, "<mimic joint=\"rocker_left_joint\" multiplier=\"-1\" offset=\"0\"/>", "");
  expect_error(load_error(broken), line_of(broken, "<joint name=\"rocker_right_joint\""),
               {"rocker_right_joint", "mimic"});
}

TEST_F(ModelLoaderFiles, RevoluteJointWithoutLimits) {
  // urdfdom itself rejects this one; the error still points at the joint
  const std::string from = "<limit lower=\"-1.2\" upper=\"1.2\" effort=\"20\" velocity=\"2\"/>";
  const std::string broken = replace_once(absolute_, from, "");
  expect_error(load_error(broken), line_of(broken, "<joint name=\"steer_1_joint\""), {"steer_1_joint", "limits"});
}

TEST_F(ModelLoaderFiles, MalformedXml) {
  // the <link name="wheel_3"> element is never closed
  const std::string from = "<link name=\"wheel_3\">";
  const std::string broken =
      replace_once(absolute_, "  </link>\n\n  <link name=\"wheel_4\">", "\n  <link name=\"wheel_4\">");
  const std::string message = load_error(broken);
  EXPECT_NE(message.find("malformed XML"), std::string::npos) << message;
  EXPECT_NE(message.find("element <link>"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind(path_ + ":", 0), 0u) << message;
  EXPECT_GE(std::atoi(message.c_str() + path_.size() + 1), line_of(broken, from)) << message;
}

// ---- the limits ODE can take (model_loader.hpp, docs/robot.md "Loading") ----------------------------------

TEST_F(ModelLoaderFiles, SizesMeshScalesAndOriginsBeyondTheLimits) {
  const std::string box = "<box size=\"0.7 0.44 0.16\"/>";
  const std::string wheel = "<cylinder radius=\"0.1\" length=\"0.08\"/>";
  const std::string body = "meshes/body.ply\"/>";
  struct Case {
    std::string from, to;  // the edit of the URDF; the error is on the line of `to`
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases = {
      // a box of 1e300 used to pass, and later abort ODE
      {box, "<box size=\"1e300 0.44 0.16\"/>", {"link 'base_link'", "<box> size 1e+300 0.44 0.16", "[1e-06, 10000] m"}},
      {box, "<box size=\"0.7 1e-7 0.16\"/>", {"link 'base_link'", "<box>", "1e-07"}},
      {box, "<box size=\"0.7 -0.44 0.16\"/>", {"link 'base_link'", "<box>", "-0.44"}},
      {box, "<sphere radius=\"2e4\"/>", {"link 'base_link'", "<sphere> radius 20000 m"}},
      {wheel, "<cylinder radius=\"1e300\" length=\"0.08\"/>", {"link 'wheel_1'", "<cylinder> radius 1e+300 m"}},
      {wheel, "<cylinder radius=\"0.1\" length=\"0\"/>", {"link 'wheel_1'", "<cylinder>", "length 0 m"}},
      {body,
       "meshes/body.ply\" scale=\"1e5 1 1\"/>",
       {"link 'base_link'", "<mesh> scale 100000 1 1", "[1e-06, 10000]"}},
      {body, "meshes/body.ply\" scale=\"1 -1e-9 1\"/>", {"link 'base_link'", "<mesh> scale 1 -1e-09 1"}},
      {"<origin xyz=\"-0.2 0.08 -0.12\" rpy=\"0 0 0\"/>",
       "<origin xyz=\"-0.2 1e300 -0.12\" rpy=\"0 0 0\"/>",
       {"joint 'wheel_2_joint'", "<origin> xyz -0.2 1e+300 -0.12 m", "100000 m"}},
      {"<origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>\n      <mass",
       "<origin xyz=\"0 0 -1e6\" rpy=\"0 0 0\"/>\n      <mass",
       {"link 'base_link'", "<inertial> <origin> xyz 0 0 -1e+06 m"}},
      {"<origin xyz=\"0 0 0.05\" rpy=\"0 0 0\"/>\n      <geometry><box",
       "<origin xyz=\"2e5 0 0.05\" rpy=\"0 0 0\"/>\n      <geometry><box",
       {"link 'base_link'", "<collision> <origin> xyz 200000 0 0.05 m"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string broken = replace_once(absolute_, c.from, c.to);
    expect_error(load_error(broken), line_of(broken, c.to), c.mentions);
  }
  // the limits themselves are allowed
  EXPECT_EQ(load_error(replace_once(absolute_, box, "<box size=\"1e4 1e-6 0.16\"/>")), "");
  EXPECT_EQ(load_error(replace_once(absolute_, body, "meshes/body.ply\" scale=\"1e-6 -1 1e4\"/>")), "");
}

TEST_F(ModelLoaderFiles, MeshVerticesBeyondTheLimitAndBadFaces) {
  const std::string body = kSourceDir + "/meshes/body.ply";
  // scaled, a vertex lies 2e4 m out; unscaled (1e4 exactly) it is allowed
  write_file(dir_ / "far.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string far =
      replace_once(absolute_, body + "\"/>", (dir_ / "far.obj").string() + "\" scale=\"1e4 1 1\"/>");
  expect_error(load_error(far), line_of(far, "far.obj"), {"link 'base_link'", "far.obj", "reaches 20000 m", "10000 m"});
  write_file(dir_ / "edge.obj", "v 0 0 0\nv 1e4 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(load_error(replace_once(absolute_, body, (dir_ / "edge.obj").string())), "");
  // a face naming a vertex the file does not have: one error naming the mesh, whoever finds it
  write_file(dir_ / "bad_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  const std::string bad = replace_once(absolute_, body, (dir_ / "bad_face.obj").string());
  expect_error(load_error(bad), line_of(bad, "bad_face.obj"), {"link 'base_link'", "bad_face.obj"});
}

TEST_F(ModelLoaderFiles, MissingFile) {
  const std::string path = (dir_ / "nowhere.urdf").string();
  try {
    load_rover_model(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace mobmanip::sim
