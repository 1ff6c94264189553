// Contact generation: broad phase calls, the narrow phase, wheel contact merging, contact joints.

#include "contacts.hpp"

#include <algorithm>
#include <cstdint>

#include "geom_tag.hpp"
#include "ode_convert.hpp"
#include "rover_builder.hpp"
#include "terrain_builder.hpp"

namespace mobmanip::sim::physics {

ContactStage::ContactStage(const WorldDescription& world, const Rover& rover, dWorldID ode_world)
    : settings_(world.contact), ode_world_(ode_world), wheel_joint_(rover.wheel_joint), group_(dJointGroupCreate(0)) {
  const double hk = world.physics.dt * world.contact.stiffness, c = world.contact.damping;
  erp_ = hk / (hk + c);
  cfm_ = 1.0 / (hk + c);
  buffer_.resize(static_cast<std::size_t>(std::max(1, world.contact.max_per_pair)));
  points_.resize(buffer_.size());
  merge_count_.resize(buffer_.size());
  feedback_.resize(static_cast<std::size_t>(kMaxWheelFeedback));
}

Eigen::Vector3d WheelContactFeedback::force() const {
  return on_first ? to_eigen(feedback.f1) : to_eigen(feedback.f2);
}

namespace {
constexpr double kHoldGain = 20.0;      // 1/s: a braked wheel's drift is removed at this rate
constexpr double kHoldMaxSpeed = 0.05;  // m/s: the most the correction asks of the friction rows
constexpr double kHoldSlide = 0.01;     // m: a braked wheel pushed further than this slides; held anew
}  // namespace

// the braked wheels' places: set when the brake engages, dropped when it releases or the wheel slid away
void ContactStage::update_anchors(const std::array<bool, kWheelCount>& hold) {
  for (std::size_t i = 0; i < kWheelCount; ++i) {
    if (!hold[i]) {
      anchored_[i] = false;
      drift_[i].setZero();
      continue;
    }
    const Eigen::Vector3d at = to_eigen(dBodyGetPosition(dJointGetBody(wheel_joint_[i], 0)));
    if (!anchored_[i] || (at - anchor_[i]).norm() > kHoldSlide) {
      anchored_[i] = true;
      anchor_[i] = at;
    }
    drift_[i] = at - anchor_[i];
  }
}

void ContactStage::collide(const Rover& rover, Terrain& terrain, const std::array<bool, kWheelCount>& skip_ground,
                           const std::array<bool, kWheelCount>& hold) {
  skip_ground_ = skip_ground;
  update_anchors(hold);
  wheels_.contacts = 0;
  wheels_.touch.fill(false);
  feedback_count_ = 0;
  const auto static_space = reinterpret_cast<dGeomID>(terrain.static_space());
  if (terrain.uses_grid()) {
    for (dGeomID g : rover.geoms) terrain.grid().query(g, [&](dGeomID st) { collide_pair(g, st); });
  } else {
    for (dGeomID g : rover.geoms) dSpaceCollide2(g, static_space, this, &near_callback);
  }
  if (terrain.dynamic_obstacles().empty()) return;
  dSpaceCollide(terrain.dynamic_space(), this, &near_callback);
  for (const auto& d : terrain.dynamic_obstacles()) {
    if (terrain.uses_grid())
      terrain.grid().query(d.geom, [&](dGeomID st) { collide_pair(d.geom, st); });
    else
      dSpaceCollide2(d.geom, static_space, this, &near_callback);
  }
  dSpaceCollide2(reinterpret_cast<dGeomID>(terrain.dynamic_space()), reinterpret_cast<dGeomID>(rover.space.get()), this,
                 &near_callback);
}

void ContactStage::near_callback(void* data, dGeomID o1, dGeomID o2) {
  static_cast<ContactStage*>(data)->collide_pair(o1, o2);
}

void ContactStage::collide_pair(dGeomID o1, dGeomID o2) {
  dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
  if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
  const double r1 = geom_bound(o1), r2 = geom_bound(o2);
  if (r1 > 0.0 && r2 > 0.0) {  // bounding spheres apart: no contact
    const dReal* c1 = dGeomGetPosition(o1);
    const dReal* c2 = dGeomGetPosition(o2);
    const double dx = c1[0] - c2[0], dy = c1[1] - c2[1], dz = c1[2] - c2[2];
    if (dx * dx + dy * dy + dz * dz > (r1 + r2) * (r1 + r2)) return;
  }
  const std::intptr_t t1 = geom_tag(o1), t2 = geom_tag(o2);
  const int w1 = wheel_of_tag(t1);
  const int wheel = w1 >= 0 ? w1 : wheel_of_tag(t2);
  if (wheel >= 0 && skip_ground_[static_cast<std::size_t>(wheel)] && (t1 == kTagGround || t2 == kTagGround)) return;
  int n = dCollide(o1, o2, settings_.max_per_pair, &buffer_[0].geom, sizeof(dContact));
  if (n <= 0) return;
  if (wheel >= 0 && n > 1) n = merge(n);
  Eigen::Vector3d axle = Eigen::Vector3d::Zero();
  if (wheel >= 0) {
    dVector3 a;
    dJointGetHingeAxis(wheel_joint_[static_cast<std::size_t>(wheel)], a);
    axle = to_eigen(a);
    wheels_.touch[static_cast<std::size_t>(wheel)] = true;
    wheels_.point[static_cast<std::size_t>(wheel)] = to_eigen(buffer_[0].geom.pos);
  }
  for (int i = 0; i < n; ++i) {
    dContact& c = buffer_[static_cast<std::size_t>(i)];
    set_surface(c, wheel, axle);
    if (wheel >= 0 && anchored_[static_cast<std::size_t>(wheel)]) hold_surface(c, wheel, w1 >= 0);
    dJointID j = dJointCreateContact(ode_world_, group_.get(), &c);
    dJointAttach(j, b1, b2);
    if (wheel >= 0) track_feedback(j, wheel, w1 >= 0, b1 != nullptr, c.geom.normal);
  }
  wheels_.contacts += n;
}

// the contact joint j of `wheel` (its geom first or second, the first geom with a body or not) reports
// its reaction into the next pool entry. dJointAttach(j, 0, b) makes b ODE's first body: then f1 is the
// force on the wheel even when it is the second geom. The normal points out of the second geom into the
// first (ODE's convention: moving the first geom along it separates them).
void ContactStage::track_feedback(dJointID j, int wheel, bool wheel_first, bool first_has_body, const dVector3 normal) {
  if (feedback_count_ == kMaxWheelFeedback) {
    ++feedback_overflow_;
    return;
  }
  WheelContactFeedback& f = feedback_[static_cast<std::size_t>(feedback_count_++)];
  f.wheel = wheel;
  f.on_first = wheel_first || !first_has_body;
  f.normal = wheel_first ? to_eigen(normal) : Eigen::Vector3d(-to_eigen(normal));
  dJointSetFeedback(j, &f.feedback);
}

// merges buffer_[0 .. n) (one wheel against one geom) through the plain-data merge
int ContactStage::merge(int n) {
  for (int i = 0; i < n; ++i) {
    const dContactGeom& g = buffer_[static_cast<std::size_t>(i)].geom;
    points_[static_cast<std::size_t>(i)] = ContactPoint{to_eigen(g.pos), to_eigen(g.normal), g.depth};
  }
  const int out = merge_wheel_contacts(points_.data(), merge_count_.data(), n);
  for (int k = 0; k < out; ++k) {
    dContactGeom& g = buffer_[static_cast<std::size_t>(k)].geom;
    const ContactPoint& p = points_[static_cast<std::size_t>(k)];
    for (int a = 0; a < 3; ++a) {
      g.pos[a] = p.pos[a];
      g.normal[a] = p.normal[a];
    }
    g.depth = p.depth;
  }
  return out;
}

// soft contact; a wheel's friction along its rolling direction (fdir1: perpendicular to the axle and the
// normal) and its axle, an obstacle's isotropic
void ContactStage::set_surface(dContact& c, int wheel, const Eigen::Vector3d& axle) const {
  const auto& k = settings_;
  c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  c.surface.soft_erp = erp_;
  c.surface.soft_cfm = cfm_;
  c.surface.bounce = 0.0;
  c.surface.bounce_vel = 0.0;
  if (wheel < 0) {
    c.surface.mu = k.obstacle_mu;
    return;
  }
  Eigen::Vector3d roll = axle.cross(to_eigen(c.geom.normal));
  const double len = roll.norm();
  if (!(len > 1e-6)) {
    c.surface.mu = std::min(k.mu, k.mu2);  // touching the wheel's flat side
    return;
  }
  roll /= len;
  c.surface.mode |= dContactMu2 | dContactFDir1;
  c.fdir1[0] = roll.x();
  c.fdir1[1] = roll.y();
  c.fdir1[2] = roll.z();
  c.fdir1[3] = 0.0;
  c.surface.mu = k.mu;
  c.surface.mu2 = k.mu2;
  if (k.slip1 > 0.0) {
    c.surface.mode |= dContactSlip1;
    c.surface.slip1 = k.slip1;
  }
  if (k.slip2 > 0.0) {
    c.surface.mode |= dContactSlip2;
    c.surface.slip2 = k.slip2;
  }
}

// ODE's friction row i asks (v_body1 - v_body2) . fdir_i = motion_i: the braked wheel's contact point is
// asked to move back along its drift, at most kHoldMaxSpeed
void ContactStage::hold_surface(dContact& c, int wheel, bool wheel_is_first) const {
  if (!(c.surface.mode & dContactFDir1)) return;
  const Eigen::Vector3d n = to_eigen(c.geom.normal), d1(c.fdir1[0], c.fdir1[1], c.fdir1[2]);
  const Eigen::Vector3d d2 = n.cross(d1);  // ODE's second friction direction
  const Eigen::Vector3d& drift = drift_[static_cast<std::size_t>(wheel)];
  const double sign = wheel_is_first ? -1.0 : 1.0;
  c.surface.mode |= dContactMotion1 | dContactMotion2;
  c.surface.motion1 = sign * std::clamp(kHoldGain * drift.dot(d1), -kHoldMaxSpeed, kHoldMaxSpeed);
  c.surface.motion2 = sign * std::clamp(kHoldGain * drift.dot(d2), -kHoldMaxSpeed, kHoldMaxSpeed);
}

}  // namespace mobmanip::sim::physics
