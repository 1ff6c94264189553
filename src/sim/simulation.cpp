// The ODE world: rover bodies and joints from the RoverModel, terrain, contacts, motors, the
// rocker differential linkage, and the per-step state read-out.

#include "mobmanip/sim/simulation.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <mutex>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"
#include "static_grid.hpp"
#include "terrain.hpp"

namespace mobmanip::sim {
namespace {

// what a geom is, stored in its user data as (tag + 1)
enum GeomTag : std::intptr_t { kTagWheel0 = 0, kTagRover = 16, kTagStatic = 32, kTagDynamic = 48 };

// The user data of a geom packs its tag (low 8 bits, + 1) and the radius of a sphere about its origin
// that bounds it (micrometres, the bits above; 0 = unbounded: planes, heightfields). The broad phase
// tests bounding boxes; the spheres reject most of the pairs whose boxes overlap only by their corners
// before the (costly, for convex rocks: libccd) narrow phase runs.
// The radius is clamped to [0, kMaxBoundRadius] before the conversion (world limits keep real geoms far
// inside it), and the bits are packed unsigned: no overflow, no shift of a negative value.
constexpr double kMaxBoundRadius = 1e9;  // m: 1e15 micrometres, well within 55 bits
void* tag_ptr(std::intptr_t tag, double bound_radius = 0.0) {
  const double r_m = std::isfinite(bound_radius) ? std::clamp(bound_radius, 0.0, kMaxBoundRadius) : kMaxBoundRadius;
  const auto r = static_cast<std::uintptr_t>(std::llround(r_m * 1e6));
  return reinterpret_cast<void*>((r << 8) | static_cast<std::uintptr_t>(tag + 1));
}
std::intptr_t geom_tag(dGeomID g) {
  return (reinterpret_cast<std::intptr_t>(dGeomGetData(g)) & 0xff) - 1;
}
double geom_bound(dGeomID g) {
  return static_cast<double>(reinterpret_cast<std::uintptr_t>(dGeomGetData(g)) >> 8) * 1e-6;
}

void ode_init_once() {
  static std::once_flag flag;
  std::call_once(flag, [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
  });
}

Eigen::Vector3d to_eigen(const dReal* v) {
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Matrix3d to_eigen_rotation(const dReal* r) {  // ODE dMatrix3 is row-major 3x4
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

void to_ode_rotation(const Eigen::Matrix3d& m, dMatrix3 r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r[i * 4 + j] = m(i, j);
    r[i * 4 + 3] = 0.0;
  }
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
  dWorldID ode_world = nullptr;
  dSpaceID static_space = nullptr, rover_space = nullptr, dynamic_space = nullptr;
  dJointGroupID contact_group = nullptr;

  // rover bodies: one per group of links joined by fixed joints
  struct Body {
    dBodyID id = nullptr;
    int root_link = -1;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  // centre of mass in the root link frame
    double mass = 0.0;
    bool wheel = false;
  };
  std::vector<Body> bodies;
  std::vector<int> link_body;                       // body of each link
  std::vector<Frame> link_in_root;                  // link frame in its body's root link frame
  std::vector<dJointID> joint_ids;                  // per model joint (null for fixed)
  std::vector<double> joint_unwrapped, joint_prev;  // continuous angle tracking
  std::vector<double> joint_initial;  // joint angle at spawn (arm.q; else 0): ODE's hinge angle reads 0 there
  Eigen::Matrix3d level = Eigen::Matrix3d::Identity();  // simulated frame -> level frame of a slope
  bool sloped = false;
  std::vector<double> servo_integral;  // per joint, rad s
  std::vector<dGeomID> rover_geoms;
  std::array<dJointID, kWheelCount> wheel_joint{}, steer_joint{};
  std::array<int, 5> arm_joint_index{};
  dBodyID diff_bar = nullptr;
  int root_body = 0;

  // static and dynamic obstacles
  std::vector<dGeomID> static_geoms;
  detail::StaticGrid grid;  // broad phase against the static geoms (physics space "grid")
  bool use_grid = true;
  struct DynamicObstacle {
    dBodyID body;
    dGeomID geom;
    std::string name;
  };
  std::vector<DynamicObstacle> dynamic_obstacles;
  std::deque<detail::HeightGrid> grids;         // heights (ODE keeps pointers into them)
  std::deque<std::vector<double>> ode_heights;  // heights in ODE's sample order
  std::vector<dHeightfieldDataID> hf_data;
  struct ConvexData {
    std::vector<dReal> planes, points;
    std::vector<unsigned int> polygons;
    std::vector<int> indices;  // trimesh
  };
  std::deque<ConvexData> convex_data;
  std::vector<dTriMeshDataID> trimesh_data;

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

  ~Impl() {
    if (contact_group) dJointGroupDestroy(contact_group);
    if (ode_world) dWorldDestroy(ode_world);
    // destroying a space destroys the geoms in it (cleanup mode 1, the default)
    if (rover_space) dSpaceDestroy(rover_space);
    if (dynamic_space) dSpaceDestroy(dynamic_space);
    if (static_space) dSpaceDestroy(static_space);
    for (auto d : hf_data) dGeomHeightfieldDataDestroy(d);
    for (auto d : trimesh_data) dGeomTriMeshDataDestroy(d);
  }

  [[noreturn]] void fail(const std::string& msg) const { throw InputError(world.path + ": " + msg); }

  // ---------------------------------------------------------------------------------------------
  void apply_model_overrides() {
    const auto& r = world.rover;
    if (r.wheel_radius > 0.0) {
      for (int i = 0; i < kWheelCount; ++i) {
        model.geometry.wheel_radius[static_cast<std::size_t>(i)] = r.wheel_radius;
        const int wj = model.wheel_joints[static_cast<std::size_t>(i)];
        if (wj < 0) continue;
        Link& wl = model.links[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(wj)].child_link)];
        for (auto* list : {&wl.collisions, &wl.visuals})
          for (auto& g : *list)
            if (g.type == GeometryType::Cylinder || g.type == GeometryType::Sphere) g.radius = r.wheel_radius;
      }
    }
    if (r.wheel_torque > 0.0)
      for (int wj : model.wheel_joints)
        if (wj >= 0) model.joints[static_cast<std::size_t>(wj)].effort = r.wheel_torque;
  }

