#pragma once
// The rover in ODE (internal): rigid groups of links as bodies at the spawn pose, their collision geoms,
// the hinges and sliders between them, the handles of the actuated joints, and the rocker differential.

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/scene.hpp"
#include "mobmanip/sim/world.hpp"
#include "ode_handles.hpp"

namespace mobmanip::sim::physics {

class Terrain;

/// One ODE body of the rover: the links joined to `root_link` by fixed (or locked) joints.
struct RoverBody {
  dBodyID id = nullptr;
  int root_link = -1;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< m, centre of mass in the root link frame
  double mass = 0.0;                              ///< kg
  bool wheel = false;                             ///< a wheel's body (it spins by design)
};

/// \brief The rover's bodies, geoms and joints in one ODE world.
/// Invariant: link_body, link_in_root have one entry per model link; joint_ids, joint_initial one per
/// model joint (joint_ids null for a joint merged into a body); the geoms live in `space`.
struct Rover {
  std::vector<RoverBody> bodies;
  int root_body = 0;                  ///< the body of link 0 (base_link)
  std::vector<int> link_body;         ///< body of each link
  std::vector<Frame> link_in_root;    ///< link frame in its body's root link frame
  std::vector<dJointID> joint_ids;    ///< per model joint (null for fixed or locked)
  std::vector<double> joint_initial;  ///< rad or m, joint position at spawn (arm.q; else 0): ODE reads 0 there
  std::array<dJointID, kWheelCount> wheel_joint{}, steer_joint{};  ///< steer null for a fixed wheel
  dBodyID diff_bar = nullptr;                   ///< the differential's bar (null when the suspension is locked)
  std::vector<TriMeshDataHandle> trimesh_data;  ///< before the space: ODE's mesh geoms point into it
  SpaceHandle space;
  std::vector<dGeomID> geoms;  ///< the collision geoms, in `space`

  /// World pose of body b's root link.
  Frame body_frame(std::size_t b) const;
  /// World pose of model link l.
  Frame link_pose(int l) const;
};

/// Applies the <rover> overrides (wheel radius, wheel torque) to the model.
void apply_rover_overrides(const RoverSpawn& spawn, RoverModel& model);

/// \brief Builds the rover of `model` in `world` at the spawn of `spawn`, its wheels `spawn.clearance`
/// above `terrain`. \throws InputError for a model without links or wheel joints (message prefixed with
/// `world_path`), or an arm.q outside the joint limits.
Rover build_rover(const RoverModel& model, const RoverSpawn& spawn, const Terrain& terrain, dWorldID world,
                  const std::string& world_path);

/// Appends the rover's visuals to `scene`: link l is scene body l, named after the link.
void add_rover_to_scene(const RoverModel& model, SceneDescription& scene);

}  // namespace mobmanip::sim::physics
