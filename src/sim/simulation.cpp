// The ODE world: the wiring of the step pipeline's stages (physics/: terrain, rover, differential), and
// for now the contacts, motors and the per-step state read-out.

#include "mobmanip/sim/simulation.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>

#include "mobmanip/angles.hpp"
#include "physics/geom_tag.hpp"
#include "physics/ode_convert.hpp"
#include "physics/ode_handles.hpp"
#include "physics/rover_builder.hpp"
#include "physics/terrain_builder.hpp"

namespace mobmanip::sim {
namespace {

using namespace physics;

void ode_init_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
  });
}

}  // namespace

Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

struct Simulation::Impl {
  WorldDescription world;
  RoverModel model;
  physics::WorldHandle ode_world;
  physics::JointGroupHandle contact_group;
  std::optional<physics::Terrain> terrain;
  physics::Rover rover;
  std::vector<double> joint_unwrapped, joint_prev;      // continuous angle tracking
  Eigen::Matrix3d level = Eigen::Matrix3d::Identity();  // simulated frame -> level frame of a slope
  bool sloped = false;
  std::vector<double> servo_integral;  // per joint, rad s

  RoverCommand command;
  RoverState state;
  StepTiming timing;
  SceneDescription scene;
  long step_count = 0;
  double contact_erp = 0.2, contact_cfm = 1e-5;
  std::vector<dContact> contact_buffer;
  std::vector<int> merge_count;
  int contacts_this_step = 0;
  std::array<bool, kWheelCount> wheel_touch{};
  std::array<Eigen::Vector3d, kWheelCount> wheel_contact_point{};
  std::array<double, kWheelCount> wheel_last_touch{};  // s, sim time of the last contact

  // ---------------------------------------------------------------------------------------------
  static void near_callback(void* data, dGeomID o1, dGeomID o2) { static_cast<Impl*>(data)->collide_pair(o1, o2); }

  void collide_pair(dGeomID o1, dGeomID o2) {
    dBodyID b1 = dGeomGetBody(o1), b2 = dGeomGetBody(o2);
    if (b1 && b2 && dAreConnectedExcluding(b1, b2, dJointTypeContact)) return;
    const double r1 = geom_bound(o1), r2 = geom_bound(o2);
    if (r1 > 0.0 && r2 > 0.0) {
      const dReal* c1 = dGeomGetPosition(o1);
      const dReal* c2 = dGeomGetPosition(o2);
      const double dx = c1[0] - c2[0], dy = c1[1] - c2[1], dz = c1[2] - c2[2];
      if (dx * dx + dy * dy + dz * dz > (r1 + r2) * (r1 + r2)) return;
    }
    const int max_n = world.contact.max_per_pair;
    int n = dCollide(o1, o2, max_n, &contact_buffer[0].geom, sizeof(dContact));
    if (n <= 0) return;
    const std::intptr_t t1 = geom_tag(o1), t2 = geom_tag(o2);
    const bool w1 = t1 >= kTagWheel0 && t1 < kTagWheel0 + kWheelCount,
               w2 = t2 >= kTagWheel0 && t2 < kTagWheel0 + kWheelCount;
    const int wheel = w1 ? static_cast<int>(t1 - kTagWheel0) : w2 ? static_cast<int>(t2 - kTagWheel0) : -1;
    if (wheel >= 0 && n > 1) n = merge_wheel_contacts(n);
    Eigen::Vector3d axle = Eigen::Vector3d::Zero();
    if (wheel >= 0) {
      dVector3 a;
      dJointGetHingeAxis(rover.wheel_joint[static_cast<std::size_t>(wheel)], a);
      axle = to_eigen(a);
      wheel_touch[static_cast<std::size_t>(wheel)] = true;
      wheel_contact_point[static_cast<std::size_t>(wheel)] = to_eigen(contact_buffer[0].geom.pos);
    }
    const auto& k = world.contact;
    for (int i = 0; i < n; ++i) {
      dContact& c = contact_buffer[static_cast<std::size_t>(i)];
      c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c.surface.soft_erp = contact_erp;
      c.surface.soft_cfm = contact_cfm;
      c.surface.bounce = 0.0;
      c.surface.bounce_vel = 0.0;
      if (wheel >= 0) {
        // fdir1 = the rolling direction: perpendicular to the axle and the contact normal
        const Eigen::Vector3d nrm = to_eigen(c.geom.normal);
        Eigen::Vector3d roll = axle.cross(nrm);
        const double len = roll.norm();
        if (len > 1e-6) {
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
        } else {
          c.surface.mu = std::min(k.mu, k.mu2);  // touching the wheel's flat side
        }
      } else {
        c.surface.mu = k.obstacle_mu;
      }
      dJointID j = dJointCreateContact(ode_world.get(), contact_group.get(), &c);
      dJointAttach(j, b1, b2);
    }
    contacts_this_step += n;
  }

