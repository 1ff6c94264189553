#pragma once
/// \file
/// \brief Numeric constants shared by the library.

namespace mobmanip {

/// pi as a double (EIGEN_PI is a long double: mixing it in would round differently).
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace mobmanip
