#pragma once
// Contact generation (internal): the rover and the dynamic obstacles against the static world and each
// other, narrow phase, wheel contact merging, and one ODE contact joint per point with the world's
// friction model (wheels: rolling and lateral friction along the rolling direction).

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "contact_merge.hpp"
#include "mobmanip/rocker_bogie_geometry.hpp"
#include "mobmanip/sim/world.hpp"
#include "ode_handles.hpp"

namespace mobmanip::sim::physics {

class Terrain;
struct Rover;

/// What one step's contacts touched (plain data, for the state readout).
struct WheelContacts {
  std::array<bool, kWheelCount> touch{};             ///< the wheel touched something this step
  std::array<Eigen::Vector3d, kWheelCount> point{};  ///< m, world: its (first merged) contact point
  int contacts = 0;                                  ///< contact points this step
};

/// \brief The reaction of one wheel contact joint of a step, read after the solver step (LoadStage).
struct WheelContactFeedback {
  int wheel = -1;                                     ///< Table 2 numbering - 1
  bool on_first = true;                               ///< the force on the wheel is feedback.f1 (else f2)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< world, unit: the contact normal pointing into the wheel
  dJointFeedback feedback{};                          ///< filled by ODE during the step
  /// N, world: the force the contact applied to the wheel in the last step
  Eigen::Vector3d force() const;
};

/// The most wheel contacts per step whose forces are measured (beyond it a wheel's load is undercounted,
/// and ContactStage::feedback_overflow() counts the contacts missed).
inline constexpr int kMaxWheelFeedback = 16 * static_cast<int>(kWheelCount);

/// \brief Makes each step's contact joints, in a joint group of its own.
/// Invariant: between collide() and clear() the group holds this step's contact joints; otherwise it is empty.
class ContactStage {
 public:
  /// Soft contacts from the world's spring-damper (ERP = h k / (h k + c), CFM = 1 / (h k + c)).
  ContactStage(const WorldDescription& world, const Rover& rover, dWorldID ode_world);
  ContactStage(const ContactStage&) = delete;
  ContactStage& operator=(const ContactStage&) = delete;

  /// \brief Collides the rover's geoms and the dynamic obstacles with the terrain and with each other; no
  /// allocation. The wheels `skip_ground` marks get no contacts with the ground plane and heightfields
  /// (they stand on soil, soil.hpp). The wheels `hold` marks (braked) keep their place: their contacts'
  /// friction rows get a surface velocity that pulls the wheel back to where it stood when the brake
  /// engaged (within the friction cone: a wheel the friction cannot hold slides, and is held anew where it
  /// stops), so the iterative solver's residual does not let a standing rover creep.
  void collide(const Rover& rover, Terrain& terrain, const std::array<bool, kWheelCount>& skip_ground,
               const std::array<bool, kWheelCount>& hold);
  /// Removes this step's contact joints (after the solver step).
  void clear() { dJointGroupEmpty(group_.get()); }
  /// The wheel contacts of the last collide(), each with the reaction ODE wrote into it in the step.
  const WheelContactFeedback* wheel_feedback() const { return feedback_.data(); }
  int wheel_feedback_count() const { return feedback_count_; }
  /// Wheel contacts so far that found the feedback pool full (their force is not measured).
  long feedback_overflow() const { return feedback_overflow_; }
  /// What the last collide() touched.
  const WheelContacts& wheels() const { return wheels_; }
  WheelContacts& wheels() { return wheels_; }

 private:
  static void near_callback(void* data, dGeomID o1, dGeomID o2);
  void collide_pair(dGeomID o1, dGeomID o2);
  int merge(int n);
  void set_surface(dContact& c, int wheel, const Eigen::Vector3d& axle) const;
  void update_anchors(const std::array<bool, kWheelCount>& hold);
  void hold_surface(dContact& c, int wheel, bool wheel_is_first) const;
  void track_feedback(dJointID j, int wheel, bool wheel_first, bool first_has_body, const dVector3 normal);

  ContactSettings settings_;
  double erp_ = 0.2, cfm_ = 1e-5;
  dWorldID ode_world_;
  std::array<dJointID, kWheelCount> wheel_joint_{};  // their axles give the rolling direction
  JointGroupHandle group_;
  std::vector<dContact> buffer_;
  std::vector<ContactPoint> points_;  // scratch of the merge
  std::vector<int> merge_count_;
  WheelContacts wheels_;
  std::array<bool, kWheelCount> skip_ground_{};
  std::vector<WheelContactFeedback> feedback_;  // kMaxWheelFeedback entries, never resized (ODE points into it)
  int feedback_count_ = 0;
  long feedback_overflow_ = 0;
  std::array<bool, kWheelCount> anchored_{};                     // a braked wheel's place is set
  std::array<Eigen::Vector3d, kWheelCount> anchor_{}, drift_{};  // m, world: its place, and how far it moved
};

}  // namespace mobmanip::sim::physics