  // A wheel is a point contact in the kinematic model (and a tyre's patch is short): the points ODE
  // puts on a cylinder's two rim edges are merged into one on the wheel's mid-plane when their normals
  // agree within ~15 deg (flat ground, a step's tread); points on different faces stay apart (a step's
  // edge and its tread). The merged point is the mean position at the largest depth.
  int merge_wheel_contacts(int n) {
    int out = 0;
    for (int i = 0; i < n; ++i) {
      const dContactGeom& c = contact_buffer[static_cast<std::size_t>(i)].geom;
      const Eigen::Vector3d ni = to_eigen(c.normal);
      int into = -1;
      for (int k = 0; k < out && into < 0; ++k)
        if (to_eigen(contact_buffer[static_cast<std::size_t>(k)].geom.normal).dot(ni) > 0.966) into = k;
      if (into < 0) {
        contact_buffer[static_cast<std::size_t>(out)].geom = c;
        merge_count[static_cast<std::size_t>(out)] = 1;
        ++out;
        continue;
      }
      dContactGeom& m = contact_buffer[static_cast<std::size_t>(into)].geom;
      const double w = 1.0 / ++merge_count[static_cast<std::size_t>(into)];
      for (int a = 0; a < 3; ++a) m.pos[a] += w * (c.pos[a] - m.pos[a]);
      if (c.depth > m.depth) {
        m.depth = c.depth;
        for (int a = 0; a < 3; ++a) m.normal[a] = c.normal[a];
      }
    }
    return out;
  }

  // ---------------------------------------------------------------------------------------------
  double hinge_angle(std::size_t j) const { return joint_unwrapped[j]; }

  void apply_command() {
    const double dt = world.physics.dt;
    for (int i = 0; i < kWheelCount; ++i) {
      const auto si = static_cast<std::size_t>(i);
      dJointSetHingeParam(rover.wheel_joint[si], dParamVel, command.wheel_rate[si]);
      dJointSetHingeParam(rover.wheel_joint[si], dParamFMax,
                          model.joints[static_cast<std::size_t>(model.wheel_joints[si])].effort);
      if (dJointID s = rover.steer_joint[si]) {
        const Joint& jt = model.joints[static_cast<std::size_t>(model.steer_joints[si])];
        const auto sj = static_cast<std::size_t>(model.steer_joints[si]);
        servo(s, jt, hinge_angle(sj), command.steer[si], 0.0, world.rover.steer_gain, dt, servo_integral[sj]);
      }
    }
    for (int i = 0; i < 5; ++i) {
      const int ji = model.arm_joints[static_cast<std::size_t>(i)];
      if (ji < 0 || !rover.joint_ids[static_cast<std::size_t>(ji)]) continue;
      const Joint& jt = model.joints[static_cast<std::size_t>(ji)];
      servo(rover.joint_ids[static_cast<std::size_t>(ji)], jt, hinge_angle(static_cast<std::size_t>(ji)),
            command.arm_q[i], command.arm_qd[i], world.rover.arm_gain, dt,
            servo_integral[static_cast<std::size_t>(ji)]);
    }
  }

