// The world outside the rover in ODE: ground, heightfields, stairs, ramps, boxes, rocks, markers.

#include "terrain_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "geom_tag.hpp"
#include "mobmanip/angles.hpp"
#include "mobmanip/sim/simulation.hpp"
#include "ode_convert.hpp"

namespace mobmanip::sim::physics {
namespace {

const Eigen::Vector4f kStairColour(0.62f, 0.6f, 0.58f, 1.0f);
const Eigen::Vector4f kRampColour(0.55f, 0.58f, 0.62f, 1.0f);
const Eigen::Vector4f kRockColour(0.45f, 0.42f, 0.38f, 1.0f);

// the xy extent of everything placed (and of the spawn and mission points), for the quadtree space
void world_extent(const WorldDescription& world, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = world.rover.position.head<2>() - Eigen::Vector2d(5, 5);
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
}

// the inertia of a rock's bounding ellipsoid (half extents e) with the mass of its hull
void set_rock_mass(dBodyID body, double mass, const Eigen::Vector3d& e) {
  dMass m;
  dMassSetParameters(&m, mass, 0, 0, 0, 0.2 * mass * (e.y() * e.y() + e.z() * e.z()),
                     0.2 * mass * (e.x() * e.x() + e.z() * e.z()), 0.2 * mass * (e.x() * e.x() + e.y() * e.y()), 0, 0,
                     0);
  dBodySetMass(body, &m);
}

SceneHeightfield scene_heightfield(const detail::HeightGrid& hg) {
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
  return sh;
}

void add_markers(const WorldDescription& world, SceneDescription& scene) {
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

}  // namespace

Terrain::Terrain(const WorldDescription& world, dWorldID ode_world, SceneDescription& scene, int first_dynamic_body)
    : ode_world_(ode_world),
      first_dynamic_body_(first_dynamic_body),
      ground_enabled_(world.ground.enabled),
      ground_height_(world.ground.height) {
  create_static_space(world);
  dynamic_space_.reset(dHashSpaceCreate(nullptr));
  if (world.ground.enabled) {
    dGeomID g = dCreatePlane(static_space(), 0, 0, 1, world.ground.height);
    dGeomSetData(g, tag_ptr(kTagGround));
    static_geoms_.push_back(g);
  }
  for (const auto& spec : world.heightfields) build_heightfield(spec, world, scene);
  scene.ground_plane = world.ground.enabled;
  build_stairs(world, scene);
  build_ramps(world, scene);
  build_boxes(world, scene);
  build_rocks(world, scene);
  add_markers(world, scene);
  if (use_grid_) grid_.build(static_geoms_);
}

// the static world: a simple space with the grid as its broad phase, a hash space, or a quadtree over the
// extent of everything placed
void Terrain::create_static_space(const WorldDescription& world) {
  const auto& ph = world.physics;
  use_grid_ = ph.space == BroadPhase::Grid;
  if (use_grid_) {
    static_space_.reset(dSimpleSpaceCreate(nullptr));  // owns the static geoms; the grid does the broad phase
  } else if (ph.space == BroadPhase::Hash) {
    static_space_.reset(dHashSpaceCreate(nullptr));
    dHashSpaceSetLevels(static_space(), -3, 4);
  } else {
    Eigen::Vector2d lo, hi;
    world_extent(world, lo, hi);
    const Eigen::Vector2d centre = 0.5 * (lo + hi), ext = hi - lo;
    dVector3 cen = {centre.x(), centre.y(), 0.0, 0.0};
    dVector3 extents = {ext.x(), ext.y(), 100.0, 0.0};
    static_space_.reset(dQuadTreeSpaceCreate(nullptr, cen, extents, 6));
  }
}

double Terrain::height(double x, double y) const {
  double h = ground_enabled_ ? ground_height_ : -std::numeric_limits<double>::infinity();
  for (const auto& g : grids_) h = std::max(h, g.height_at(x, y));
  return std::isfinite(h) ? h : 0.0;
}

void Terrain::build_heightfield(const HeightfieldSpec& spec, const WorldDescription& world, SceneDescription& scene) {
  grids_.push_back(detail::make_height_grid(spec, world.rover.position.head<2>(), world.path));
  const detail::HeightGrid& hg = grids_.back();
  // ODE's heightfield: local x = width (world x), local z = depth, heights along local y. A rotation
  // of +90 deg about x maps local y to world z and local z to world -y, so ODE row j is world row ny-1-j.
  std::vector<double>& h = ode_heights_.emplace_back(hg.heights.size());
  for (int j = 0; j < hg.ny; ++j)
    for (int i = 0; i < hg.nx; ++i)
      h[static_cast<std::size_t>(j * hg.nx + i)] = hg.heights[static_cast<std::size_t>((hg.ny - 1 - j) * hg.nx + i)];
  dHeightfieldDataID d = hf_data_.emplace_back(dGeomHeightfieldDataCreate()).get();
  const double thickness = std::max(1.0, hg.max_height - hg.min_height);
  dGeomHeightfieldDataBuildDouble(d, h.data(), 0, hg.size_x, hg.size_y, hg.nx, hg.ny, 1.0, 0.0, thickness, 0);
  dGeomHeightfieldDataSetBounds(d, hg.min_height, hg.max_height);
  dGeomID g = dCreateHeightfield(static_space(), d, 1);
  dMatrix3 R;
  dRFromAxisAndAngle(R, 1, 0, 0, 0.5 * kPi);
  dGeomSetRotation(g, R);
  dGeomSetPosition(g, hg.centre.x(), hg.centre.y(), hg.centre.z());
  dGeomSetData(g, tag_ptr(kTagGround));
  static_geoms_.push_back(g);
  scene.heightfields.push_back(scene_heightfield(hg));
}

// a static geom placed at `pose`, drawn with `mesh`
void Terrain::place_static(dGeomID g, const Frame& pose, SceneMesh mesh, const Eigen::Vector4f& rgba, double bound,
                           SceneDescription& scene) {
  dGeomSetPosition(g, pose.translation.x(), pose.translation.y(), pose.translation.z());
  dMatrix3 R;
  to_ode_rotation(pose.rotation, R);
  dGeomSetRotation(g, R);
  dGeomSetData(g, tag_ptr(kTagStatic, bound));
  static_geoms_.push_back(g);
  scene.meshes.push_back(std::move(mesh));
  SceneObject o;
  o.mesh = static_cast<int>(scene.meshes.size()) - 1;
  o.local = pose;
  o.rgba = rgba;
  o.grid_lines = true;  // stairs, ramps and boxes: the ground grid on their faces makes steps read
  scene.objects.push_back(o);
}

void Terrain::add_static_box(const Eigen::Vector3d& size, const Frame& pose, const Eigen::Vector4f& rgba,
                             SceneDescription& scene) {
  place_static(dCreateBox(static_space(), size.x(), size.y(), size.z()), pose, detail::box_mesh(size), rgba,
               0.5 * size.norm(), scene);
}

// a dynamic geom on `body` (its mass set), placed at `pose`, drawn with `mesh` as the next dynamic body
void Terrain::add_dynamic(dBodyID body, dGeomID g, const Frame& pose, double bound, SceneMesh mesh,
                          const Eigen::Vector4f& rgba, const std::string& name, SceneDescription& scene) {
  dGeomSetBody(g, body);
  set_body_pose(body, pose);
  dGeomSetData(g, tag_ptr(kTagDynamic, bound));
  scene.meshes.push_back(std::move(mesh));
  SceneObject o;
  o.mesh = static_cast<int>(scene.meshes.size()) - 1;
  o.body = first_dynamic_body_ + static_cast<int>(dynamic_obstacles_.size());
  o.rgba = rgba;
  scene.objects.push_back(o);
  dynamic_obstacles_.push_back({body, g, name});
}

void Terrain::build_stairs(const WorldDescription& world, SceneDescription& scene) {
  for (const auto& s : world.stairs) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (int k = 0; k < s.steps; ++k) {
      const double top = (k + 1) * s.rise;
      const double len = k + 1 == s.steps ? s.run + s.landing : s.run;
      const Eigen::Vector3d centre_local(k * s.run + 0.5 * len, 0.0, 0.5 * top);
      add_static_box(Eigen::Vector3d(len, s.width, top), Frame{R, s.position + R * centre_local}, kStairColour, scene);
    }
  }
}

void Terrain::build_ramps(const WorldDescription& world, SceneDescription& scene) {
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
                   kRampColour, scene);
  }
}

