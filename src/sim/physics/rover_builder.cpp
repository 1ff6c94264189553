// The rover in ODE: bodies from rigid link groups, collision geoms, joints, the differential.

#include "rover_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "../terrain.hpp"
#include "differential.hpp"
#include "geom_tag.hpp"
#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/link_tree.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "ode_convert.hpp"
#include "terrain_builder.hpp"

namespace mobmanip::sim::physics {
namespace {

std::size_t idx(int i) {
  return static_cast<std::size_t>(i);
}

// the rover's forward kinematics at spawn: every link's world pose with the joints at `q` (rad or m, one
// per model joint; empty = all 0) and link 0 at `base`
std::vector<Frame> link_poses(const LinkTree& tree, const std::vector<double>& q, const Frame& base) {
  LinkTreeData data(tree);
  if (q.empty())
    forward_kinematics(tree, data, base);
  else
    forward_kinematics(tree, data, Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())),
                       base);
  return data.pose;
}

// the links grouped into body `body`, in index order
std::vector<int> body_links(const Rover& r, int body) {
  std::vector<int> links;
  for (std::size_t l = 0; l < r.link_body.size(); ++l)
    if (r.link_body[l] == body) links.push_back(static_cast<int>(l));
  return links;
}

// joints that make no ODE joint: fixed ones, and the rockers and bogies when the suspension is locked
// (their links are then merged into the chassis body, perfectly rigid at the spawn angle 0)
bool rigid(const RoverModel& model, bool suspension_locked, std::size_t j) {
  if (model.joints[j].type == JointType::Fixed) return true;
  if (!suspension_locked) return false;
  const int ji = static_cast<int>(j);
  return std::find(model.rocker_joints.begin(), model.rocker_joints.end(), ji) != model.rocker_joints.end() ||
         std::find(model.bogie_joints.begin(), model.bogie_joints.end(), ji) != model.bogie_joints.end();
}

void check_rover_model(const RoverModel& model, const std::string& world_path) {
  if (model.links.empty()) throw InputError(world_path + ": the rover model has no links");
  for (int i = 0; i < kWheelCount; ++i)
    if (model.wheel_joints[idx(i)] < 0 || model.wheel_joints[idx(i)] >= static_cast<int>(model.joints.size()))
      throw InputError(world_path + ": the rover model lacks wheel_" + std::to_string(i + 1) + "_joint");
}

// links joined by fixed (or locked) joints form one body; bodies in depth-first order from link 0
void group_links_into_bodies(const RoverModel& model, bool suspension_locked, Rover& r) {
  const std::size_t nl = model.links.size();
  r.link_body.assign(nl, -1);
  r.link_in_root.assign(nl, Frame{});
  std::vector<std::vector<int>> child_joints(nl);
  for (std::size_t j = 0; j < model.joints.size(); ++j)
    child_joints[idx(model.joints[j].parent_link)].push_back(static_cast<int>(j));
  std::vector<int> stack{0};
  r.bodies.push_back(RoverBody{nullptr, 0, Eigen::Vector3d::Zero(), 0.0, false});
  r.link_body[0] = 0;
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    for (int j : child_joints[idx(l)]) {
      const Joint& jt = model.joints[idx(j)];
      const auto c = idx(jt.child_link);
      if (rigid(model, suspension_locked, idx(j))) {
        r.link_body[c] = r.link_body[idx(l)];
        r.link_in_root[c] = r.link_in_root[idx(l)] * jt.origin;
      } else {
        r.bodies.push_back(RoverBody{nullptr, jt.child_link, Eigen::Vector3d::Zero(), 0.0, false});
        r.link_body[c] = static_cast<int>(r.bodies.size()) - 1;
      }
      stack.push_back(jt.child_link);
    }
  }
}

// initial joint positions: the arm at arm.q (checked against the joint limits), everything else at 0
std::vector<double> initial_joint_positions(const RoverModel& model, const RoverSpawn& spawn) {
  std::vector<double> q0(model.joints.size(), 0.0);
  if (!spawn.has_arm_q) return q0;
  if (spawn.arm_q.size() != model.arm_dof())
    throw InputError("option --set: arm.q has " + std::to_string(spawn.arm_q.size()) + " values; the rover's arm has " +
                     std::to_string(model.arm_dof()) + " joints");
  for (int i = 0; i < model.arm_dof(); ++i) {
    const int aj = model.arm_joints[idx(i)];
    const Joint& jt = model.joints[idx(aj)];
    const double q = spawn.arm_q[i];
    if (jt.type != JointType::Continuous && jt.upper > jt.lower && (q < jt.lower || q > jt.upper))
      throw InputError("option --set: arm.q: joint " + std::to_string(i + 1) + " (" + jt.name +
                       ") = " + std::to_string(q) + " rad is outside its limits [" + std::to_string(jt.lower) + ", " +
                       std::to_string(jt.upper) + "]");
    q0[idx(aj)] = q;
  }
  return q0;
}