  // position servo as a velocity motor: v = qd_ff + gain (target - q), capped by the joint's speed and
  // by what reaches the target in one step; the motor torque is capped by the joint's effort
  // plus an integral term (gain^2 / 4: critically damped) that removes the steady-state error an
  // iterative solver leaves when a joint carries a load (gravity on the arm); it is capped (anti-windup)
  static void servo(dJointID j, const Joint& jt, double q, double target, double qd_ff, double gain, double dt,
                    double& integral) {
    if (jt.type == JointType::Revolute && jt.upper > jt.lower) target = std::clamp(target, jt.lower, jt.upper);
    const double e = target - q;
    const double ki = 0.25 * gain * gain, cap = 0.3;
    integral = std::clamp(integral + e * dt, -cap / ki, cap / ki);
    double v = qd_ff + gain * e + ki * integral;
    const double vmax = jt.velocity > 0.0 ? jt.velocity : 10.0;
    v = std::clamp(v, -vmax, vmax);
    dJointSetHingeParam(j, dParamVel, v);
    dJointSetHingeParam(j, dParamFMax, jt.effort > 0.0 ? jt.effort : 50.0);
  }

  void step() {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    apply_command();
    contacts_this_step = 0;
    wheel_touch.fill(false);
    const auto static_space = reinterpret_cast<dGeomID>(terrain->static_space());
    if (terrain->uses_grid()) {
      for (dGeomID g : rover.geoms) terrain->grid().query(g, [&](dGeomID st) { collide_pair(g, st); });
    } else {
      for (dGeomID g : rover.geoms) dSpaceCollide2(g, static_space, this, &near_callback);
    }
    if (!terrain->dynamic_obstacles().empty()) {
      dSpaceCollide(terrain->dynamic_space(), this, &near_callback);
      for (const auto& d : terrain->dynamic_obstacles()) {
        if (terrain->uses_grid())
          terrain->grid().query(d.geom, [&](dGeomID st) { collide_pair(d.geom, st); });
        else
          dSpaceCollide2(d.geom, static_space, this, &near_callback);
      }
      dSpaceCollide2(reinterpret_cast<dGeomID>(terrain->dynamic_space()), reinterpret_cast<dGeomID>(rover.space.get()),
                     this, &near_callback);
    }
    const auto t1 = Clock::now();
    dWorldQuickStep(ode_world.get(), world.physics.dt);
    dJointGroupEmpty(contact_group.get());
    const auto t2 = Clock::now();
    ++step_count;
    read_state();
    timing.collide_s += std::chrono::duration<double>(t1 - t0).count();
    timing.solve_s += std::chrono::duration<double>(t2 - t1).count();
    timing.state_s += std::chrono::duration<double>(Clock::now() - t2).count();
    timing.contacts += contacts_this_step;
  }

  void track_joints() {
    for (std::size_t j = 0; j < rover.joint_ids.size(); ++j) {
      if (!rover.joint_ids[j]) continue;
      if (model.joints[j].type == JointType::Prismatic) {
        joint_unwrapped[j] = dJointGetSliderPosition(rover.joint_ids[j]);
        continue;
      }
      const double a = dJointGetHingeAngle(rover.joint_ids[j]);
      double d = a - joint_prev[j];
      if (d > kPi) d -= 2.0 * kPi;
      if (d < -kPi) d += 2.0 * kPi;
      joint_unwrapped[j] += d;
      joint_prev[j] = a;
    }
  }

  double joint_rate(int j) const {
    const dJointID id = rover.joint_ids[static_cast<std::size_t>(j)];
    if (!id) return 0.0;
    return model.joints[static_cast<std::size_t>(j)].type == JointType::Prismatic ? dJointGetSliderPositionRate(id)
                                                                                  : dJointGetHingeAngleRate(id);
  }

