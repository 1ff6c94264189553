// The rover's semantic parts from its URDF tree: joint roles, the arm's DH rows, the wheel layout.
#include "rover_parts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "mobmanip/joint_type.hpp"

namespace mobmanip::sim::urdf_detail {
namespace {

/// Table 1 row from a fixed transform Rz(theta) Tz(d) Tx(a) Rx(alpha); false when F is not of that form.
bool dh_row_from_transform(const Frame& f, DhJoint& row) {
  constexpr double kTolerance = 1e-9;
  const Eigen::Matrix3d& r = f.rotation;
  if (std::fabs(r(2, 0)) > kTolerance) return false;  // x_i must be perpendicular to z_{i-1}
  const double theta = std::atan2(r(1, 0), r(0, 0));
  const double alpha = std::atan2(r(2, 1), r(2, 2));
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  if (!(r - expected).isZero(kTolerance)) return false;
  const Eigen::Vector3d& p = f.translation;
  const double ct = std::cos(theta), st = std::sin(theta);
  if (std::fabs(-p.x() * st + p.y() * ct) > kTolerance) return false;  // no offset along y_{i-1} rotated
  row.theta = theta;
  row.d = p.z();
  row.a = p.x() * ct + p.y() * st;
  row.alpha = alpha;
  return true;
}

/// Finds and checks the parts; one object so that every step reaches the model, its lines and poses.
class PartsReader {
 public:
  PartsReader(const Source& src, const XmlIndex& index, const std::vector<Frame>& zero_pose, RoverModel& model)
      : src_(src), index_(index), zero_pose_(zero_pose), model_(model) {}

  void read() {
    find_wheels_and_suspension();
    find_arm();
    if (model_.has_arm()) derive_arm();
    std::array<Eigen::Vector3d, kWheelCount> centre;
    read_wheels(centre);
    derive_layout(centre);
    derive_steering_range();
    model_.sensors = roles().sensors;
  }

 private:
  int joint_line(int j) const { return index_.line_of_joint(joint(j).name); }
  const Joint& joint(int j) const { return model_.joints[static_cast<std::size_t>(j)]; }
  const Link& link(int l) const { return model_.links[static_cast<std::size_t>(l)]; }

  /// The joint's axis in the body frame at the zero configuration.
  Eigen::Vector3d body_axis(int j) const {
    const Joint& jt = joint(j);
    return zero_pose_[static_cast<std::size_t>(jt.child_link)].rotation * jt.axis;
  }

  const RoverRoles& roles() const { return index_.roles; }

  /// The joint a role names, of the role's type; a missing joint is reported at the role's element (the
  /// file when the name is a conventional one).
  int require_joint(const Role& role, JointType type, const char* what) const {
    const int j = model_.joint_index(role.name);
    if (j < 0)
      src_.fail(role.line,
                "missing joint " + in_quotes(role.name) + " (the " + what + "; it must be " + to_string(type) + ")");
    if (joint(j).type != type)
      src_.fail(index_.line_of_joint(role.name), "joint " + in_quotes(role.name) + " (the " + what + ") must be " +
                                                     to_string(type) + ", is " + to_string(joint(j).type));
    return j;
  }

  int require_link(const Role& role, const char* what) const {
    const int l = model_.link_index(role.name);
    if (l < 0) src_.fail(role.line, "missing link " + in_quotes(role.name) + " (" + what + ")");
    return l;
  }

  void require_body_axis(int j, const Eigen::Vector3d& expected, const char* what) const {
    if (!(body_axis(j) - expected).isZero(1e-9))
      src_.fail(joint_line(j), "joint " + in_quotes(joint(j).name) + ": axis must be " + what + " of " +
                                   in_quotes(link(0).name) + " at the zero configuration, is " +
                                   format_vector(body_axis(j)));
  }

  void find_wheels_and_suspension() {
    const Eigen::Vector3d y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    for (int i = 0; i < kWheelCount; ++i) {
      const auto w = static_cast<std::size_t>(i);
      model_.wheel_joints[w] = require_joint(roles().wheel[w], JointType::Continuous, "wheel drive");
      require_body_axis(model_.wheel_joints[w], y, "+y (a positive rate drives forward)");
      model_.steer_joints[w] = -1;
      if (model_.geometry.steerable[w]) {
        model_.steer_joints[w] = require_joint(roles().steer[w], JointType::Revolute, "steering joint");
        require_body_axis(model_.steer_joints[w], z, "+z (vertical)");
      }
    }
    for (std::size_t k = 0; k < 2; ++k) {
      model_.rocker_joints[k] = require_joint(roles().rocker[k], JointType::Revolute, "rocker pivot");
      model_.bogie_joints[k] = require_joint(roles().bogie[k], JointType::Revolute, "bogie pivot");
      require_body_axis(model_.rocker_joints[k], y, "+y");
      require_body_axis(model_.bogie_joints[k], y, "+y");
    }
    check_differential();
    model_.wheel_no_load_speed = roles().no_load_speed;
  }