// spawn: the body frame at the requested pose, lifted so the lowest wheel clears the terrain
Frame spawn_base(const RoverModel& model, const LinkTree& tree, const RoverSpawn& spawn, const std::vector<double>& q0,
                 const Terrain& terrain) {
  Frame base{rotation_from_rpy(spawn.rpy), spawn.position};
  base.translation.z() = 0.0;
  const std::vector<Frame> T0 = link_poses(tree, q0, base);
  double lift = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kWheelCount; ++i) {
    const int wl = model.joints[idx(model.wheel_joints[idx(i)])].child_link;
    const Eigen::Vector3d c = T0[idx(wl)].translation;
    const double r = model.geometry.wheel_radius[idx(i)];
    lift = std::max(lift, terrain.height(c.x(), c.y()) + spawn.clearance + r - c.z());
  }
  base.translation.z() = lift + spawn.position.z();
  return base;
}

// ODE bodies with the mass properties of their links, in the root link frame, placed by T
void create_bodies(const RoverModel& model, const LinkTree& tree, const std::vector<Frame>& T, dWorldID world,
                   Rover& r) {
  for (std::size_t b = 0; b < r.bodies.size(); ++b) {
    // mass, centre of mass and inertia about it of the body's links, in its root link frame
    CompositeInertial mp = composite_inertial(tree, r.link_in_root, body_links(r, static_cast<int>(b)));
    if (mp.mass < 1e-6) mp.com = Eigen::Vector3d::Zero();  // massless: the root link's origin
    // a massless link: a token mass so ODE has something to integrate
    r.bodies[b].mass = mp.mass < 1e-6 ? 0.01 : mp.mass;
    r.bodies[b].com = mp.com;
    // keep the tensor positive definite (tiny links, rounding in the URDF)
    const double floor_value = 1e-6 * std::max(1.0, mp.inertia.trace());
    const Eigen::Matrix3d I = mp.inertia + floor_value * Eigen::Matrix3d::Identity();
    dBodyID id = dBodyCreate(world);
    dMass mass;
    dMassSetParameters(&mass, r.bodies[b].mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(id, &mass);
    const Frame& root = T[idx(r.bodies[b].root_link)];
    set_body_pose(id, Frame{root.rotation, root.rotation * r.bodies[b].com + root.translation});
    dBodySetAutoDisableFlag(id, 0);
    r.bodies[b].id = id;
  }
  r.root_body = r.link_body[0];
  for (int wj : model.wheel_joints) r.bodies[idx(r.link_body[idx(model.joints[idx(wj)].child_link)])].wheel = true;
}

// one collision geom in `space` (null for a mesh the model lacks); `bound`: its bounding sphere, m
dGeomID create_collision_geom(const RoverModel& model, const Geometry& geo, dSpaceID space, Rover& r, double& bound) {
  bound = 0.0;
  switch (geo.type) {
    case GeometryType::Box:
      bound = 0.5 * geo.box_size.norm();
      return dCreateBox(space, geo.box_size.x(), geo.box_size.y(), geo.box_size.z());
    case GeometryType::Cylinder:
      bound = std::hypot(geo.radius, 0.5 * geo.length);
      return dCreateCylinder(space, geo.radius, geo.length);
    case GeometryType::Sphere: bound = geo.radius; return dCreateSphere(space, geo.radius);
    case GeometryType::Mesh: break;
  }
  if (geo.mesh < 0 || geo.mesh >= static_cast<int>(model.meshes.size())) return nullptr;
  const Mesh& mesh = model.meshes[idx(geo.mesh)];
  if (mesh.indices.size() < 3) return nullptr;
  for (const auto& v : mesh.vertices) bound = std::max(bound, static_cast<double>(v.norm()));
  dTriMeshDataID td = r.trimesh_data.emplace_back(dGeomTriMeshDataCreate()).get();
  dGeomTriMeshDataBuildSingle(td, mesh.vertices.data(), sizeof(Eigen::Vector3f), static_cast<int>(mesh.vertices.size()),
                              mesh.indices.data(), static_cast<int>(mesh.indices.size()), 3 * sizeof(std::uint32_t));
  return dCreateTriMesh(space, td, nullptr, nullptr, nullptr);
}

// collision geoms, in the body (centre-of-mass) frame, tagged (wheel i: kTagWheel0 + i)
void create_geoms(const RoverModel& model, Rover& r) {
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    const RoverBody& b = r.bodies[idx(r.link_body[l])];
    std::intptr_t tag = kTagRover;
    for (int i = 0; i < kWheelCount; ++i)
      if (model.joints[idx(model.wheel_joints[idx(i)])].child_link == static_cast<int>(l)) tag = kTagWheel0 + i;
    for (const Geometry& geo : model.links[l].collisions) {
      double bound = 0.0;
      dGeomID g = create_collision_geom(model, geo, r.space.get(), r, bound);
      if (!g) continue;
      dGeomSetBody(g, b.id);
      const Frame off = r.link_in_root[l] * geo.origin;
      dGeomSetOffsetPosition(g, off.translation.x() - b.com.x(), off.translation.y() - b.com.y(),
                             off.translation.z() - b.com.z());
      dMatrix3 R;
      to_ode_rotation(off.rotation, R);
      dGeomSetOffsetRotation(g, R);
      dGeomSetData(g, tag_ptr(tag, bound));
      r.geoms.push_back(g);
    }
  }
}

