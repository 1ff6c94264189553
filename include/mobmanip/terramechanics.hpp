#pragma once
/// \file
/// \brief Wheel-soil interaction on deformable ground: Bekker's pressure-sinkage law, Janosi-Hanamoto
/// shear, and the Wong-Reece stress distribution around a rigid wheel, integrated into the forces on the
/// wheel (docs/terramechanics.md).
///
/// A rigid wheel of radius r and width b sinks z into soil and turns with slip s. Angles theta are measured
/// at the axle from the downward vertical, positive towards the direction of travel:
///   entry angle      theta_1 = acos(1 - z / r)                    (where the rim meets the surface in front)
///   exit angle       theta_2 = -lambda theta_1                    (lambda: the rebound of the soil behind)
///   max-stress angle theta_m = (a_0 + a_1 s) theta_1              (Wong & Reece 1967)
/// Normal stress (Bekker's law along the rim; k = k_c / b + k_phi, z_0 the soil's pre-sinkage, below):
///   sigma(theta) = k (r (cos theta - cos theta_1) + z_0)^n                       theta_m <= theta <= theta_1
///   sigma(theta) = k (r (cos(theta_1 - (theta - theta_2) (theta_1 - theta_m) / (theta_m - theta_2))
///                       - cos theta_1) + z_0)^n                                  theta_2 <= theta < theta_m
/// Shear displacement and stress (Janosi & Hanamoto 1961):
///   j(theta)   = r ((theta_1 - theta) - (1 - s)(sin theta_1 - sin theta))
///   tau(theta) = (c + sigma tan phi)(1 - exp(-|j| / K)) sign(j)
/// Lateral (Ishigami et al. 2007), slip angle beta:
///   j_y(theta) = r (1 - s)(theta_1 - theta) tan beta,  tau_y = (c + sigma tan phi)(1 - exp(-|j_y| / K_y)) sign(j_y)
/// Forces on the wheel (per unit angle, integrated over theta_2 .. theta_1):
///   normal        W  = r b int (sigma cos theta + tau sin theta)
///   drawbar pull  DP = r b int (tau cos theta - sigma sin theta)   (the net forward force)
///   torque        T  = r^2 b int tau                                (the soil's resistance at the axle)
///   lateral       F_y = -r b int tau_y                               (against the lateral motion)
/// Slip: s = (r omega - v) / max(|r omega|, |v|): 0 rolling, 1 spinning in place, -1 locked and sliding.
///
/// Pre-sinkage z_0: soil a wheel has already pressed down (a rut) reacts only past the pressure that made
/// it, so a wheel in a rut of depth z_0 sees Bekker's curve continue from z_0; z_0 = 0 is virgin soil and
/// the plain Wong-Reece model. Units: m, rad, N, N m, Pa.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "mobmanip/constants.hpp"

