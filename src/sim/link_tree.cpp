// The link tree: built from a RoverModel, evaluated into a LinkTreeData (poses), summed into composites.
#include "mobmanip/sim/link_tree.hpp"

#include <Eigen/Geometry>
#include <cstddef>

namespace mobmanip::sim {
namespace {

std::size_t at(int i) {
  return static_cast<std::size_t>(i);
}

/// The motion of a joint at value q, applied to `pose` (the joint frame in the world): a rotation about,
/// or a translation along, the unit axis; nothing for a fixed joint or q = 0 (the pose stays bit for bit).
void apply_joint_motion(const LinkTree::Node& node, double q, Frame& pose) {
  if (q == 0.0 || node.type == JointType::Fixed) return;
  if (node.type == JointType::Prismatic)
    pose.translation += pose.rotation * (q * node.axis);
  else
    pose.rotation = pose.rotation * Eigen::AngleAxisd(q, node.axis).toRotationMatrix();
}

}  // namespace

LinkTree::LinkTree(const RoverModel& model)
    : nodes(model.links.size()), joint_count(static_cast<int>(model.joints.size())) {
  std::vector<std::vector<int>> children(nodes.size());
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    Node& n = nodes[at(j.child_link)];
    n.parent = j.parent_link;
    n.joint = static_cast<int>(k);
    n.type = j.type;
    n.origin = j.origin;
    n.axis = j.axis.normalized();
    children[at(j.parent_link)].push_back(j.child_link);
  }
  for (std::size_t l = 0; l < nodes.size(); ++l) nodes[l].inertial = model.links[l].inertial;
  // breadth first from the root, children in joint order: for a loaded model this is the index order
  if (!nodes.empty()) order.push_back(0);
  for (std::size_t k = 0; k < order.size(); ++k)
    for (const int c : children[at(order[k])]) order.push_back(c);
}

std::vector<int> LinkTree::subtree(int link) const {
  std::vector<int> links{link};
  std::vector<bool> inside(nodes.size(), false);
  inside[at(link)] = true;
  for (const int l : order) {
    const int p = nodes[at(l)].parent;
    if (l != link && p >= 0 && inside[at(p)]) {
      inside[at(l)] = true;
      links.push_back(l);
    }
  }
  return links;
}

double LinkTree::total_mass() const {
  double mass = 0.0;
  for (const Node& n : nodes) mass += n.inertial.mass;
  return mass;
}

void forward_kinematics(const LinkTree& tree, LinkTreeData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Frame& base) {
  for (const int l : tree.order) {
    const LinkTree::Node& node = tree.nodes[at(l)];
    if (node.parent < 0) {
      data.pose[at(l)] = base;
      continue;
    }
    Frame& pose = data.pose[at(l)];
    pose = data.pose[at(node.parent)] * node.origin;
    apply_joint_motion(node, q[node.joint], pose);
  }
}

void forward_kinematics(const LinkTree& tree, LinkTreeData& data, const Frame& base) {
  for (const int l : tree.order) {
    const LinkTree::Node& node = tree.nodes[at(l)];
    data.pose[at(l)] = node.parent < 0 ? base : data.pose[at(node.parent)] * node.origin;
  }
}

CompositeInertial composite_inertial(const LinkTree& tree, const std::vector<Frame>& pose,
                                     const std::vector<int>& links) {
  CompositeInertial out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const int l : links) {
    const Inertial& in = tree.nodes[at(l)].inertial;
    out.mass += in.mass;
    moment += in.mass * (pose[at(l)].rotation * in.com + pose[at(l)].translation);
  }
  if (!(out.mass > 0.0)) return CompositeInertial{};
  out.com = moment / out.mass;
  for (const int l : links) {
    const Inertial& in = tree.nodes[at(l)].inertial;
    const Eigen::Matrix3d& r = pose[at(l)].rotation;
    const Eigen::Vector3d d = r * in.com + pose[at(l)].translation - out.com;
    out.inertia +=
        r * in.inertia * r.transpose() + in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

CompositeInertial composite_inertial(const LinkTree& tree, const LinkTreeData& data) {
  return composite_inertial(tree, data.pose, tree.order);
}

}  // namespace mobmanip::sim