// hinges and sliders between the bodies, at the joints' places in T; ODE measures from the spawn position
dJointID create_joint(const Joint& jt, double q0, const Frame& Tp, dBodyID parent, dBodyID child, dWorldID world) {
  const Frame Tj = Tp * jt.origin;
  const Eigen::Vector3d axis = (Tj.rotation * jt.axis).normalized();
  dJointID id;
  if (jt.type == JointType::Prismatic) {
    id = dJointCreateSlider(world, nullptr);
    dJointAttach(id, child, parent);
    dJointSetSliderAxis(id, axis.x(), axis.y(), axis.z());
    if (jt.upper > jt.lower) {
      dJointSetSliderParam(id, dParamLoStop, jt.lower - q0);
      dJointSetSliderParam(id, dParamHiStop, jt.upper - q0);
    }
  } else {
    id = dJointCreateHinge(world, nullptr);
    dJointAttach(id, child, parent);  // body1 = child: angle and rate are the child's about the axis
    dJointSetHingeAnchor(id, Tj.translation.x(), Tj.translation.y(), Tj.translation.z());
    dJointSetHingeAxis(id, axis.x(), axis.y(), axis.z());
    if (jt.type == JointType::Revolute && jt.upper > jt.lower) {
      dJointSetHingeParam(id, dParamLoStop, std::max(jt.lower - q0, -kPi));
      dJointSetHingeParam(id, dParamHiStop, std::min(jt.upper - q0, kPi));
    }
  }
  return id;
}

void create_joints(const RoverModel& model, bool suspension_locked, const std::vector<Frame>& T, dWorldID world,
                   Rover& r) {
  r.joint_ids.assign(model.joints.size(), nullptr);
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& jt = model.joints[j];
    if (rigid(model, suspension_locked, j)) continue;
    dBodyID parent = r.bodies[idx(r.link_body[idx(jt.parent_link)])].id;
    dBodyID child = r.bodies[idx(r.link_body[idx(jt.child_link)])].id;
    r.joint_ids[j] = create_joint(jt, r.joint_initial[j], T[idx(jt.parent_link)], parent, child, world);
  }
}

// the handles of the wheel and steering joints; friction on the passive ones
void wire_joints(const RoverModel& model, const RoverSpawn& spawn, Rover& r) {
  for (int i = 0; i < kWheelCount; ++i) {
    r.wheel_joint[idx(i)] = r.joint_ids[idx(model.wheel_joints[idx(i)])];
    const int sj = model.steer_joints[idx(i)];
    r.steer_joint[idx(i)] = sj >= 0 ? r.joint_ids[idx(sj)] : nullptr;
  }
  // passive joints (rockers, bogies, anything not actuated): a little Coulomb friction via a zero-velocity
  // motor (the actuators replace it on the joints they drive)
  for (std::size_t j = 0; j < model.joints.size(); ++j) {
    if (!r.joint_ids[j] || model.joints[j].type == JointType::Prismatic) continue;
    dJointSetHingeParam(r.joint_ids[j], dParamVel, 0.0);
    dJointSetHingeParam(r.joint_ids[j], dParamFMax, spawn.passive_friction);
  }
}