  // joints that make no ODE joint: fixed ones, and the rockers and bogies when the suspension is locked
  // (their links are then merged into the chassis body, perfectly rigid at the spawn angle 0)
  bool rigid(std::size_t j) const {
    if (model.joints[j].type == JointType::Fixed) return true;
    if (!world.rover.suspension_locked) return false;
    const int ji = static_cast<int>(j);
    return std::find(model.rocker_joints.begin(), model.rocker_joints.end(), ji) != model.rocker_joints.end() ||
           std::find(model.bogie_joints.begin(), model.bogie_joints.end(), ji) != model.bogie_joints.end();
  }

  // world pose of every link at the zero configuration, the body placed at `base`
  std::vector<Frame> zero_pose_links(const Frame& base) const {
    std::vector<Frame> T(model.links.size());
    std::vector<bool> done(model.links.size(), false);
    T[0] = base;
    done[0] = true;
    for (bool progress = true; progress;) {
      progress = false;
      for (const auto& j : model.joints) {
        const auto p = static_cast<std::size_t>(j.parent_link), c = static_cast<std::size_t>(j.child_link);
        if (done[p] && !done[c]) {
          T[c] = T[p] * j.origin;
          const double q0 =
              joint_initial.empty() ? 0.0 : joint_initial[static_cast<std::size_t>(&j - model.joints.data())];
          if (q0 != 0.0) {
            if (j.type == JointType::Prismatic)
              T[c].translation += T[c].rotation * (q0 * j.axis.normalized());
            else
              T[c].rotation = T[c].rotation * Eigen::AngleAxisd(q0, j.axis.normalized()).toRotationMatrix();
          }
          done[c] = true;
          progress = true;
        }
      }
    }
    return T;
  }

  // the static and dynamic world, in the order of its elements (the order fixes the random draws)
  void build_terrain() {
    build_ground();
    build_stairs();
    build_ramps();
    build_boxes();
    build_rocks();
    build_markers();
  }

  void build_ground() {
    const Eigen::Vector2d spawn = world.rover.position.head<2>();
    if (world.ground.enabled) {
      dGeomID g = dCreatePlane(static_space, 0, 0, 1, world.ground.height);
      dGeomSetData(g, tag_ptr(kTagStatic));
      static_geoms.push_back(g);
    }
    for (const auto& spec : world.heightfields) {
      grids.push_back(detail::make_height_grid(spec, spawn, world.path));
      const detail::HeightGrid& hg = grids.back();
      // ODE's heightfield: local x = width (world x), local z = depth, heights along local y. A rotation
      // of +90 deg about x maps local y to world z and local z to world -y, so ODE row j is world row ny-1-j.
      std::vector<double>& h = ode_heights.emplace_back(hg.heights.size());
      for (int j = 0; j < hg.ny; ++j)
        for (int i = 0; i < hg.nx; ++i)
          h[static_cast<std::size_t>(j * hg.nx + i)] =
              hg.heights[static_cast<std::size_t>((hg.ny - 1 - j) * hg.nx + i)];
      dHeightfieldDataID d = dGeomHeightfieldDataCreate();
      hf_data.push_back(d);
      const double thickness = std::max(1.0, hg.max_height - hg.min_height);
      dGeomHeightfieldDataBuildDouble(d, h.data(), 0, hg.size_x, hg.size_y, hg.nx, hg.ny, 1.0, 0.0, thickness, 0);
      dGeomHeightfieldDataSetBounds(d, hg.min_height, hg.max_height);
      dGeomID g = dCreateHeightfield(static_space, d, 1);
      dMatrix3 R;
      dRFromAxisAndAngle(R, 1, 0, 0, 0.5 * kPi);
      dGeomSetRotation(g, R);
      dGeomSetPosition(g, hg.centre.x(), hg.centre.y(), hg.centre.z());
      dGeomSetData(g, tag_ptr(kTagStatic));
      static_geoms.push_back(g);
      SceneHeightfield sh;
      sh.samples_x = hg.nx;
      sh.samples_y = hg.ny;
      sh.size_x = hg.size_x;
      sh.size_y = hg.size_y;
      sh.centre = hg.centre;
      sh.heights.assign(hg.heights.begin(), hg.heights.end());
      // the +90 deg turn about x with rows reordered so that iy grows with world y mirrors ODE's cell
      // diagonal (checked against 2000 ODE ray casts in docs/rendering.md): draw what collides
      sh.diagonal = HeightfieldDiagonal::kMirrored;
      scene.heightfields.push_back(std::move(sh));
    }
    scene.ground_plane = world.ground.enabled;
  }

  // a static geom placed at `pose`, drawn with `mesh`
  void place_static(dGeomID g, const Frame& pose, SceneMesh mesh, const Eigen::Vector4f& rgba, double bound) {
    dGeomSetPosition(g, pose.translation.x(), pose.translation.y(), pose.translation.z());
    dMatrix3 R;
    to_ode_rotation(pose.rotation, R);
    dGeomSetRotation(g, R);
    dGeomSetData(g, tag_ptr(kTagStatic, bound));
    static_geoms.push_back(g);
    scene.meshes.push_back(std::move(mesh));
    SceneObject o;
    o.mesh = static_cast<int>(scene.meshes.size()) - 1;
    o.local = pose;
    o.rgba = rgba;
    o.grid_lines = true;  // stairs, ramps and boxes: the ground grid on their faces makes steps read
    scene.objects.push_back(o);
  }
  void add_static_box(const Eigen::Vector3d& size, const Frame& pose, const Eigen::Vector4f& rgba) {
    place_static(dCreateBox(static_space, size.x(), size.y(), size.z()), pose, detail::box_mesh(size), rgba,
                 0.5 * size.norm());
  }

