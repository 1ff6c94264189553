#pragma once
// The world outside the rover in ODE (internal): the ground plane, heightfields, stairs, ramps, boxes,
// rocks and markers of a WorldDescription, built in the order of its elements (the order fixes the random
// draws). The Terrain owns the static and dynamic spaces, the data ODE's geoms point into, and the broad
// phase against the static geoms; it answers height queries itself.

#include <ode/ode.h>

#include <Eigen/Core>
#include <deque>
#include <string>
#include <vector>

#include "../static_grid.hpp"
#include "../terrain.hpp"
#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/world.hpp"
#include "ode_handles.hpp"

namespace mobmanip::sim::physics {

/// A pushable obstacle: a body in the world, its geom in the dynamic space.
struct DynamicObstacle {
  dBodyID body;
  dGeomID geom;
  std::string name;
};

/// \brief The static and dynamic obstacles of a world in ODE, and the terrain's heights.
/// Invariant: every geom it made is tagged (geom_tag.hpp) and lives in static_space() or dynamic_space();
/// the heightfield and trimesh data outlive the geoms built on them.
class Terrain {
 public:
  /// \brief Builds the obstacles of `world` (bodies of dynamic ones in `ode_world`) and appends what to
  /// draw to `scene`; dynamic obstacle k is scene body `first_dynamic_body + k`.
  /// \throws InputError for an unreadable heightmap.
  Terrain(const WorldDescription& world, dWorldID ode_world, SceneDescription& scene, int first_dynamic_body);
  Terrain(const Terrain&) = delete;
  Terrain& operator=(const Terrain&) = delete;

  /// Height of the terrain (ground plane, heightfields; not obstacles) below (x, y), m; 0 where there is none.
  double height(double x, double y) const;

  /// True when the broad phase against the static geoms is grid(); else it is static_space()'s own.
  bool uses_grid() const { return use_grid_; }
  detail::StaticGrid& grid() { return grid_; }
  dSpaceID static_space() const { return static_space_.get(); }
  dSpaceID dynamic_space() const { return dynamic_space_.get(); }
  const std::vector<DynamicObstacle>& dynamic_obstacles() const { return dynamic_obstacles_; }
  /// The heightfields' samples, in the world file's order (the lidars' ray casts march through them).
  const std::deque<detail::HeightGrid>& height_grids() const { return grids_; }

 private:
  struct ConvexData {  // what ODE's convex and trimesh geoms of a rock point into
    std::vector<dReal> planes, points;
    std::vector<unsigned int> polygons;
    std::vector<int> indices;
  };

  void create_static_space(const WorldDescription& world);
  void build_heightfield(const HeightfieldSpec& spec, const WorldDescription& world, SceneDescription& scene);
  void build_stairs(const WorldDescription& world, SceneDescription& scene);
  void build_ramps(const WorldDescription& world, SceneDescription& scene);
  void build_boxes(const WorldDescription& world, SceneDescription& scene);
  void build_rocks(const WorldDescription& world, SceneDescription& scene);
  dGeomID create_rock_geom(const detail::ConvexShape& shape, bool dynamic, bool trimesh);
  void place_static(dGeomID g, const Frame& pose, SceneMesh mesh, const Eigen::Vector4f& rgba, double bound,
                    SceneDescription& scene);
  void add_static_box(const Eigen::Vector3d& size, const Frame& pose, const Eigen::Vector4f& rgba,
                      SceneDescription& scene);
  void add_dynamic(dBodyID body, dGeomID g, const Frame& pose, double bound, SceneMesh mesh,
                   const Eigen::Vector4f& rgba, const std::string& name, SceneDescription& scene);

  dWorldID ode_world_;
  int first_dynamic_body_;
  bool ground_enabled_ = false;
  double ground_height_ = 0.0;  // m

  // the data first, so that the spaces (and their geoms) go before it
  std::deque<detail::HeightGrid> grids_;         // heights (ODE keeps pointers into them)
  std::deque<std::vector<double>> ode_heights_;  // heights in ODE's sample order
  std::vector<HeightfieldDataHandle> hf_data_;
  std::deque<ConvexData> convex_data_;
  std::vector<TriMeshDataHandle> trimesh_data_;
  SpaceHandle static_space_, dynamic_space_;
  std::vector<dGeomID> static_geoms_;
  detail::StaticGrid grid_;  // broad phase against the static geoms (physics space "grid")
  bool use_grid_ = true;
  std::vector<DynamicObstacle> dynamic_obstacles_;
};

}  // namespace mobmanip::sim::physics