  void read_state() {
    track_joints();
    RoverState& s = state;
    s.time = step_count * world.physics.dt;
    s.body = rover.link_pose(0);
    const Eigen::Vector3d rpy = roll_pitch_yaw(s.body.rotation);
    s.roll = rpy.x();
    s.pitch = rpy.y();
    s.yaw = rpy.z();
    if (sloped) {  // on a slope: roll and pitch against the tilted gravity; yaw stays the heading on the ground
      const Eigen::Vector3d level_rpy = roll_pitch_yaw(level * s.body.rotation);
      s.roll = level_rpy.x();
      s.pitch = level_rpy.y();
    }
    const dBodyID rb = rover.bodies[static_cast<std::size_t>(rover.root_body)].id;
    dVector3 v;
    dBodyGetPointVel(rb, s.body.translation.x(), s.body.translation.y(), s.body.translation.z(), v);
    s.linear_velocity = to_eigen(v);
    s.angular_velocity = to_eigen(dBodyGetAngularVel(rb));
    for (int i = 0; i < kWheelCount; ++i) {
      const auto si = static_cast<std::size_t>(i);
      const auto wj = static_cast<std::size_t>(model.wheel_joints[si]);
      s.wheel_rate[si] = dJointGetHingeAngleRate(rover.wheel_joint[si]);
      s.wheel_angle[si] = joint_unwrapped[wj];
      s.steer[si] =
          model.steer_joints[si] >= 0 ? joint_unwrapped[static_cast<std::size_t>(model.steer_joints[si])] : 0.0;
      s.wheel_centre[si] = rover.link_pose(model.joints[wj].child_link).translation;
      // a wheel counts as in contact if it touched within the last 0.1 s (contacts flicker on rough ground)
      if (wheel_touch[si]) {
        wheel_last_touch[si] = s.time;
        s.wheel_ground[si] = wheel_contact_point[si];
      }
      s.wheel_contact[si] = step_count > 0 && s.time - wheel_last_touch[si] <= 0.1;
      if (!s.wheel_contact[si])
        s.wheel_ground[si] = s.wheel_centre[si] - model.geometry.wheel_radius[si] * Eigen::Vector3d::UnitZ();
    }
    for (int side = 0; side < 2; ++side) {
      const int rj = model.rocker_joints[static_cast<std::size_t>(side)],
                bj = model.bogie_joints[static_cast<std::size_t>(side)];
      s.rocker[static_cast<std::size_t>(side)] = rj >= 0 ? joint_unwrapped[static_cast<std::size_t>(rj)] : 0.0;
      s.bogie[static_cast<std::size_t>(side)] = bj >= 0 ? joint_unwrapped[static_cast<std::size_t>(bj)] : 0.0;
    }
    for (int i = 0; i < 5; ++i) {
      const int aj = model.arm_joints[static_cast<std::size_t>(i)];
      s.arm_q[i] = aj >= 0 ? joint_unwrapped[static_cast<std::size_t>(aj)] : 0.0;
    }
    s.tool = model.tool_link >= 0 ? rover.link_pose(model.tool_link).translation : s.body.translation;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (const auto& b : rover.bodies) {
      com += b.mass * to_eigen(dBodyGetPosition(b.id));
      mass += b.mass;
    }
    s.com = com / mass;
    s.contacts = contacts_this_step;
  }
};

// -------------------------------------------------------------------------------------------------
Simulation::Simulation(const WorldDescription& world, const RoverModel& model) : impl_(std::make_unique<Impl>()) {
  ode_init_once();
  Impl& m = *impl_;
  // quickstep reorders its constraint rows with ODE's process-wide random generator: reseed it so that a
  // run does not depend on what ran before it in the same process (two Simulations stepped in turn in
  // one process still share it)
  dRandSetSeed(static_cast<unsigned long>(world.seed));
  m.world = world;
  m.model = model;
  apply_rover_overrides(world.rover, m.model);
  const auto& ph = world.physics;
  m.ode_world.reset(dWorldCreate());
  m.sloped = ph.slope != 0.0;
  m.level = slope_rotation(ph);
  const Eigen::Vector3d g = effective_gravity(ph);
  dWorldSetGravity(m.ode_world.get(), g.x(), g.y(), g.z());
  dWorldSetERP(m.ode_world.get(), ph.erp);
  dWorldSetCFM(m.ode_world.get(), ph.cfm);
  dWorldSetQuickStepNumIterations(m.ode_world.get(), ph.iterations);
  dWorldSetQuickStepW(m.ode_world.get(), ph.sor);
  dWorldSetContactSurfaceLayer(m.ode_world.get(), world.contact.surface_layer);
  dWorldSetContactMaxCorrectingVel(m.ode_world.get(), world.contact.max_correcting_vel);
  dWorldSetAutoDisableFlag(m.ode_world.get(), 0);
  // soft contact from a spring-damper: ERP = h k / (h k + c), CFM = 1 / (h k + c)
  const double hk = ph.dt * world.contact.stiffness, c = world.contact.damping;
  m.contact_erp = hk / (hk + c);
  m.contact_cfm = 1.0 / (hk + c);

  m.contact_group.reset(dJointGroupCreate(0));
  m.contact_buffer.resize(static_cast<std::size_t>(std::max(1, world.contact.max_per_pair)));
  m.merge_count.resize(m.contact_buffer.size());

  m.terrain.emplace(m.world, m.ode_world.get(), m.scene, static_cast<int>(m.model.links.size()));
  m.rover = build_rover(m.model, m.world.rover, *m.terrain, m.ode_world.get(), m.world.path);
  const std::size_t nj = m.model.joints.size();
  m.joint_unwrapped.assign(nj, 0.0);
  for (std::size_t j = 0; j < nj; ++j)
    if (m.rover.joint_ids[j]) m.joint_unwrapped[j] = m.rover.joint_initial[j];
  m.joint_prev.assign(nj, 0.0);
  m.servo_integral.assign(nj, 0.0);
  add_rover_to_scene(m.model, m.scene);
  for (const auto& d : m.terrain->dynamic_obstacles()) m.scene.body_names.push_back(d.name);
  m.read_state();
  m.command.steer.fill(0.0);
  m.command.arm_q = m.state.arm_q;
}