  void build_stairs() {
    for (const auto& s : world.stairs) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      for (int k = 0; k < s.steps; ++k) {
        const double top = (k + 1) * s.rise;
        const double len = k + 1 == s.steps ? s.run + s.landing : s.run;
        const Eigen::Vector3d centre_local(k * s.run + 0.5 * len, 0.0, 0.5 * top);
        add_static_box(Eigen::Vector3d(len, s.width, top), Frame{R, s.position + R * centre_local},
                       Eigen::Vector4f(0.62f, 0.6f, 0.58f, 1.0f));
      }
    }
  }

  void build_ramps() {
    for (const auto& r : world.ramps) {
      const double angle = std::atan2(r.height, r.length), slope = std::hypot(r.length, r.height);
      const double thick = 0.2;
      const Eigen::Matrix3d Ryaw = Eigen::AngleAxisd(r.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      const Eigen::Matrix3d Rpitch = Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
      // the top face runs from the foot edge (0, 0, 0) to (length, 0, height); the box hangs below it
      const Eigen::Vector3d top_mid(0.5 * r.length, 0.0, 0.5 * r.height);
      const Eigen::Vector3d normal = Rpitch * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d centre_local = top_mid - 0.5 * thick * normal;
      add_static_box(Eigen::Vector3d(slope, r.width, thick), Frame{Ryaw * Rpitch, r.position + Ryaw * centre_local},
                     Eigen::Vector4f(0.55f, 0.58f, 0.62f, 1.0f));
    }
  }

  void build_boxes() {
    for (const auto& b : world.boxes) {
      const Frame pose{rotation_from_rpy(b.rpy), b.position};
      if (b.mass <= 0.0) {
        add_static_box(b.size, pose, b.rgba);
        continue;
      }
      dBodyID body = dBodyCreate(ode_world);
      dMass m;
      dMassSetBoxTotal(&m, b.mass, b.size.x(), b.size.y(), b.size.z());
      dBodySetMass(body, &m);
      dGeomID g = dCreateBox(dynamic_space, b.size.x(), b.size.y(), b.size.z());
      dGeomSetBody(g, body);
      dGeomSetData(g, tag_ptr(kTagDynamic, 0.5 * b.size.norm()));
      set_body_pose(body, pose);
      add_dynamic_scene(g, detail::box_mesh(b.size), b.rgba, b.name);
      dynamic_obstacles.push_back({body, g, b.name});
    }
  }

  void build_rocks() {
    int field = 0;
    for (const auto& rf : world.rocks) {
      mobmanip::detail::SplitMix64 rng(rf.seed * 0x100000001b3ULL + world.seed);
      for (int i = 0; i < rf.count; ++i) {
        const double size = rng.uniform(rf.size_min, rf.size_max);
        detail::ConvexShape shape = detail::make_rock(rng, size);
        const double x = rng.uniform(rf.region[0], rf.region[2]), y = rng.uniform(rf.region[1], rf.region[3]);
        const double yaw = rng.uniform(-kPi, kPi);
        const double hz = shape.half_extents.z();
        const double ground = terrain_height(x, y);
        const Frame pose{Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                         Eigen::Vector3d(x, y, ground + hz - (rf.dynamic ? 0.0 : 2.0 * hz * rf.embed))};
        ConvexData& cd = convex_data.emplace_back();
        for (const auto& p : shape.points) cd.points.insert(cd.points.end(), {p.x(), p.y(), p.z()});
        for (const auto& pl : shape.planes) cd.planes.insert(cd.planes.end(), {pl[0], pl[1], pl[2], pl[3]});
        for (const auto& f : shape.faces) {
          cd.polygons.insert(cd.polygons.end(), {3u, static_cast<unsigned>(f[0]), static_cast<unsigned>(f[1]),
                                                 static_cast<unsigned>(f[2])});
          cd.indices.insert(cd.indices.end(), {f[0], f[1], f[2]});
        }
        dSpaceID space = rf.dynamic ? dynamic_space : static_space;
        dGeomID g;
        if (rf.shape == RockShape::TriMesh) {
          dTriMeshDataID td = dGeomTriMeshDataCreate();
          trimesh_data.push_back(td);
          dGeomTriMeshDataBuildDouble(td, cd.points.data(), 3 * sizeof(dReal), static_cast<int>(shape.points.size()),
                                      cd.indices.data(), static_cast<int>(cd.indices.size()), 3 * sizeof(int));
          g = dCreateTriMesh(space, td, nullptr, nullptr, nullptr);
        } else {
          g = dCreateConvex(space, cd.planes.data(), static_cast<unsigned>(shape.planes.size()), cd.points.data(),
                            static_cast<unsigned>(shape.points.size()), cd.polygons.data());
        }
        double bound = 0.0;
        for (const auto& p : shape.points) bound = std::max(bound, p.norm());
        const std::string name = "rock_" + std::to_string(field) + "_" + std::to_string(i);
        const Eigen::Vector4f rgba(0.45f, 0.42f, 0.38f, 1.0f);
        if (rf.dynamic) {
          dBodyID body = dBodyCreate(ode_world);
          dMass m;  // the inertia of the bounding ellipsoid, the mass of the hull
          const double mass = rf.density * shape.volume;
          const Eigen::Vector3d e = shape.half_extents;
          dMassSetParameters(&m, mass, 0, 0, 0, 0.2 * mass * (e.y() * e.y() + e.z() * e.z()),
                             0.2 * mass * (e.x() * e.x() + e.z() * e.z()), 0.2 * mass * (e.x() * e.x() + e.y() * e.y()),
                             0, 0, 0);
          dBodySetMass(body, &m);
          dGeomSetBody(g, body);
          set_body_pose(body, pose);
          dGeomSetData(g, tag_ptr(kTagDynamic, bound));
          add_dynamic_scene(g, detail::convex_mesh(shape), rgba, name);
          dynamic_obstacles.push_back({body, g, name});
        } else {
          place_static(g, pose, detail::convex_mesh(shape), rgba, bound);
        }
      }
      ++field;
    }
  }

  void build_markers() {
    std::map<double, int> marker_mesh;  // one sphere mesh per radius, shared by the markers of that radius
    for (const auto& mk : world.markers) {
      auto it = marker_mesh.find(mk.radius);
      if (it == marker_mesh.end()) {
        scene.meshes.push_back(detail::sphere_mesh(mk.radius));
        it = marker_mesh.emplace(mk.radius, static_cast<int>(scene.meshes.size()) - 1).first;
      }
      SceneObject o;
      o.mesh = it->second;
      o.local.translation = mk.position;
      o.rgba = mk.rgba;
      o.cast_shadow = false;
      scene.objects.push_back(o);
    }
  }

  std::vector<std::pair<dGeomID, std::string>> pending_dynamic_scene;
  void add_dynamic_scene(dGeomID g, SceneMesh mesh, const Eigen::Vector4f& rgba, const std::string& name) {
    scene.meshes.push_back(std::move(mesh));
    SceneObject o;
    o.mesh = static_cast<int>(scene.meshes.size()) - 1;
    o.body = -2 - static_cast<int>(pending_dynamic_scene.size());  // fixed up once the link count is known
    o.rgba = rgba;
    scene.objects.push_back(o);
    pending_dynamic_scene.emplace_back(g, name);
  }

  static void set_body_pose(dBodyID b, const Frame& f) {
    dBodySetPosition(b, f.translation.x(), f.translation.y(), f.translation.z());
    dMatrix3 R;
    to_ode_rotation(f.rotation, R);
    dBodySetRotation(b, R);
  }

  double terrain_height(double x, double y) const {
    double h = world.ground.enabled ? world.ground.height : -std::numeric_limits<double>::infinity();
    for (const auto& g : grids) h = std::max(h, g.height_at(x, y));
    return std::isfinite(h) ? h : 0.0;
  }

  // ---------------------------------------------------------------------------------------------
  // the rover: rigid groups of links as ODE bodies at the spawn pose, their geoms, the joints between
  // them, the actuated joints' handles, the differential
  void build_rover() {
    check_rover_model();
    group_links_into_bodies();
    set_initial_joint_angles();
    const std::vector<Frame> T = zero_pose_links(spawn_base());
    create_bodies(T);
    create_geoms();
    create_joints(T);
    wire_joints();
    build_differential(T);  // not when the suspension is locked: the rockers are then part of the chassis
  }

  void check_rover_model() const {
    if (model.links.empty()) fail("the rover model has no links");
    for (int i = 0; i < kWheelCount; ++i)
      if (model.wheel_joints[static_cast<std::size_t>(i)] < 0 ||
          model.wheel_joints[static_cast<std::size_t>(i)] >= static_cast<int>(model.joints.size()))
        fail("the rover model lacks wheel_" + std::to_string(i + 1) + "_joint");
  }

  // links joined by fixed (or locked) joints form one body
  void group_links_into_bodies() {
    const std::size_t nl = model.links.size();
    link_body.assign(nl, -1);
    link_in_root.assign(nl, Frame{});
    std::vector<std::vector<int>> child_joints(nl);
    for (std::size_t j = 0; j < model.joints.size(); ++j)
      child_joints[static_cast<std::size_t>(model.joints[j].parent_link)].push_back(static_cast<int>(j));
    std::vector<int> stack{0};
    bodies.push_back(Body{nullptr, 0, Eigen::Vector3d::Zero(), 0.0, false});
    link_body[0] = 0;
    while (!stack.empty()) {
      const int l = stack.back();
      stack.pop_back();
      for (int j : child_joints[static_cast<std::size_t>(l)]) {
        const Joint& jt = model.joints[static_cast<std::size_t>(j)];
        const auto c = static_cast<std::size_t>(jt.child_link);
        if (rigid(static_cast<std::size_t>(j))) {
          link_body[c] = link_body[static_cast<std::size_t>(l)];
          link_in_root[c] = link_in_root[static_cast<std::size_t>(l)] * jt.origin;
        } else {
          bodies.push_back(Body{nullptr, jt.child_link, Eigen::Vector3d::Zero(), 0.0, false});
          link_body[c] = static_cast<int>(bodies.size()) - 1;
        }
        stack.push_back(jt.child_link);
      }
    }
  }

  // initial joint angles: the arm at arm.q (checked against the joint limits), everything else at 0
  void set_initial_joint_angles() {
    joint_initial.assign(model.joints.size(), 0.0);
    if (world.rover.has_arm_q) {
      for (int i = 0; i < 5; ++i) {
        const int aj = model.arm_joints[static_cast<std::size_t>(i)];
        if (aj < 0) continue;
        const Joint& jt = model.joints[static_cast<std::size_t>(aj)];
        const double q = world.rover.arm_q[i];
        if (jt.type != JointType::Continuous && jt.upper > jt.lower && (q < jt.lower || q > jt.upper))
          throw InputError("option --set: arm.q: joint " + std::to_string(i + 1) + " (" + jt.name +
                           ") = " + std::to_string(q) + " rad is outside its limits [" + std::to_string(jt.lower) +
                           ", " + std::to_string(jt.upper) + "]");
        joint_initial[static_cast<std::size_t>(aj)] = q;
      }
    }
  }

  // spawn: the body frame at the requested pose, lifted so the lowest wheel clears the terrain
  Frame spawn_base() const {
    Frame base{rotation_from_rpy(world.rover.rpy), world.rover.position};
    base.translation.z() = 0.0;
    {
      std::vector<Frame> T0 = zero_pose_links(base);
      double lift = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < kWheelCount; ++i) {
        const int wl =
            model.joints[static_cast<std::size_t>(model.wheel_joints[static_cast<std::size_t>(i)])].child_link;
        const Eigen::Vector3d c = T0[static_cast<std::size_t>(wl)].translation;
        const double r = model.geometry.wheel_radius[static_cast<std::size_t>(i)];
        lift = std::max(lift, terrain_height(c.x(), c.y()) + world.rover.clearance + r - c.z());
      }
      base.translation.z() = lift + world.rover.position.z();
    }
    return base;
  }