void Terrain::build_boxes(const WorldDescription& world, SceneDescription& scene) {
  for (const auto& b : world.boxes) {
    const Frame pose{rotation_from_rpy(b.rpy), b.position};
    if (b.mass <= 0.0) {
      add_static_box(b.size, pose, b.rgba, scene);
      continue;
    }
    dBodyID body = dBodyCreate(ode_world_);
    dMass m;
    dMassSetBoxTotal(&m, b.mass, b.size.x(), b.size.y(), b.size.z());
    dBodySetMass(body, &m);
    dGeomID g = dCreateBox(dynamic_space(), b.size.x(), b.size.y(), b.size.z());
    add_dynamic(body, g, pose, 0.5 * b.size.norm(), detail::box_mesh(b.size), b.rgba, b.name, scene);
  }
}

// a rock's geom (convex or trimesh) in the static or dynamic space, on data the Terrain keeps
dGeomID Terrain::create_rock_geom(const detail::ConvexShape& shape, bool dynamic, bool trimesh) {
  ConvexData& cd = convex_data_.emplace_back();
  for (const auto& p : shape.points) cd.points.insert(cd.points.end(), {p.x(), p.y(), p.z()});
  for (const auto& pl : shape.planes) cd.planes.insert(cd.planes.end(), {pl[0], pl[1], pl[2], pl[3]});
  for (const auto& f : shape.faces) {
    cd.polygons.insert(cd.polygons.end(),
                       {3u, static_cast<unsigned>(f[0]), static_cast<unsigned>(f[1]), static_cast<unsigned>(f[2])});
    cd.indices.insert(cd.indices.end(), {f[0], f[1], f[2]});
  }
  dSpaceID space = dynamic ? dynamic_space() : static_space();
  if (trimesh) {
    dTriMeshDataID td = trimesh_data_.emplace_back(dGeomTriMeshDataCreate()).get();
    dGeomTriMeshDataBuildDouble(td, cd.points.data(), 3 * sizeof(dReal), static_cast<int>(shape.points.size()),
                                cd.indices.data(), static_cast<int>(cd.indices.size()), 3 * sizeof(int));
    return dCreateTriMesh(space, td, nullptr, nullptr, nullptr);
  }
  return dCreateConvex(space, cd.planes.data(), static_cast<unsigned>(shape.planes.size()), cd.points.data(),
                       static_cast<unsigned>(shape.points.size()), cd.polygons.data());
}

