#pragma once
// An independent integration of the Wong-Reece wheel-soil equations for the tests: the stress functions
// written out as printed (Wong & Reece 1967; Janosi & Hanamoto 1961; Ishigami et al. 2007), integrated
// by adaptive Simpson quadrature, sharing no code with terramechanics.hpp but its parameter structs.

#include <cmath>
#include <functional>

#include "mobmanip/terramechanics.hpp"

namespace mobmanip::test {

struct Reference {
  mobmanip::SoilParameters soil;
  mobmanip::WheelShape wheel;
  double z = 0.0, s = 0.0, beta = 0.0, z0 = 0.0;

  double theta1() const { return std::acos(1.0 - z / wheel.radius); }
  double theta2() const { return -soil.exit_angle_ratio * theta1(); }
  double thetam() const { return (soil.max_stress_a0 + soil.max_stress_a1 * s) * (theta1() - theta2()) + theta2(); }
  double k() const { return soil.k_c / wheel.width + soil.k_phi; }
  // front: sigma_1 = k (r (cos theta - cos theta_1) + z0)^n; rear: sigma_1 at the angle mapped linearly
  // from [theta_2, theta_m] onto [theta_1, theta_m]
  double sigma(double th) const {
    const double t1 = theta1(), t2 = theta2(), tm = thetam(), r = wheel.radius;
    const double mapped = th >= tm ? th : t1 - (th - t2) / (tm - t2) * (t1 - tm);
    const double d = r * (std::cos(mapped) - std::cos(t1)) + z0;
    return d > 0.0 ? k() * std::pow(d, soil.n) : 0.0;
  }
  double tau(double th) const {
    const double r = wheel.radius, t1 = theta1();
    const double j = r * (t1 - th) - r * (1.0 - s) * (std::sin(t1) - std::sin(th));
    const double shear_strength = soil.cohesion + sigma(th) * std::tan(soil.friction_angle);
    return (j >= 0.0 ? 1.0 : -1.0) * shear_strength * (1.0 - std::exp(-std::abs(j) / soil.shear_modulus));
  }
  double tau_y(double th) const {
    const double jy = wheel.radius * (1.0 - s) * (theta1() - th) * std::tan(beta);
    const double shear_strength = soil.cohesion + sigma(th) * std::tan(soil.friction_angle);
    return (jy >= 0.0 ? 1.0 : -1.0) * shear_strength * (1.0 - std::exp(-std::abs(jy) / soil.lateral_shear_modulus));
  }
};

inline double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb,
                      double whole, double tol, int depth) {
  const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
  const double flm = f(lm), frm = f(rm);
  const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm), right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
  if (depth <= 0 || std::abs(left + right - whole) <= 15.0 * tol) return left + right + (left + right - whole) / 15.0;
  return simpson(f, a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) +
         simpson(f, m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
}

inline double integrate(const std::function<double(double)>& f, double a, double b) {
  const double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
  return simpson(f, a, b, fa, fm, fb, (b - a) / 6.0 * (fa + 4.0 * fm + fb), 1e-6, 40);
}

// the integrals of the model's header, split at theta_m
inline WheelSoilForces reference_forces(const Reference& ref) {
  const double r = ref.wheel.radius, b = ref.wheel.width;
  auto both = [&](const std::function<double(double)>& f) {
    return integrate(f, ref.theta2(), ref.thetam()) + integrate(f, ref.thetam(), ref.theta1());
  };
  WheelSoilForces f;
  f.normal = r * b * both([&](double t) { return ref.sigma(t) * std::cos(t) + ref.tau(t) * std::sin(t); });
  f.drawbar_pull = r * b * both([&](double t) { return ref.tau(t) * std::cos(t) - ref.sigma(t) * std::sin(t); });
  f.torque = r * r * b * both([&](double t) { return ref.tau(t); });
  f.lateral = -r * b * both([&](double t) { return ref.tau_y(t); });
  return f;
}

/// The sinkage at which the reference carries `load` at slip `s` (bisection to 1e-10 m).
inline double reference_sinkage(const SoilParameters& soil, const WheelShape& wheel, double load, double s) {
  double lo = 0.0, hi = wheel.radius * 0.999;
  while (hi - lo > 1e-10) {
    const double z = 0.5 * (lo + hi);
    (reference_forces(Reference{soil, wheel, z, s, 0.0, 0.0}).normal < load ? lo : hi) = z;
  }
  return 0.5 * (lo + hi);
}

}  // namespace mobmanip::test
