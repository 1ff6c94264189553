#pragma once
/// \file
/// \brief Angle helpers shared by the library, the simulator and the renderer: one wrap, one pair of
/// degree conversions.

#include <cmath>

#include "mobmanip/constants.hpp"

namespace mobmanip {

inline constexpr double kDegToRad = kPi / 180.0;  ///< rad per degree
inline constexpr double kRadToDeg = 180.0 / kPi;  ///< degrees per rad

/// \brief `x` (rad) wrapped into [-pi, pi). Exact (one subtraction) for |x| < 4 pi, fmod beyond; NaN
/// stays NaN.
inline double wrap_angle(double x) {
  if (!(std::fabs(x) < 4.0 * kPi)) x = std::fmod(x, 2.0 * kPi);
  while (x >= kPi) x -= 2.0 * kPi;
  while (x < -kPi) x += 2.0 * kPi;
  return x;
}

}  // namespace mobmanip
