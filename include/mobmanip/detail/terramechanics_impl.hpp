#pragma once
// The definitions of terramechanics.hpp (included at its end).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace mobmanip {
namespace detail {

/// Gauss-Legendre nodes and weights on [-1, 1] for 1..32 points (Newton's method on the Legendre
/// polynomials, computed once).
struct GaussLegendreTable {
  static constexpr int kMax = 32;
  std::array<std::array<double, kMax>, kMax + 1> node{}, weight{};
};

inline const GaussLegendreTable& gauss_legendre_table() {
  static const GaussLegendreTable table = [] {
    GaussLegendreTable t;
    for (int n = 1; n <= GaussLegendreTable::kMax; ++n) {
      for (int i = 0; i < n; ++i) {
        double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
        double dp = 1.0;
        for (int it = 0; it < 100; ++it) {
          double p0 = 1.0, p1 = x;  // P_0, P_1, then the three-term recurrence up to P_n
          for (int k = 2; k <= n; ++k) {
            const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
            p0 = p1;
            p1 = p2;
          }
          if (n == 1) p0 = 1.0;
          dp = n * (x * p1 - p0) / (x * x - 1.0);
          const double dx = p1 / dp;
          x -= dx;
          if (std::fabs(dx) < 1e-15) break;
        }
        t.node[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] = x;
        t.weight[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] = 2.0 / ((1.0 - x * x) * dp * dp);
      }
    }
    return t;
  }();
  return table;
}

/// The contact angles of a wheel state (terramechanics.hpp): theta_1, theta_2, theta_m.
struct SoilAngles {
  double entry = 0.0, exit = 0.0, max_stress = 0.0;
};

inline SoilAngles soil_angles(const SoilParameters& soil, const WheelShape& wheel, const WheelSoilState& state) {
  SoilAngles a;
  if (!(state.sinkage > 0.0)) return a;
  a.entry = std::acos(std::clamp(1.0 - state.sinkage / wheel.radius, -1.0, 1.0));
  a.exit = -soil.exit_angle_ratio * a.entry;
  const double s = std::clamp(state.slip, -1.0, 1.0);
  const double ratio = std::clamp(soil.max_stress_a0 + soil.max_stress_a1 * s, 0.0, 1.0);
  a.max_stress = a.exit + ratio * (a.entry - a.exit);
  return a;
}

/// Bekker's stress at a depth (m) below the virgin surface: k depth^n (Pa).
inline double bekker_pressure(const SoilParameters& soil, double width, double depth) {
  return depth > 0.0 ? (soil.k_c / width + soil.k_phi) * std::pow(depth, soil.n) : 0.0;
}

inline double normal_stress(const SoilParameters& soil, const WheelShape& wheel, const WheelSoilState& state,
                            const SoilAngles& a, double theta) {
  if (theta > a.entry || theta < a.exit || !(state.sinkage > 0.0)) return 0.0;
  double equivalent = theta;  // the rear mirrors the front's law onto [theta_m, theta_1]
  if (theta < a.max_stress) {
    const double span = a.max_stress - a.exit;
    equivalent = span > 0.0 ? a.entry - (theta - a.exit) / span * (a.entry - a.max_stress) : a.max_stress;
  }
  const double depth = wheel.radius * (std::cos(equivalent) - std::cos(a.entry)) + state.pre_sinkage;
  return bekker_pressure(soil, wheel.width, depth);
}

/// The four integrands at theta, times d theta: W, DP, T, F_y per (r b) (T per r^2 b).
inline void soil_integrands(const SoilParameters& soil, const WheelShape& wheel, const WheelSoilState& state,
                            const SoilAngles& a, double theta, double tan_phi, double tan_beta,
                            std::array<double, 4>& out) {
  const double r = wheel.radius, s = std::clamp(state.slip, -1.0, 1.0);
  const double sigma = normal_stress(soil, wheel, state, a, theta);
  const double strength = soil.cohesion + sigma * tan_phi;
  const double j = r * ((a.entry - theta) - (1.0 - s) * (std::sin(a.entry) - std::sin(theta)));
  const double tau = std::copysign(strength * (1.0 - std::exp(-std::fabs(j) / soil.shear_modulus)), j);
  const double jy = r * (1.0 - s) * (a.entry - theta) * tan_beta;
  const double tau_y = std::copysign(strength * (1.0 - std::exp(-std::fabs(jy) / soil.lateral_shear_modulus)), jy);
  const double c = std::cos(theta), sn = std::sin(theta);
  out = {sigma * c + tau * sn, tau * c - sigma * sn, tau, -tau_y};
}

}  // namespace detail

