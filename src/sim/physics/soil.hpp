#pragma once
// Soft soil (internal): the <soil> patches of a world, each with the grid of its ruts, and the stage that
// applies the wheel-soil forces of terramechanics.hpp to the wheels standing on them (docs/terramechanics.md).
//
// Each step, before the collision, locate() finds the wheels whose centre lies over a soil patch: the
// contact stage then skips their rigid contacts with the ground plane and heightfields (obstacles keep
// theirs). apply() then measures each such wheel's sinkage below the soil's surface (the terrain minus the
// ruts, sampled a little ahead of the wheel, where its own rut has not yet been pressed), its slip and slip
// angle, and adds the model's forces and torque to the wheel body, with a damper along the surface normal;
// it presses the rut under the wheel's trailing half into the grid. Everything is deterministic.

#include <ode/ode.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "contacts.hpp"
#include "mobmanip/sim/rover_model.hpp"
#include "mobmanip/sim/world.hpp"
#include "mobmanip/terramechanics.hpp"

namespace mobmanip::sim::physics {

class Terrain;
struct Rover;

/// What the soil did to one wheel in the last step.
struct WheelSoil {
  bool on_soil = false;     ///< the wheel's centre is over a soil patch (its rigid ground contact is off)
  double sinkage = 0.0;     ///< m, below the soil's surface (0: not touching)
  double slip = 0.0;        ///< longitudinal slip, -1 .. 1
  double slip_angle = 0.0;  ///< rad
  double normal = 0.0;      ///< N, the soil's normal force (with the damper)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< N, world: the soil's whole force on the wheel
  double drawbar_pull = 0.0;                        ///< N, forward
  double torque = 0.0;                              ///< N m, the soil's resistance against the wheel's rotation
  double rut = 0.0;                                 ///< m, the pre-sinkage the wheel met (the rut depth ahead of it)
};

/// \brief One soil patch: its parameters and the depth of its ruts on a regular grid.
/// Invariant: depth has nx * ny nodes, node (i, j) at region.min + (i, j) cell, every depth >= 0.
class SoilPatch {
 public:
  explicit SoilPatch(const SoilSpec& spec);
  const SoilSpec& spec() const { return spec_; }
  bool contains(double x, double y) const {
    return x >= spec_.region[0] && x <= spec_.region[2] && y >= spec_.region[1] && y <= spec_.region[3];
  }
  /// The rut depth at (x, y), bilinear between the nodes, m (0 outside).
  double rut(double x, double y) const;
  /// \brief Presses the rim of a wheel into the grid: each node within half the width of the wheel's
  /// mid-plane (lateral axis `lateral`) and behind its centre `centre` along `travel`, at most the contact
  /// length back, gets the depth of the rim below the terrain there (times 1 - rebound) when deeper.
  void press(const Eigen::Vector3d& centre, const Eigen::Vector3d& travel, const Eigen::Vector3d& lateral,
             const WheelShape& wheel, double contact_length, const Terrain& terrain);

 private:
  SoilSpec spec_;
  int nx_ = 0, ny_ = 0;
  std::vector<float> depth_;
};

/// \brief One wheel's step on soil: measures its sinkage below `patch`'s surface (sampled ahead of the wheel
/// along its travel), its slip and slip angle, adds the soil's force (at `centre`) and torque to `body`, and
/// presses its rut. `travel_sign` is the wheel's last direction of travel along its rolling direction (kept
/// between steps); `contact` receives the point under the centre on the soil's surface when it touches.
WheelSoil soil_wheel_step(SoilPatch& patch, const Terrain& terrain, dBodyID body, const Eigen::Vector3d& centre,
                          const Eigen::Vector3d& axle, const WheelShape& shape, double& travel_sign,
                          Eigen::Vector3d& contact);

/// \brief The soil of a world and its forces on the rover's wheels.
class SoilStage {
 public:
  SoilStage(const WorldDescription& world, const RoverModel& model, const Rover& rover);
  SoilStage(const SoilStage&) = delete;
  SoilStage& operator=(const SoilStage&) = delete;

  /// The world has no soil: locate() and apply() do nothing.
  bool empty() const { return patches_.empty(); }
  /// Finds the wheels over soil (from the wheel poses now); no allocation.
  void locate(const Rover& rover);
  /// The wheels whose rigid ground contacts the contact stage skips this step.
  const std::array<bool, kWheelCount>& on_soil() const { return on_soil_; }
  /// \brief Adds the soil's forces to the wheels over soil, presses their ruts, and marks the touching
  /// ones in `contacts` (touch, point: the rim's lowest point); no allocation.
  void apply(const Terrain& terrain, WheelContacts& contacts);
  const std::array<WheelSoil, kWheelCount>& wheels() const { return wheels_; }
  /// The soil's surface at (x, y): the terrain's height minus the rut there (the terrain where there is no soil).
  double surface(const Terrain& terrain, double x, double y) const;

 private:
  struct Wheel {
    dBodyID body = nullptr;
    dJointID joint = nullptr;
    int link = -1;
    Frame centre_in_link;  // the collision cylinder's centre in the wheel link frame
    WheelShape shape;
    double travel_sign = 1.0;  // +1: the wheel last moved along its rolling direction, -1: against it
  };
  int patch_at(double x, double y) const;  // the first patch containing (x, y), or -1
  void apply_wheel(std::size_t i, const Terrain& terrain, WheelContacts& contacts);

  std::vector<SoilPatch> patches_;
  std::array<Wheel, kWheelCount> wheel_{};
  std::array<int, kWheelCount> patch_of_{};            // per wheel, -1: not over soil
  std::array<Eigen::Vector3d, kWheelCount> centre_{};  // m, world: each wheel's centre, found by locate()
  std::array<bool, kWheelCount> on_soil_{};
  std::array<WheelSoil, kWheelCount> wheels_{};
};

}  // namespace mobmanip::sim::physics