namespace mobmanip {

/// \brief A soil's terramechanics parameters (Bekker, Janosi-Hanamoto, Wong-Reece).
struct SoilParameters {
  double n = 1.0;                       ///< sinkage exponent (dimensionless)
  double k_c = 0.0;                     ///< cohesive modulus of deformation, N / m^(n + 1)
  double k_phi = 0.0;                   ///< frictional modulus of deformation, N / m^(n + 2)
  double cohesion = 0.0;                ///< c, Pa
  double friction_angle = 0.0;          ///< phi, internal friction angle, rad
  double shear_modulus = 0.01;          ///< K, shear deformation modulus, m
  double lateral_shear_modulus = 0.01;  ///< K_y, lateral shear deformation modulus, m
  double max_stress_a0 = 0.4;           ///< a_0 of theta_m = (a_0 + a_1 s) theta_1
  double max_stress_a1 = 0.15;          ///< a_1 of theta_m
  double exit_angle_ratio = 0.0;        ///< lambda: theta_2 = -lambda theta_1 (0: no rebound behind the wheel)
};

/// \brief The soils the project ships (docs/terramechanics.md gives each one's source):
/// `dry_sand`, `sandy_loam`, `clayey_soil`, `lunar_soil`. Returns false (and leaves `out`) for another name.
inline bool soil_preset(std::string_view name, SoilParameters& out);

/// The names soil_preset() knows, comma-separated (for messages).
inline constexpr std::string_view kSoilPresetNames = "dry_sand, sandy_loam, clayey_soil, lunar_soil";

/// \brief Why a soil cannot be used, or empty: every value finite, n in (0, 3], k_c / b + k_phi > 0 for
/// any width (k_c >= 0, k_phi > 0), c >= 0, phi in [0, 80 deg], K and K_y > 0, a_0 in [0, 1),
/// a_0 + a_1 in [0, 1), lambda in [0, 1).
inline std::string soil_error(const SoilParameters& soil);

/// The state of one wheel in the soil.
struct WheelSoilState {
  double sinkage = 0.0;      ///< z, m: how far the rim's lowest point is below the soil surface (> 0 in contact)
  double slip = 0.0;         ///< s, in [-1, 1]
  double slip_angle = 0.0;   ///< beta, rad: atan(lateral speed / forward speed), in (-pi/2, pi/2)
  double pre_sinkage = 0.0;  ///< z_0, m: the soil's earlier compaction below its surface (a rut's depth)
};

/// The forces of the soil on a wheel (wheel frame: forward, lateral, up).
struct WheelSoilForces {
  double normal = 0.0;            ///< W, N: along the surface normal (up)
  double drawbar_pull = 0.0;      ///< DP, N: forward (the thrust left after the soil's resistance)
  double torque = 0.0;            ///< T, N m: the moment the soil's shear applies against the wheel's rotation
  double lateral = 0.0;           ///< F_y, N: along the axle, against the lateral motion
  double entry_angle = 0.0;       ///< theta_1, rad
  double exit_angle = 0.0;        ///< theta_2, rad
  double max_stress_angle = 0.0;  ///< theta_m, rad
};

/// A rigid wheel.
struct WheelShape {
  double radius = 0.1;  ///< r, m
  double width = 0.08;  ///< b, m
};

/// \brief The normal stress at rim angle theta (Pa), from the header's piecewise law; 0 outside the contact.
inline double wheel_normal_stress(const SoilParameters& soil, const WheelShape& wheel, const WheelSoilState& state,
                                  double theta);

/// \brief The forces on a wheel in soil (the header's integrals by Gauss-Legendre quadrature, `points` nodes
/// on each side of theta_m, 2..32; the stress is smooth on each side). No allocation. Zero forces when
/// sinkage <= 0. \pre soil_error(soil) is empty, wheel radius and width > 0, sinkage < radius.
inline WheelSoilForces wheel_soil_forces(const SoilParameters& soil, const WheelShape& wheel,
                                         const WheelSoilState& state, int points = 12);

/// \brief The sinkage (m) at which the soil carries `load` (N, > 0) on the wheel at `slip`: W(z) = load,
/// solved by bisection on [0, radius) to 1e-9 m (W grows with z). Returns the radius when even a half-buried
/// wheel cannot carry the load.
inline double wheel_sinkage_for_load(const SoilParameters& soil, const WheelShape& wheel, double load, double slip,
                                     int points = 12);

/// \brief Longitudinal slip from the rim speed r omega and the forward speed v (m/s), regularised below
/// `v_min` (m/s, > 0): s = (r omega - v) / max(|r omega|, |v|, v_min), in [-1, 1].
inline double wheel_slip(double rim_speed, double forward_speed, double v_min) {
  const double den = std::fmax(std::fmax(std::fabs(rim_speed), std::fabs(forward_speed)), v_min);
  return std::fmin(1.0, std::fmax(-1.0, (rim_speed - forward_speed) / den));
}

}  // namespace mobmanip

#include "mobmanip/detail/terramechanics_impl.hpp"