void Terrain::build_rocks(const WorldDescription& world, SceneDescription& scene) {
  int field = 0;
  for (const auto& rf : world.rocks) {
    mobmanip::detail::SplitMix64 rng(rf.seed * 0x100000001b3ULL + world.seed);
    for (int i = 0; i < rf.count; ++i) {
      const double size = rng.uniform(rf.size_min, rf.size_max);
      detail::ConvexShape shape = detail::make_rock(rng, size);
      const double x = rng.uniform(rf.region[0], rf.region[2]), y = rng.uniform(rf.region[1], rf.region[3]);
      const double yaw = rng.uniform(-kPi, kPi);
      const double hz = shape.half_extents.z();
      const Frame pose{Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                       Eigen::Vector3d(x, y, height(x, y) + hz - (rf.dynamic ? 0.0 : 2.0 * hz * rf.embed))};
      dGeomID g = create_rock_geom(shape, rf.dynamic, rf.shape == RockShape::TriMesh);
      double bound = 0.0;
      for (const auto& p : shape.points) bound = std::max(bound, p.norm());
      if (rf.dynamic) {
        dBodyID body = dBodyCreate(ode_world_);
        set_rock_mass(body, rf.density * shape.volume, shape.half_extents);
        const std::string name = "rock_" + std::to_string(field) + "_" + std::to_string(i);
        add_dynamic(body, g, pose, bound, detail::convex_mesh(shape), kRockColour, name, scene);
      } else {
        place_static(g, pose, detail::convex_mesh(shape), kRockColour, bound, scene);
      }
    }
    ++field;
  }
}

}  // namespace mobmanip::sim::physics