  /// The differential: one rocker joint mimics the other with multiplier -1 and no offset.
  void check_differential() {
    const bool right_carries = roles().differential.name == roles().rocker[kRight].name;
    const int carrier = model_.rocker_joints[right_carries ? kRight : kLeft];
    const int other = model_.rocker_joints[right_carries ? kLeft : kRight];
    const Joint& d = joint(carrier);
    if (d.mimic_joint != other || d.mimic_multiplier != -1.0 || d.mimic_offset != 0.0)
      src_.fail(index_.line_of_joint(d.name), "joint " + in_quotes(d.name) + " must carry <mimic joint=\"" +
                                                  joint(other).name + "\" multiplier=\"-1\"/> (the differential)");
    model_.differential_joint = carrier;
  }

  /// The arm's joints, tool and base: none, or the 5 joints of Table 1's form the mission tasks drive.
  void find_arm() {
    model_.arm_joints.clear();
    model_.tool_link = -1;
    if (!roles().has_arm) return;
    const std::size_t n = roles().arm_joints.size();
    if (n != 5)
      src_.fail(roles().line, "the arm has " + std::to_string(n) +
                                  " joints; the simulator takes none or 5 (Table 1's form, in DH rows)");
    for (const Role& r : roles().arm_joints)
      model_.arm_joints.push_back(require_joint(r, JointType::Revolute, "arm joint"));
    model_.tool_link = require_link(roles().tool, "the arm's tool frame, on a fixed joint after the last arm joint");
    require_link(roles().arm_base, "the arm's DH frame 0, the parent of the first arm joint");
  }

  /// The arm joints as one serial chain from the arm's base link, each about +z of its frame; the tool's
  /// fixed joint at its end.
  const Joint& check_arm_chain(int arm_base) const {
    int parent = arm_base;
    for (int i = 0; i < model_.arm_dof(); ++i) {
      const int j = model_.arm_joints[static_cast<std::size_t>(i)];
      const Joint& jt = joint(j);
      if (jt.parent_link != parent)
        src_.fail(joint_line(j), "joint " + in_quotes(jt.name) + ": parent link must be " +
                                     in_quotes(link(parent).name) + " (the arm is one serial chain from " +
                                     in_quotes(roles().arm_base.name) + " to " + in_quotes(roles().tool.name) + ")");
      if (!(jt.axis - Eigen::Vector3d::UnitZ()).isZero(1e-9))
        src_.fail(joint_line(j), "joint " + in_quotes(jt.name) +
                                     ": the arm is not in DH form: the axis must be +z (0 0 1) of the joint frame");
      parent = jt.child_link;
    }
    const Link& tool = link(model_.tool_link);
    const Joint* tool_joint = tool.parent_joint >= 0 ? &joint(tool.parent_joint) : nullptr;
    if (tool_joint == nullptr || tool_joint->type != JointType::Fixed || tool_joint->parent_link != parent)
      src_.fail(index_.line_of_link(tool.name),
                "link " + in_quotes(tool.name) + " must hang on a fixed joint from " + in_quotes(link(parent).name));
    return *tool_joint;
  }

  /// Table 1's rows from the origins of the joints after each arm joint.
  void derive_arm() {
    const int arm_base = model_.link_index(roles().arm_base.name);
    const Joint& tool_joint = check_arm_chain(arm_base);
    std::array<DhJoint, 5> rows{};
    for (int i = 0; i < 5; ++i) {
      const Joint& jt = joint(model_.arm_joints[static_cast<std::size_t>(i)]);
      const Joint& next = i < 4 ? joint(model_.arm_joints[static_cast<std::size_t>(i) + 1]) : tool_joint;
      DhJoint& row = rows[static_cast<std::size_t>(i)];
      if (!dh_row_from_transform(next.origin, row))
        src_.fail(index_.line_of_joint(next.name), "joint " + in_quotes(next.name) +
                                                       ": the arm is not in DH form: the origin must be "
                                                       "Rz(theta) Tz(d) Tx(a) Rx(alpha) (row " +
                                                       std::to_string(i + 1) + " of Table 1)");
      row.type = mobmanip::JointType::Revolute;
      row.lower = jt.lower;
      row.upper = jt.upper;
      row.max_velocity = jt.velocity;
    }
    model_.arm = DhChain<5>(rows);
    model_.arm_closed_form = PaperArm::parameters_of(model_.arm);
    const Joint& first = joint(model_.arm_joints[0]);
    model_.arm_base = zero_pose_[static_cast<std::size_t>(arm_base)] * first.origin;
  }

