#pragma once
// A lidar (internal): its rays in the sensor frame, one scan through a RayCaster, range noise.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mobmanip/sim/sensors.hpp"
#include "physics/ray_cast.hpp"

namespace mobmanip::sim {

/// \brief One <lidar>: the unit ray directions of its channels and beams (LidarSpec) and its noise stream.
/// No allocation after construction.
class LidarModel {
 public:
  LidarModel(const LidarSpec& spec, std::uint64_t seed);
  const LidarSpec& spec() const { return spec_; }
  /// The unit direction of ray `i` (= c * beams + b) in the sensor frame.
  const Eigen::Vector3d& direction(int i) const { return directions_[static_cast<std::size_t>(i)]; }
  /// \brief One scan from the sensor pose `pose` (sensor -> world) into `out` (ranges sized to the rays):
  /// each ray's nearest crossing in [range_min, range_max] plus Gaussian noise of sigma `noise` (none
  /// drawn when it is 0), +inf for no return.
  void scan(const Frame& pose, physics::RayCaster& caster, LidarScan& out);

 private:
  LidarSpec spec_;
  std::vector<Eigen::Vector3d> directions_;
  NormalDeviates rng_;
};

}  // namespace mobmanip::sim
