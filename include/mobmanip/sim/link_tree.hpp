#pragma once
/// \file
/// \brief The rover's link tree as a read-only model and a mutable workspace (Pinocchio's Model / Data):
/// link poses for a joint configuration, and composite mass, centre of mass and inertia.
///
/// Frames: a link's pose is its URDF frame in the world frame (the frame the base pose is given in).
/// Units: m, rad, kg, kg m^2. Pure Eigen: usable by the loader, the simulation's builder and the runner.

#include <Eigen/Core>
#include <vector>

#include "mobmanip/sim/rover_model.hpp"

namespace mobmanip::sim {

/// \brief The kinematic tree of a RoverModel: per link its parent, the joint that moves it, and its
/// mass properties.
///
/// Invariant: `order` lists every link once, root first, each link after its parent; the root is link 0
/// (`base_link`) and has parent -1. The tree is built once and only read afterwards.
struct LinkTree {
  /// One link and the joint between it and its parent.
  struct Node {
    int parent = -1;                                  ///< parent link index, -1 for the root
    int joint = -1;                                   ///< index of the parent joint in RoverModel::joints
    JointType type = JointType::Fixed;                ///< type of the parent joint (Fixed for the root)
    Frame origin;                                     ///< joint frame in the parent link frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit joint axis in the joint (= link) frame
    Inertial inertial;                                ///< the link's mass properties, link frame
  };

  /// \brief The tree of `model`'s links and joints.
  /// \param[in] model A model whose joints connect its links into one tree rooted at links[0] (as
  ///            load_rover_model() returns); joint k connects joints[k].parent_link to joints[k].child_link.
  explicit LinkTree(const RoverModel& model);

  std::vector<Node> nodes;  ///< one per link, indexed like RoverModel::links
  std::vector<int> order;   ///< link indices, root first, every parent before its children
  int joint_count = 0;      ///< RoverModel::joints.size(): the length of a joint vector q

  /// Number of links.
  int size() const { return static_cast<int>(nodes.size()); }
  /// \brief The links of the subtree rooted at `link` (it first, then its descendants in `order`).
  std::vector<int> subtree(int link) const;
  /// \brief Every link, in `order`.
  const std::vector<int>& all_links() const { return order; }
  /// \brief The sum of all link masses (kg), added in link index order.
  double total_mass() const;
};

/// \brief Workspace of a LinkTree: the world pose of every link. Sized once; evaluating never allocates.
struct LinkTreeData {
  explicit LinkTreeData(const LinkTree& tree) : pose(tree.nodes.size()) {}
  std::vector<Frame> pose;  ///< link frame in the world frame, indexed like RoverModel::links
};

/// \brief Mass properties of a set of links: total mass (kg), centre of mass and the inertia about it
/// (kg m^2), both in the frame the link poses are given in.
using CompositeInertial = Inertial;

/// \brief Forward kinematics of the whole tree: `data.pose[l]` for every link.
///
/// pose[child] = pose[parent] * origin * M(q), M a rotation by q (rad) about `axis` for a revolute or
/// continuous joint, a translation by q (m) along `axis` for a prismatic one, the identity for a fixed
/// joint or q = 0. Mimic joints are not applied: q holds every joint's value.
/// \param[in] tree The tree.
/// \param[out] data Workspace of `tree`.
/// \param[in] q Joint values (rad or m), one per RoverModel joint (dim tree.joint_count).
/// \param[in] base Pose of the root link (base_link) in the world frame.
void forward_kinematics(const LinkTree& tree, LinkTreeData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Frame& base = Frame{});

/// \brief Forward kinematics at the all-zero configuration.
void forward_kinematics(const LinkTree& tree, LinkTreeData& data, const Frame& base = Frame{});

/// \brief The composite mass, centre of mass and inertia about it of the links `links`, placed by `pose`.
///
/// mass = sum m_l; com = sum m_l c_l / mass with c_l = R_l com_l + p_l (links in the order given);
/// inertia = sum R_l I_l R_l^T + m_l (|d_l|^2 1 - d_l d_l^T), d_l = c_l - com (parallel-axis theorem).
/// \param[in] tree The tree (its inertials).
/// \param[in] pose Link frames in a common frame, indexed like RoverModel::links (e.g. LinkTreeData::pose).
/// \param[in] links Link indices; the result for an empty set or zero mass has mass 0, com and inertia 0.
CompositeInertial composite_inertial(const LinkTree& tree, const std::vector<Frame>& pose,
                                     const std::vector<int>& links);

/// \brief The composite of the whole tree placed by `data` (world frame), links summed in `tree.order`.
CompositeInertial composite_inertial(const LinkTree& tree, const LinkTreeData& data);

}  // namespace mobmanip::sim