  /// Each wheel's centre at zero and its radius, from a collision cylinder centred on its joint axis.
  void read_wheels(std::array<Eigen::Vector3d, kWheelCount>& centre) {
    for (int i = 0; i < kWheelCount; ++i) {
      const auto w = static_cast<std::size_t>(i);
      const Joint& jt = joint(model_.wheel_joints[w]);
      const Link& wheel = link(jt.child_link);
      centre[w] = zero_pose_[static_cast<std::size_t>(jt.child_link)].translation;
      const Geometry* cylinder = nullptr;
      for (const Geometry& c : wheel.collisions)
        if (c.type == GeometryType::Cylinder && cylinder == nullptr) cylinder = &c;
      if (cylinder == nullptr)
        src_.fail(index_.line_of_link(wheel.name),
                  "link " + in_quotes(wheel.name) + ": a wheel needs a <collision> <cylinder> (its radius)");
      if (std::fabs(std::fabs(cylinder->origin.rotation.col(2).dot(jt.axis)) - 1.0) > 1e-9 ||
          !cylinder->origin.translation.isZero(1e-9))
        src_.fail(index_.line_of_link(wheel.name),
                  "link " + in_quotes(wheel.name) +
                      ": the collision cylinder must be centred on the wheel joint, along its axis");
      model_.geometry.wheel_radius[w] = cylinder->radius;
    }
  }

  /// a, b, c from the wheel centres, which must be laid out as Table 2's.
  void derive_layout(const std::array<Eigen::Vector3d, kWheelCount>& centre) {
    RockerBogieGeometry& g = model_.geometry;
    constexpr double kTolerance = 1e-6;
    const auto fail_layout = [&](int wheel, const std::string& what) {
      src_.fail(joint_line(model_.wheel_joints[static_cast<std::size_t>(wheel)]),
                "joint " + in_quotes(joint(model_.wheel_joints[static_cast<std::size_t>(wheel)]).name) +
                    ": wheel layout is not Table 2's: " + what);
    };
    if (std::fabs(centre[1].x()) > kTolerance || std::fabs(centre[4].x()) > kTolerance)
      fail_layout(std::fabs(centre[1].x()) > kTolerance ? 1 : 4,
                  "the middle wheels must be at x = 0 of " + in_quotes(link(0).name));
    if (std::fabs(centre[0].x() - centre[5].x()) > kTolerance) fail_layout(5, "front wheels at different x");
    if (std::fabs(centre[2].x() - centre[3].x()) > kTolerance) fail_layout(3, "rear wheels at different x");
    g.a = 0.5 * (centre[0].x() + centre[5].x());
    g.c = -0.5 * (centre[2].x() + centre[3].x());
    if (!(g.a > 0.0)) fail_layout(0, "the front wheels must be ahead of the middle wheels");
    if (!(g.c > 0.0)) fail_layout(2, "the rear wheels must be behind the middle wheels");
    const double tracks[3] = {centre[0].y() - centre[5].y(), centre[1].y() - centre[4].y(),
                              centre[2].y() - centre[3].y()};
    g.b = (tracks[0] + tracks[1] + tracks[2]) / 3.0;
    for (int p = 0; p < 3; ++p) {
      if (std::fabs(tracks[p] - g.b) > kTolerance) fail_layout(p, "the three axles must have the same track");
    }
    for (int i = 0; i < 3; ++i) {
      if (!(centre[static_cast<std::size_t>(i)].y() > 0.0) ||
          std::fabs(centre[static_cast<std::size_t>(i)].y() + centre[static_cast<std::size_t>(5 - i)].y()) > kTolerance)
        fail_layout(i, "wheels 1-3 must be on the left (+y), mirrored by 6-4 on the right");
    }
  }

  /// The steering range: the intersection of the steer joints' limits.
  void derive_steering_range() {
    RockerBogieGeometry& g = model_.geometry;
    g.steer_min = -std::numeric_limits<double>::infinity();
    g.steer_max = std::numeric_limits<double>::infinity();
    for (int s : model_.steer_joints) {
      if (s < 0) continue;
      g.steer_min = std::max(g.steer_min, joint(s).lower);
      g.steer_max = std::min(g.steer_max, joint(s).upper);
    }
  }

  const Source& src_;
  const XmlIndex& index_;
  const std::vector<Frame>& zero_pose_;
  RoverModel& model_;
};

}  // namespace

void derive_rover_parts(const Source& src, const XmlIndex& index, const std::vector<Frame>& zero_pose,
                        RoverModel& model) {
  PartsReader(src, index, zero_pose, model).read();
}

}  // namespace mobmanip::sim::urdf_detail