  // ODE bodies with the mass properties of their links, in the root link frame, placed by T
  void create_bodies(const std::vector<Frame>& T) {
    const std::size_t nl = model.links.size();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      double m = 0.0;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (std::size_t l = 0; l < nl; ++l) {
        if (link_body[l] != static_cast<int>(b)) continue;
        const Inertial& in = model.links[l].inertial;
        m += in.mass;
        c += in.mass * (link_in_root[l].rotation * in.com + link_in_root[l].translation);
      }
      if (m < 1e-6) {
        bodies[b].mass = 0.01;  // massless link: a token mass so ODE has something to integrate
        bodies[b].com.setZero();
      } else {
        bodies[b].mass = m;
        bodies[b].com = c / m;
      }
      Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
      for (std::size_t l = 0; l < nl; ++l) {
        if (link_body[l] != static_cast<int>(b)) continue;
        const Inertial& in = model.links[l].inertial;
        const Eigen::Matrix3d& R = link_in_root[l].rotation;
        const Eigen::Vector3d d = R * in.com + link_in_root[l].translation - bodies[b].com;
        I += R * in.inertia * R.transpose() +
             in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
      // keep the tensor positive definite (tiny links, rounding in the URDF)
      const double floor_value = 1e-6 * std::max(1.0, I.trace());
      I += floor_value * Eigen::Matrix3d::Identity();
      dBodyID id = dBodyCreate(ode_world);
      dMass mass;
      dMassSetParameters(&mass, bodies[b].mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
      dBodySetMass(id, &mass);
      const Frame& root = T[static_cast<std::size_t>(bodies[b].root_link)];
      set_body_pose(id, Frame{root.rotation, root.rotation * bodies[b].com + root.translation});
      dBodySetAutoDisableFlag(id, 0);
      bodies[b].id = id;
    }
    root_body = link_body[0];
    for (int wj : model.wheel_joints)
      bodies[static_cast<std::size_t>(
                 link_body[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(wj)].child_link)])]
          .wheel = true;
  }

  // collision geoms, in the body (centre-of-mass) frame
  void create_geoms() {
    const std::size_t nl = model.links.size();
    for (std::size_t l = 0; l < nl; ++l) {
      const Body& b = bodies[static_cast<std::size_t>(link_body[l])];
      std::intptr_t tag = kTagRover;
      for (int i = 0; i < kWheelCount; ++i)
        if (model.joints[static_cast<std::size_t>(model.wheel_joints[static_cast<std::size_t>(i)])].child_link ==
            static_cast<int>(l))
          tag = kTagWheel0 + i;
      for (const Geometry& geo : model.links[l].collisions) {
        dGeomID g = nullptr;
        double bound = 0.0;
        switch (geo.type) {
          case GeometryType::Box:
            g = dCreateBox(rover_space, geo.box_size.x(), geo.box_size.y(), geo.box_size.z());
            bound = 0.5 * geo.box_size.norm();
            break;
          case GeometryType::Cylinder:
            g = dCreateCylinder(rover_space, geo.radius, geo.length);
            bound = std::hypot(geo.radius, 0.5 * geo.length);
            break;
          case GeometryType::Sphere:
            g = dCreateSphere(rover_space, geo.radius);
            bound = geo.radius;
            break;
          case GeometryType::Mesh: {
            if (geo.mesh < 0 || geo.mesh >= static_cast<int>(model.meshes.size())) continue;
            const Mesh& mesh = model.meshes[static_cast<std::size_t>(geo.mesh)];
            if (mesh.indices.size() < 3) continue;
            for (const auto& v : mesh.vertices) bound = std::max(bound, static_cast<double>(v.norm()));
            dTriMeshDataID td = dGeomTriMeshDataCreate();
            trimesh_data.push_back(td);
            dGeomTriMeshDataBuildSingle(td, mesh.vertices.data(), sizeof(Eigen::Vector3f),
                                        static_cast<int>(mesh.vertices.size()), mesh.indices.data(),
                                        static_cast<int>(mesh.indices.size()), 3 * sizeof(std::uint32_t));
            g = dCreateTriMesh(rover_space, td, nullptr, nullptr, nullptr);
            break;
          }
        }
        if (!g) continue;
        dGeomSetBody(g, b.id);
        const Frame off = link_in_root[l] * geo.origin;
        dGeomSetOffsetPosition(g, off.translation.x() - b.com.x(), off.translation.y() - b.com.y(),
                               off.translation.z() - b.com.z());
        dMatrix3 R;
        to_ode_rotation(off.rotation, R);
        dGeomSetOffsetRotation(g, R);
        dGeomSetData(g, tag_ptr(tag, bound));
        rover_geoms.push_back(g);
      }
    }
  }

  // hinges and sliders between the bodies, at the joints' places in T
  void create_joints(const std::vector<Frame>& T) {
    joint_ids.assign(model.joints.size(), nullptr);
    joint_unwrapped.assign(model.joints.size(), 0.0);
    joint_prev.assign(model.joints.size(), 0.0);
    servo_integral.assign(model.joints.size(), 0.0);
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      const Joint& jt = model.joints[j];
      if (rigid(j)) continue;
      dBodyID parent = bodies[static_cast<std::size_t>(link_body[static_cast<std::size_t>(jt.parent_link)])].id;
      dBodyID child = bodies[static_cast<std::size_t>(link_body[static_cast<std::size_t>(jt.child_link)])].id;
      const Frame& Tp = T[static_cast<std::size_t>(jt.parent_link)];
      const Frame Tj = Tp * jt.origin;
      const Eigen::Vector3d axis = (Tj.rotation * jt.axis).normalized();
      dJointID id;
      if (jt.type == JointType::Prismatic) {
        id = dJointCreateSlider(ode_world, nullptr);
        dJointAttach(id, child, parent);
        dJointSetSliderAxis(id, axis.x(), axis.y(), axis.z());
        if (jt.upper > jt.lower) {  // ODE measures from the spawn position (joint_initial)
          dJointSetSliderParam(id, dParamLoStop, jt.lower - joint_initial[j]);
          dJointSetSliderParam(id, dParamHiStop, jt.upper - joint_initial[j]);
        }
      } else {
        id = dJointCreateHinge(ode_world, nullptr);
        dJointAttach(id, child, parent);  // body1 = child: angle and rate are the child's about the axis
        dJointSetHingeAnchor(id, Tj.translation.x(), Tj.translation.y(), Tj.translation.z());
        dJointSetHingeAxis(id, axis.x(), axis.y(), axis.z());
        if (jt.type == JointType::Revolute && jt.upper > jt.lower) {  // ODE measures from the spawn angle
          dJointSetHingeParam(id, dParamLoStop, std::max(jt.lower - joint_initial[j], -kPi));
          dJointSetHingeParam(id, dParamHiStop, std::min(jt.upper - joint_initial[j], kPi));
        }
      }
      joint_ids[j] = id;
      joint_unwrapped[j] = joint_initial[j];
    }
  }

  // the handles of the wheel, steering and arm joints; friction on the passive ones
  void wire_joints() {
    for (int i = 0; i < kWheelCount; ++i) {
      wheel_joint[static_cast<std::size_t>(i)] =
          joint_ids[static_cast<std::size_t>(model.wheel_joints[static_cast<std::size_t>(i)])];
      const int sj = model.steer_joints[static_cast<std::size_t>(i)];
      steer_joint[static_cast<std::size_t>(i)] = sj >= 0 ? joint_ids[static_cast<std::size_t>(sj)] : nullptr;
    }
    for (int i = 0; i < 5; ++i)
      arm_joint_index[static_cast<std::size_t>(i)] = model.arm_joints[static_cast<std::size_t>(i)];
    // passive joints (rockers, bogies, anything not actuated): a little Coulomb friction via a zero-velocity motor
    for (std::size_t j = 0; j < model.joints.size(); ++j) {
      if (!joint_ids[j] || model.joints[j].type == JointType::Prismatic) continue;
      dJointSetHingeParam(joint_ids[j], dParamVel, 0.0);
      dJointSetHingeParam(joint_ids[j], dParamFMax, world.rover.passive_friction);
    }
  }

  // The rocker differential: a bar hinged to the body about the body x axis, above and ahead of the rocker
  // pivots; each bar end is tied by a massless rod (DBall) to a lever point on its rocker ahead of the
  // pivot. A rocker turning by q about its (lateral) pivot moves its lever point vertically by about
  // -d sin q, the rod moves the bar end by the same amount, and the bar's rotation moves the other end
  // the opposite way: the rockers turn by opposite angles relative to the body.
  void build_differential(const std::vector<Frame>& T) {
    const int jl = model.rocker_joints[0], jr = model.rocker_joints[1];
    if (jl < 0 || jr < 0 || !joint_ids[static_cast<std::size_t>(jl)] || !joint_ids[static_cast<std::size_t>(jr)])
      return;
    dVector3 pl, pr;
    dJointGetHingeAnchor(joint_ids[static_cast<std::size_t>(jl)], pl);
    dJointGetHingeAnchor(joint_ids[static_cast<std::size_t>(jr)], pr);
    const Eigen::Vector3d p_left = to_eigen(pl), p_right = to_eigen(pr);
    const Eigen::Matrix3d& Rb = T[0].rotation;
    const Eigen::Vector3d ex = Rb.col(0), ez = Rb.col(2);
    const double half = 0.5 * (p_left - p_right).norm();
    const double lever = 0.8 * half, rod = 0.6 * half;
    const Eigen::Vector3d a_left = p_left + lever * ex, a_right = p_right + lever * ex;
    const Eigen::Vector3d b_left = a_left + rod * ez, b_right = a_right + rod * ez;
    const Eigen::Vector3d hinge = 0.5 * (b_left + b_right);

    diff_bar = dBodyCreate(ode_world);
    dMass m;
    dMassSetBoxTotal(&m, 0.2, 0.02, 2.0 * half, 0.02);
    dMatrix3 R;
    to_ode_rotation(Rb, R);
    dMassRotate(&m, R);
    dBodySetMass(diff_bar, &m);
    dBodySetPosition(diff_bar, hinge.x(), hinge.y(), hinge.z());
    dBodySetRotation(diff_bar, R);
    dBodySetAutoDisableFlag(diff_bar, 0);
    dJointID h = dJointCreateHinge(ode_world, nullptr);
    dJointAttach(h, diff_bar, bodies[static_cast<std::size_t>(root_body)].id);
    dJointSetHingeAnchor(h, hinge.x(), hinge.y(), hinge.z());
    dJointSetHingeAxis(h, ex.x(), ex.y(), ex.z());
    const dBodyID rocker_body[2] = {
        bodies[static_cast<std::size_t>(
                   link_body[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(jl)].child_link)])]
            .id,
        bodies[static_cast<std::size_t>(
                   link_body[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(jr)].child_link)])]
            .id};
    const Eigen::Vector3d a[2] = {a_left, a_right}, bb[2] = {b_left, b_right};
    for (int s = 0; s < 2; ++s) {
      dJointID rodj = dJointCreateDBall(ode_world, nullptr);
      dJointAttach(rodj, rocker_body[s], diff_bar);
      dJointSetDBallAnchor1(rodj, a[s].x(), a[s].y(), a[s].z());
      dJointSetDBallAnchor2(rodj, bb[s].x(), bb[s].y(), bb[s].z());
      dJointSetDBallDistance(rodj, rod);
      dJointSetDBallParam(rodj, dParamERP, 0.5);  // stiffer than the world default: the loop carries body pitch
    }
  }

  // ---------------------------------------------------------------------------------------------
  void build_scene_rover() {
    for (std::size_t l = 0; l < model.links.size(); ++l) {
      scene.body_names.push_back(model.links[l].name);
      for (const Geometry& g : model.links[l].visuals) {
        SceneMesh mesh;
        switch (g.type) {
          case GeometryType::Box: mesh = detail::box_mesh(g.box_size); break;
          case GeometryType::Cylinder: mesh = detail::cylinder_mesh(g.radius, g.length); break;
          case GeometryType::Sphere: mesh = detail::sphere_mesh(g.radius); break;
          case GeometryType::Mesh:
            if (g.mesh < 0 || g.mesh >= static_cast<int>(model.meshes.size())) continue;
            mesh.vertices = model.meshes[static_cast<std::size_t>(g.mesh)].vertices;
            mesh.normals = model.meshes[static_cast<std::size_t>(g.mesh)].normals;
            mesh.indices = model.meshes[static_cast<std::size_t>(g.mesh)].indices;
            break;
        }
        scene.meshes.push_back(std::move(mesh));
        SceneObject o;
        o.mesh = static_cast<int>(scene.meshes.size()) - 1;
        o.body = static_cast<int>(l);
        o.local = g.origin;
        o.rgba = g.rgba;
        scene.objects.push_back(o);
      }
    }
    for (auto& o : scene.objects)
      if (o.body <= -2) o.body = static_cast<int>(model.links.size()) + (-2 - o.body);
    for (const auto& d : pending_dynamic_scene) scene.body_names.push_back(d.second);
  }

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
      dJointGetHingeAxis(wheel_joint[static_cast<std::size_t>(wheel)], a);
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
      dJointID j = dJointCreateContact(ode_world, contact_group, &c);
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
      dJointSetHingeParam(wheel_joint[si], dParamVel, command.wheel_rate[si]);
      dJointSetHingeParam(wheel_joint[si], dParamFMax,
                          model.joints[static_cast<std::size_t>(model.wheel_joints[si])].effort);
      if (dJointID s = steer_joint[si]) {
        const Joint& jt = model.joints[static_cast<std::size_t>(model.steer_joints[si])];
        const auto sj = static_cast<std::size_t>(model.steer_joints[si]);
        servo(s, jt, hinge_angle(sj), command.steer[si], 0.0, world.rover.steer_gain, dt, servo_integral[sj]);
      }
    }
    for (int i = 0; i < 5; ++i) {
      const int ji = arm_joint_index[static_cast<std::size_t>(i)];
      if (ji < 0 || !joint_ids[static_cast<std::size_t>(ji)]) continue;
      const Joint& jt = model.joints[static_cast<std::size_t>(ji)];
      servo(joint_ids[static_cast<std::size_t>(ji)], jt, hinge_angle(static_cast<std::size_t>(ji)), command.arm_q[i],
            command.arm_qd[i], world.rover.arm_gain, dt, servo_integral[static_cast<std::size_t>(ji)]);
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
    if (use_grid) {
      for (dGeomID g : rover_geoms) grid.query(g, [&](dGeomID st) { collide_pair(g, st); });
    } else {
      for (dGeomID g : rover_geoms) dSpaceCollide2(g, reinterpret_cast<dGeomID>(static_space), this, &near_callback);
    }
    if (!dynamic_obstacles.empty()) {
      dSpaceCollide(dynamic_space, this, &near_callback);
      for (const auto& d : dynamic_obstacles) {
        if (use_grid)
          grid.query(d.geom, [&](dGeomID st) { collide_pair(d.geom, st); });
        else
          dSpaceCollide2(d.geom, reinterpret_cast<dGeomID>(static_space), this, &near_callback);
      }
      dSpaceCollide2(reinterpret_cast<dGeomID>(dynamic_space), reinterpret_cast<dGeomID>(rover_space), this,
                     &near_callback);
    }
    const auto t1 = Clock::now();
    dWorldQuickStep(ode_world, world.physics.dt);
    dJointGroupEmpty(contact_group);
    const auto t2 = Clock::now();
    ++step_count;
    read_state();
    timing.collide_s += std::chrono::duration<double>(t1 - t0).count();
    timing.solve_s += std::chrono::duration<double>(t2 - t1).count();
    timing.state_s += std::chrono::duration<double>(Clock::now() - t2).count();
    timing.contacts += contacts_this_step;
  }

  void track_joints() {
    for (std::size_t j = 0; j < joint_ids.size(); ++j) {
      if (!joint_ids[j]) continue;
      if (model.joints[j].type == JointType::Prismatic) {
        joint_unwrapped[j] = dJointGetSliderPosition(joint_ids[j]);
        continue;
      }
      const double a = dJointGetHingeAngle(joint_ids[j]);
      double d = a - joint_prev[j];
      if (d > kPi) d -= 2.0 * kPi;
      if (d < -kPi) d += 2.0 * kPi;
      joint_unwrapped[j] += d;
      joint_prev[j] = a;
    }
  }

  Frame body_frame(std::size_t b) const {
    const dBodyID id = bodies[b].id;
    const Eigen::Matrix3d R = to_eigen_rotation(dBodyGetRotation(id));
    return Frame{R, to_eigen(dBodyGetPosition(id)) - R * bodies[b].com};  // the root link's frame
  }

  Frame link_pose(int l) const {
    return body_frame(static_cast<std::size_t>(link_body[static_cast<std::size_t>(l)])) *
           link_in_root[static_cast<std::size_t>(l)];
  }

  double joint_rate(int j) const {
    const dJointID id = joint_ids[static_cast<std::size_t>(j)];
    if (!id) return 0.0;
    return model.joints[static_cast<std::size_t>(j)].type == JointType::Prismatic ? dJointGetSliderPositionRate(id)
                                                                                  : dJointGetHingeAngleRate(id);
  }

  void read_state() {
    track_joints();
    RoverState& s = state;
    s.time = step_count * world.physics.dt;
    s.body = link_pose(0);
    const Eigen::Vector3d rpy = roll_pitch_yaw(s.body.rotation);
    s.roll = rpy.x();
    s.pitch = rpy.y();
    s.yaw = rpy.z();
    if (sloped) {  // on a slope: roll and pitch against the tilted gravity; yaw stays the heading on the ground
      const Eigen::Vector3d level_rpy = roll_pitch_yaw(level * s.body.rotation);
      s.roll = level_rpy.x();
      s.pitch = level_rpy.y();
    }
    const dBodyID rb = bodies[static_cast<std::size_t>(root_body)].id;
    dVector3 v;
    dBodyGetPointVel(rb, s.body.translation.x(), s.body.translation.y(), s.body.translation.z(), v);
    s.linear_velocity = to_eigen(v);
    s.angular_velocity = to_eigen(dBodyGetAngularVel(rb));
    for (int i = 0; i < kWheelCount; ++i) {
      const auto si = static_cast<std::size_t>(i);
      const auto wj = static_cast<std::size_t>(model.wheel_joints[si]);
      s.wheel_rate[si] = dJointGetHingeAngleRate(wheel_joint[si]);
      s.wheel_angle[si] = joint_unwrapped[wj];
      s.steer[si] =
          model.steer_joints[si] >= 0 ? joint_unwrapped[static_cast<std::size_t>(model.steer_joints[si])] : 0.0;
      s.wheel_centre[si] = link_pose(model.joints[wj].child_link).translation;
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
      const int aj = arm_joint_index[static_cast<std::size_t>(i)];
      s.arm_q[i] = aj >= 0 ? joint_unwrapped[static_cast<std::size_t>(aj)] : 0.0;
    }
    s.tool = model.tool_link >= 0 ? link_pose(model.tool_link).translation : s.body.translation;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (const auto& b : bodies) {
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
  m.apply_model_overrides();
  const auto& ph = world.physics;
  m.ode_world = dWorldCreate();
  m.sloped = ph.slope != 0.0;
  m.level = slope_rotation(ph);
  const Eigen::Vector3d g = effective_gravity(ph);
  dWorldSetGravity(m.ode_world, g.x(), g.y(), g.z());
  dWorldSetERP(m.ode_world, ph.erp);
  dWorldSetCFM(m.ode_world, ph.cfm);
  dWorldSetQuickStepNumIterations(m.ode_world, ph.iterations);
  dWorldSetQuickStepW(m.ode_world, ph.sor);
  dWorldSetContactSurfaceLayer(m.ode_world, world.contact.surface_layer);
  dWorldSetContactMaxCorrectingVel(m.ode_world, world.contact.max_correcting_vel);
  dWorldSetAutoDisableFlag(m.ode_world, 0);
  // soft contact from a spring-damper: ERP = h k / (h k + c), CFM = 1 / (h k + c)
  const double hk = ph.dt * world.contact.stiffness, c = world.contact.damping;
  m.contact_erp = hk / (hk + c);
  m.contact_cfm = 1.0 / (hk + c);

  // the static world: a quadtree over the extent of everything placed (or a hash space)
  Eigen::Vector2d lo = world.rover.position.head<2>() - Eigen::Vector2d(5, 5),
                  hi = world.rover.position.head<2>() + Eigen::Vector2d(5, 5);
  auto grow = [&](const Eigen::Vector2d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector2d(r, r));
    hi = hi.cwiseMax(p + Eigen::Vector2d(r, r));
  };
  for (const auto& h : world.heightfields) grow(h.position.head<2>(), 0.5 * h.size.maxCoeff());
  for (const auto& r : world.rocks) {
    grow(r.region.head<2>(), r.size_max);
    grow(r.region.tail<2>(), r.size_max);
  }
  for (const auto& s : world.stairs) grow(s.position.head<2>(), s.steps * s.run + s.landing + s.width);
  for (const auto& r : world.ramps) grow(r.position.head<2>(), r.length + r.width);
  for (const auto& b : world.boxes) grow(b.position.head<2>(), b.size.norm());
  for (const auto& t : world.mission) grow(t.point.head<2>(), 2.0);
  m.use_grid = ph.space == BroadPhase::Grid;
  if (m.use_grid) {
    m.static_space = dSimpleSpaceCreate(nullptr);  // owns the static geoms; the grid does the broad phase
  } else if (ph.space == BroadPhase::Hash) {
    m.static_space = dHashSpaceCreate(nullptr);
    dHashSpaceSetLevels(m.static_space, -3, 4);
  } else {
    const Eigen::Vector2d centre = 0.5 * (lo + hi), ext = hi - lo;
    dVector3 cen = {centre.x(), centre.y(), 0.0, 0.0};
    dVector3 extents = {ext.x(), ext.y(), 100.0, 0.0};
    m.static_space = dQuadTreeSpaceCreate(nullptr, cen, extents, 6);
  }
  m.rover_space = dSimpleSpaceCreate(nullptr);
  m.dynamic_space = dHashSpaceCreate(nullptr);
  m.contact_group = dJointGroupCreate(0);
  m.contact_buffer.resize(static_cast<std::size_t>(std::max(1, world.contact.max_per_pair)));
  m.merge_count.resize(m.contact_buffer.size());

  m.build_terrain();
  if (m.use_grid) m.grid.build(m.static_geoms);
  m.build_rover();
  m.build_scene_rover();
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
  for (const auto& b : impl_->bodies) {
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
  for (const auto& b : impl_->bodies) {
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
  return impl_->link_pose(link);
}
double Simulation::terrain_height(double x, double y) const {
  return impl_->terrain_height(x, y);
}
const SceneDescription& Simulation::scene() const {
  return impl_->scene;
}

void Simulation::scene_poses(ScenePoses& poses) const {
  const Impl& m = *impl_;
  poses.time = m.state.time;
  poses.bodies.resize(m.model.links.size() + m.dynamic_obstacles.size());
  for (std::size_t l = 0; l < m.model.links.size(); ++l) poses.bodies[l] = m.link_pose(static_cast<int>(l));
  for (std::size_t d = 0; d < m.dynamic_obstacles.size(); ++d) {
    const dBodyID b = m.dynamic_obstacles[d].body;
    poses.bodies[m.model.links.size() + d] =
        Frame{to_eigen_rotation(dBodyGetRotation(b)), to_eigen(dBodyGetPosition(b))};
  }
  poses.focus = m.state.body.translation;
  poses.focus_yaw = m.state.yaw;
}

}  // namespace mobmanip::sim
