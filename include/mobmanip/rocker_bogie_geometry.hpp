#pragma once
/// \file
/// \brief Geometry of the six-wheel rocker-bogie platform in the paper's Table 2 / Fig. 5 convention.
///
/// Body frame: origin at the platform reference point (between the middle wheels, as Table 2 implies with
/// alpha_2 = pi/2 and alpha_5 = -pi/2), x forward, y left, z up. Wheels are numbered as in Table 2
/// (1 front-left, 2 middle-left, 3 rear-left, 4 rear-right, 5 middle-right, 6 front-right) and stored at
/// index i - 1. Units: m and rad.

#include <Eigen/Core>
#include <array>

namespace mobmanip {

/// Number of wheels of the platform.
inline constexpr int kWheelCount = 6;

/// \brief Read-only description of the six-wheel platform used by the wheel and ICR models.
struct RockerBogieGeometry {
  double a = 0.40;  ///< m, reference point to the front axle along x (Table 2)
  double c = 0.40;  ///< m, reference point to the rear axle along x (Table 2)
  double b = 0.70;  ///< m, track: distance between left and right wheel centres (Table 2)
  std::array<double, kWheelCount> wheel_radius{{0.1, 0.1, 0.1, 0.1, 0.1, 0.1}};     ///< m
  std::array<bool, kWheelCount> steerable{{true, false, true, true, false, true}};  ///< wheels 1, 3, 4, 6
  double steer_min = -1.2;  ///< rad, lower steering limit of each steerable wheel
  double steer_max = 1.2;   ///< rad, upper steering limit of each steerable wheel

  /// Position (x, y) in the body frame of wheel `index` (0-based, Table 2 numbering minus one).
  Eigen::Vector2d wheel_position(int index) const {
    const double half = 0.5 * b;
    switch (index) {
      case 0: return {a, half};
      case 1: return {0.0, half};
      case 2: return {-c, half};
      case 3: return {-c, -half};
      case 4: return {0.0, -half};
      default: return {a, -half};
    }
  }
};

}  // namespace mobmanip
