// A lidar's rays and scans.

#include "lidar.hpp"

#include <cmath>

namespace mobmanip::sim {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// the angle of sample i of n over [lo, hi]: both ends included, or the end left out of a full turn
double spread(double lo, double hi, int i, int n, bool full_turn) {
  if (n <= 1) return lo;
  const double steps = full_turn ? n : n - 1;
  return lo + (hi - lo) * static_cast<double>(i) / steps;
}

}  // namespace

LidarModel::LidarModel(const LidarSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {
  const bool full_turn = spec.azimuth_max - spec.azimuth_min >= kTwoPi * (1.0 - 1e-12);
  directions_.reserve(static_cast<std::size_t>(spec.rays()));
  for (int c = 0; c < spec.channels; ++c) {
    const double e = spread(spec.elevation_min, spec.elevation_max, c, spec.channels, false);
    for (int b = 0; b < spec.beams; ++b) {
      const double a = spread(spec.azimuth_min, spec.azimuth_max, b, spec.beams, full_turn);
      directions_.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    }
  }
}

void LidarModel::scan(const Frame& pose, physics::RayCaster& caster, LidarScan& out) {
  out.pose = pose;
  caster.prepare(pose.translation, spec_.range_max);
  for (std::size_t i = 0; i < directions_.size(); ++i) {
    double r = caster.cast(pose.rotation * directions_[i], spec_.range_min, spec_.range_max);
    if (spec_.noise != 0.0 && std::isfinite(r)) r += spec_.noise * rng_.next();
    out.ranges[i] = r;
  }
}

}  // namespace mobmanip::sim