inline bool soil_preset(std::string_view name, SoilParameters& out) {
  const double deg = kPi / 180.0;
  SoilParameters s;
  if (name == "dry_sand") {  // Land Locomotion Lab dry sand (Wong, Theory of Ground Vehicles)
    s.n = 1.1, s.k_c = 0.99e3, s.k_phi = 1528.43e3, s.cohesion = 1.04e3, s.friction_angle = 28.0 * deg;
    s.shear_modulus = s.lateral_shear_modulus = 0.01;
  } else if (name == "sandy_loam") {  // Michigan sandy loam, 15 % moisture (Wong)
    s.n = 0.7, s.k_c = 5.27e3, s.k_phi = 1515.04e3, s.cohesion = 1.72e3, s.friction_angle = 29.0 * deg;
    s.shear_modulus = s.lateral_shear_modulus = 0.025;
  } else if (name == "clayey_soil") {  // Thailand clayey soil, 38 % moisture (Wong)
    s.n = 0.5, s.k_c = 13.19e3, s.k_phi = 692.15e3, s.cohesion = 4.14e3, s.friction_angle = 13.0 * deg;
    s.shear_modulus = s.lateral_shear_modulus = 0.025;
  } else if (name == "lunar_soil") {  // lunar surface soil estimated from the Apollo missions (Wong; Bekker)
    s.n = 1.0, s.k_c = 1.4e3, s.k_phi = 820e3, s.cohesion = 0.17e3, s.friction_angle = 35.0 * deg;
    s.shear_modulus = s.lateral_shear_modulus = 0.018;
  } else {
    return false;
  }
  out = s;
  return true;
}

inline std::string soil_error(const SoilParameters& soil) {
  const double values[] = {soil.n,
                           soil.k_c,
                           soil.k_phi,
                           soil.cohesion,
                           soil.friction_angle,
                           soil.shear_modulus,
                           soil.lateral_shear_modulus,
                           soil.max_stress_a0,
                           soil.max_stress_a1,
                           soil.exit_angle_ratio};
  for (double v : values)
    if (!std::isfinite(v)) return "a soil parameter is not finite";
  if (!(soil.n > 0.0 && soil.n <= 3.0)) return "sinkage exponent n must be in (0, 3]";
  if (soil.k_c < 0.0) return "k_c must be >= 0";
  if (!(soil.k_phi > 0.0)) return "k_phi must be > 0";
  if (soil.cohesion < 0.0) return "cohesion must be >= 0";
  if (soil.friction_angle < 0.0 || soil.friction_angle > 80.0 * kPi / 180.0)
    return "friction angle must be in [0, 80] deg";
  if (!(soil.shear_modulus > 0.0) || !(soil.lateral_shear_modulus > 0.0)) return "shear moduli K, K_y must be > 0";
  if (soil.max_stress_a0 < 0.0 || soil.max_stress_a0 >= 1.0) return "max-stress a0 must be in [0, 1)";
  const double hi = soil.max_stress_a0 + soil.max_stress_a1, lo = soil.max_stress_a0 - soil.max_stress_a1;
  if (hi < 0.0 || hi >= 1.0 || lo < 0.0 || lo >= 1.0) return "max-stress a0 +- a1 must be in [0, 1)";
  if (soil.exit_angle_ratio < 0.0 || soil.exit_angle_ratio >= 1.0) return "exit angle ratio must be in [0, 1)";
  return {};
}

inline double wheel_normal_stress(const SoilParameters& soil, const WheelShape& wheel, const WheelSoilState& state,
                                  double theta) {
  return detail::normal_stress(soil, wheel, state, detail::soil_angles(soil, wheel, state), theta);
}

inline WheelSoilForces wheel_soil_forces(const SoilParameters& soil, const WheelShape& wheel,
                                         const WheelSoilState& state, int points) {
  WheelSoilForces f;
  if (!(state.sinkage > 0.0)) return f;
  const detail::SoilAngles a = detail::soil_angles(soil, wheel, state);
  f.entry_angle = a.entry;
  f.exit_angle = a.exit;
  f.max_stress_angle = a.max_stress;
  const int n = std::clamp(points, 2, detail::GaussLegendreTable::kMax);
  const auto& table = detail::gauss_legendre_table();
  const auto& node = table.node[static_cast<std::size_t>(n)];
  const auto& weight = table.weight[static_cast<std::size_t>(n)];
  const double tan_phi = std::tan(soil.friction_angle);
  const double beta = std::clamp(state.slip_angle, -0.5 * kPi + 1e-9, 0.5 * kPi - 1e-9);
  const double tan_beta = std::tan(beta);
  std::array<double, 4> sum{}, g{};
  const double bounds[3] = {a.exit, a.max_stress, a.entry};
  for (int piece = 0; piece < 2; ++piece) {
    const double lo = bounds[piece], hi = bounds[piece + 1];
    const double half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    if (!(half > 0.0)) continue;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      detail::soil_integrands(soil, wheel, state, a, mid + half * node[k], tan_phi, tan_beta, g);
      for (std::size_t c = 0; c < 4; ++c) sum[c] += half * weight[k] * g[c];
    }
  }
  const double rb = wheel.radius * wheel.width;
  f.normal = rb * sum[0];
  f.drawbar_pull = rb * sum[1];
  f.torque = rb * wheel.radius * sum[2];
  f.lateral = rb * sum[3];
  return f;
}

inline double wheel_sinkage_for_load(const SoilParameters& soil, const WheelShape& wheel, double load, double slip,
                                     int points) {
  double lo = 0.0, hi = wheel.radius;
  WheelSoilState state;
  state.slip = slip;
  state.sinkage = hi * (1.0 - 1e-12);
  if (wheel_soil_forces(soil, wheel, state, points).normal < load) return wheel.radius;
  while (hi - lo > 1e-9) {
    state.sinkage = 0.5 * (lo + hi);
    (wheel_soil_forces(soil, wheel, state, points).normal < load ? lo : hi) = state.sinkage;
  }
  return 0.5 * (lo + hi);
}

}  // namespace mobmanip