SceneMesh visual_mesh(const RoverModel& model, const Geometry& g, bool& ok) {
  ok = true;
  SceneMesh mesh;
  switch (g.type) {
    case GeometryType::Box: return detail::box_mesh(g.box_size);
    case GeometryType::Cylinder: return detail::cylinder_mesh(g.radius, g.length);
    case GeometryType::Sphere: return detail::sphere_mesh(g.radius);
    case GeometryType::Mesh: break;
  }
  if (g.mesh < 0 || g.mesh >= static_cast<int>(model.meshes.size())) {
    ok = false;
    return mesh;
  }
  const Mesh& m = model.meshes[idx(g.mesh)];
  mesh.vertices = m.vertices;
  mesh.normals = m.normals;
  mesh.indices = m.indices;
  return mesh;
}

}  // namespace

Frame Rover::body_frame(std::size_t b) const {
  const dBodyID id = bodies[b].id;
  const Eigen::Matrix3d R = to_eigen_rotation(dBodyGetRotation(id));
  return Frame{R, to_eigen(dBodyGetPosition(id)) - R * bodies[b].com};  // the root link's frame
}

Frame Rover::link_pose(int l) const {
  return body_frame(idx(link_body[idx(l)])) * link_in_root[idx(l)];
}

void apply_rover_overrides(const RoverSpawn& spawn, RoverModel& model) {
  if (spawn.wheel_radius > 0.0) {
    for (int i = 0; i < kWheelCount; ++i) {
      model.geometry.wheel_radius[idx(i)] = spawn.wheel_radius;
      const int wj = model.wheel_joints[idx(i)];
      if (wj < 0) continue;
      Link& wl = model.links[idx(model.joints[idx(wj)].child_link)];
      for (auto* list : {&wl.collisions, &wl.visuals})
        for (auto& g : *list)
          if (g.type == GeometryType::Cylinder || g.type == GeometryType::Sphere) g.radius = spawn.wheel_radius;
    }
  }
  if (spawn.wheel_torque > 0.0)
    for (int wj : model.wheel_joints)
      if (wj >= 0) model.joints[idx(wj)].effort = spawn.wheel_torque;
  if (spawn.no_load_speed > 0.0) model.wheel_no_load_speed = spawn.no_load_speed;
}

Rover build_rover(const RoverModel& model, const RoverSpawn& spawn, const Terrain& terrain, dWorldID world,
                  const std::string& world_path) {
  check_rover_model(model, world_path);
  Rover r;
  r.space.reset(dSimpleSpaceCreate(nullptr));
  group_links_into_bodies(model, spawn.suspension_locked, r);
  r.joint_initial = initial_joint_positions(model, spawn);
  const LinkTree tree(model);
  const std::vector<Frame> T =
      link_poses(tree, r.joint_initial, spawn_base(model, tree, spawn, r.joint_initial, terrain));
  create_bodies(model, tree, T, world, r);
  create_geoms(model, r);
  create_joints(model, spawn.suspension_locked, T, world, r);
  wire_joints(model, spawn, r);
  // not when the suspension is locked: the rockers are then part of the chassis
  r.diff_bar = build_differential(model, r, T[0].rotation, world);
  return r;
}

void add_rover_to_scene(const RoverModel& model, SceneDescription& scene) {
  for (std::size_t l = 0; l < model.links.size(); ++l) {
    scene.body_names.push_back(model.links[l].name);
    for (const Geometry& g : model.links[l].visuals) {
      bool ok = true;
      SceneMesh mesh = visual_mesh(model, g, ok);
      if (!ok) continue;
      scene.meshes.push_back(std::move(mesh));
      SceneObject o;
      o.mesh = static_cast<int>(scene.meshes.size()) - 1;
      o.body = static_cast<int>(l);
      o.local = g.origin;
      o.rgba = g.rgba;
      scene.objects.push_back(o);
    }
  }
}

}  // namespace mobmanip::sim::physics