Simulation::~Simulation() = default;

void Simulation::set_command(const RoverCommand& command) {
  impl_->command = command;
}
void Simulation::step() {
  impl_->step();
}
const RoverState& Simulation::state() const {
  return impl_->state;
}
const RoverModel& Simulation::model() const {
  return impl_->model;
}
const WorldDescription& Simulation::world() const {
  return impl_->world;
}
double Simulation::dt() const {
  return impl_->world.physics.dt;
}
long Simulation::steps() const {
  return impl_->step_count;
}

bool Simulation::finite() const {
  for (const auto& b : impl_->rover.bodies) {
    const dReal* p = dBodyGetPosition(b.id);
    const dReal* v = dBodyGetLinearVel(b.id);
    const dReal* w = dBodyGetAngularVel(b.id);
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(p[i]) || !std::isfinite(v[i]) || !std::isfinite(w[i])) return false;
  }
  return true;
}

void Simulation::max_speeds(double& linear, double& angular) const {
  linear = angular = 0.0;
  for (const auto& b : impl_->rover.bodies) {
    linear = std::max(linear, to_eigen(dBodyGetLinearVel(b.id)).norm());
    if (!b.wheel) angular = std::max(angular, to_eigen(dBodyGetAngularVel(b.id)).norm());  // wheels spin by design
  }
}

const StepTiming& Simulation::timing() const {
  return impl_->timing;
}

double Simulation::joint_position(int joint) const {
  return impl_->joint_unwrapped[static_cast<std::size_t>(joint)];
}
double Simulation::joint_rate(int joint) const {
  return impl_->joint_rate(joint);
}
Frame Simulation::link_pose(int link) const {
  return impl_->rover.link_pose(link);
}
double Simulation::terrain_height(double x, double y) const {
  return impl_->terrain->height(x, y);
}
const SceneDescription& Simulation::scene() const {
  return impl_->scene;
}

void Simulation::scene_poses(ScenePoses& poses) const {
  const Impl& m = *impl_;
  poses.time = m.state.time;
  poses.bodies.resize(m.model.links.size() + m.terrain->dynamic_obstacles().size());
  for (std::size_t l = 0; l < m.model.links.size(); ++l) poses.bodies[l] = m.rover.link_pose(static_cast<int>(l));
  for (std::size_t d = 0; d < m.terrain->dynamic_obstacles().size(); ++d) {
    const dBodyID b = m.terrain->dynamic_obstacles()[d].body;
    poses.bodies[m.model.links.size() + d] =
        Frame{to_eigen_rotation(dBodyGetRotation(b)), to_eigen(dBodyGetPosition(b))};
  }
  poses.focus = m.state.body.translation;
  poses.focus_yaw = m.state.yaw;
}

}  // namespace mobmanip::sim
