// Tests of the wheel-soil model (terramechanics.hpp) against an independent integration of the
// Wong-Reece stress equations written here (adaptive Simpson on its own stress functions), and against
// the physics the model must show (resistance when rolling, thrust growing with slip, equilibrium sinkage).

#include "mobmanip/terramechanics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "terramechanics_reference.hpp"

namespace {

using mobmanip::kPi;
using mobmanip::SoilParameters;
using mobmanip::WheelShape;
using mobmanip::WheelSoilForces;
using mobmanip::WheelSoilState;
using mobmanip::test::Reference;
using mobmanip::test::reference_forces;

SoilParameters preset(const char* name) {
  SoilParameters s;
  EXPECT_TRUE(mobmanip::soil_preset(name, s)) << name;
  return s;
}

WheelSoilState state_of(double z, double s, double beta = 0.0, double z0 = 0.0) {
  WheelSoilState st;
  st.sinkage = z;
  st.slip = s;
  st.slip_angle = beta;
  st.pre_sinkage = z0;
  return st;
}

// ---- tests ---------------------------------------------------------------------------------------------
TEST(GaussLegendre, IntegratesPolynomialsOfDegreeTwoNMinusOneExactly) {
  const auto& t = mobmanip::detail::gauss_legendre_table();
  for (int n = 1; n <= 32; ++n) {
    for (int p = 0; p <= 2 * n - 1; ++p) {
      double sum = 0.0;
      for (int i = 0; i < n; ++i)
        sum += t.weight[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)] *
               std::pow(t.node[static_cast<std::size_t>(n)][static_cast<std::size_t>(i)], p);
      const double exact = p % 2 == 1 ? 0.0 : 2.0 / (p + 1.0);  // int_-1^1 x^p dx
      EXPECT_NEAR(sum, exact, 1e-13) << "n " << n << " p " << p;
    }
  }
}

TEST(WheelSoilForces, AgreeWithAnIndependentIntegrationForEverySoil) {
  const WheelShape wheel{0.1, 0.08};
  for (const char* name : {"dry_sand", "sandy_loam", "clayey_soil", "lunar_soil"}) {
    SoilParameters soil = preset(name);
    for (double lambda : {0.0, 0.3}) {
      soil.exit_angle_ratio = lambda;
      for (double z : {0.002, 0.015, 0.04}) {
        for (double s : {-0.5, 0.0, 0.1, 0.4, 0.8}) {
          for (double beta : {0.0, 0.2}) {
            const Reference ref{soil, wheel, z, s, beta, 0.0};
            const WheelSoilForces want = reference_forces(ref);
            const WheelSoilForces got = mobmanip::wheel_soil_forces(soil, wheel, state_of(z, s, beta), 24);
            const std::string at = std::string(name) + " z " + std::to_string(z) + " s " + std::to_string(s) +
                                   " beta " + std::to_string(beta) + " lambda " + std::to_string(lambda);
            // 24 nodes a side: the rim stress (cos theta - cos theta_1)^n is smooth on each side of theta_m
            // but for n < 1 its derivative is unbounded at theta_1, so the rule converges algebraically there
            const double scale = std::abs(want.normal);
            EXPECT_NEAR(got.normal, want.normal, 2e-3 * scale) << at;
            EXPECT_NEAR(got.drawbar_pull, want.drawbar_pull, 2e-3 * scale) << at;
            EXPECT_NEAR(got.torque, want.torque, 2e-3 * scale * wheel.radius) << at;
            EXPECT_NEAR(got.lateral, want.lateral, 2e-3 * scale) << at;
            EXPECT_NEAR(got.entry_angle, ref.theta1(), 1e-12) << at;
            EXPECT_NEAR(got.max_stress_angle, ref.thetam(), 1e-12) << at;
          }
        }
      }
    }
  }
}

TEST(WheelSoilForces, TwelveNodesStayWithinHalfAPerCentOfTheReference) {
  // the simulator's default node count
  const WheelShape wheel{0.1, 0.08};
  for (const char* name : {"dry_sand", "sandy_loam", "lunar_soil"}) {
    const SoilParameters soil = preset(name);
    for (double s : {0.0, 0.2, 0.6}) {
      const Reference ref{soil, wheel, 0.015, s, 0.0, 0.0};
      const WheelSoilForces want = reference_forces(ref);
      const WheelSoilForces got = mobmanip::wheel_soil_forces(soil, wheel, state_of(0.015, s));
      EXPECT_NEAR(got.normal, want.normal, 5e-3 * want.normal) << name << " s " << s;
      EXPECT_NEAR(got.drawbar_pull, want.drawbar_pull, 5e-3 * want.normal) << name << " s " << s;
    }
  }
}

TEST(WheelSoilForces, PreSinkageContinuesBekkersCurve) {
  // a wheel in a rut: the stress along the rim is the virgin soil's at the total depth
  const WheelShape wheel{0.1, 0.08};
  const SoilParameters soil = preset("dry_sand");
  const Reference ref{soil, wheel, 0.01, 0.1, 0.0, 0.012};
  const WheelSoilForces want = reference_forces(ref);
  const WheelSoilForces got = mobmanip::wheel_soil_forces(soil, wheel, state_of(0.01, 0.1, 0.0, 0.012), 24);
  EXPECT_NEAR(got.normal, want.normal, 2e-3 * want.normal);
  const WheelSoilForces virgin = mobmanip::wheel_soil_forces(soil, wheel, state_of(0.01, 0.1), 24);
  EXPECT_GT(got.normal, 1.5 * virgin.normal);
  // at the entry the stress is the pressure that made the rut, k z0^n
  const double k = soil.k_c / wheel.width + soil.k_phi;
  EXPECT_NEAR(mobmanip::wheel_normal_stress(soil, wheel, state_of(0.01, 0.1, 0.0, 0.012), got.entry_angle),
              k * std::pow(0.012, soil.n), 1e-6 * k * std::pow(0.012, soil.n));
}

TEST(WheelSoilForces, RollingResistsAndSlipBuildsThrust) {
  const WheelShape wheel{0.1, 0.08};
  const SoilParameters soil = preset("dry_sand");
  const double z = mobmanip::wheel_sinkage_for_load(soil, wheel, 50.0, 0.0);
  // a towed wheel (s = 0 ... slightly negative) feels a drag: the rim's normal stress points backwards
  EXPECT_LT(mobmanip::wheel_soil_forces(soil, wheel, state_of(z, 0.0)).drawbar_pull, 0.0);
  double previous = -1e9;
  for (double s = 0.0; s <= 0.8 + 1e-9; s += 0.1) {
    const WheelSoilForces f = mobmanip::wheel_soil_forces(soil, wheel, state_of(z, s));
    EXPECT_GT(f.drawbar_pull, previous) << "s " << s;  // thrust grows with slip (Janosi-Hanamoto)
    EXPECT_GT(f.torque, 0.0) << "s " << s;             // a driven wheel works against the soil's shear
    previous = f.drawbar_pull;
  }
  // the pull cannot exceed the soil's shear strength over the contact: c A + W tan phi (Coulomb)
  const WheelSoilForces f = mobmanip::wheel_soil_forces(soil, wheel, state_of(z, 0.999));
  const double contact_length = wheel.radius * f.entry_angle;  // the rim's arc in contact (theta_2 = 0)
  EXPECT_LT(f.drawbar_pull, soil.cohesion * wheel.width * contact_length + f.normal * std::tan(soil.friction_angle));
  // a braked wheel (s < 0) is pushed back
  EXPECT_LT(mobmanip::wheel_soil_forces(soil, wheel, state_of(z, -0.5)).drawbar_pull, 0.0);
  EXPECT_LT(mobmanip::wheel_soil_forces(soil, wheel, state_of(z, -0.5)).torque, 0.0);
}

TEST(WheelSoilForces, LateralForceOpposesTheSlipAngle) {
  const WheelShape wheel{0.1, 0.08};
  const SoilParameters soil = preset("lunar_soil");
  EXPECT_EQ(mobmanip::wheel_soil_forces(soil, wheel, state_of(0.02, 0.2, 0.0)).lateral, 0.0);
  const double left = mobmanip::wheel_soil_forces(soil, wheel, state_of(0.02, 0.2, 0.3)).lateral;
  const double right = mobmanip::wheel_soil_forces(soil, wheel, state_of(0.02, 0.2, -0.3)).lateral;
  EXPECT_LT(left, 0.0);
  EXPECT_NEAR(right, -left, 1e-9 * std::abs(left));
  EXPECT_LT(std::abs(mobmanip::wheel_soil_forces(soil, wheel, state_of(0.02, 0.2, 0.1)).lateral), std::abs(left));
}

TEST(WheelSoilForces, NoContactNoForce) {
  const SoilParameters soil = preset("dry_sand");
  const WheelSoilForces f = mobmanip::wheel_soil_forces(soil, WheelShape{}, state_of(0.0, 0.5));
  EXPECT_EQ(f.normal, 0.0);
  EXPECT_EQ(f.drawbar_pull, 0.0);
  EXPECT_EQ(f.torque, 0.0);
  EXPECT_EQ(mobmanip::wheel_soil_forces(soil, WheelShape{}, state_of(-0.01, 0.5)).normal, 0.0);
}

TEST(WheelSinkage, CarriesTheLoadAndGrowsWithIt) {
  const WheelShape wheel{0.1, 0.08};
  for (const char* name : {"dry_sand", "sandy_loam", "clayey_soil", "lunar_soil"}) {
    const SoilParameters soil = preset(name);
    double previous = 0.0;
    for (double load : {10.0, 50.0, 200.0}) {
      const double z = mobmanip::wheel_sinkage_for_load(soil, wheel, load, 0.2);
      ASSERT_LT(z, wheel.radius) << name;
      EXPECT_NEAR(mobmanip::wheel_soil_forces(soil, wheel, state_of(z, 0.2)).normal, load, 1e-5 * load) << name;
      EXPECT_GT(z, previous) << name;
      previous = z;
    }
  }
  // wider wheel, less sinkage (the paper's case for wide wheels on soft ground)
  const SoilParameters sand = preset("dry_sand");
  EXPECT_LT(mobmanip::wheel_sinkage_for_load(sand, WheelShape{0.1, 0.16}, 50.0, 0.0),
            mobmanip::wheel_sinkage_for_load(sand, WheelShape{0.1, 0.08}, 50.0, 0.0));
}

TEST(SoilParameters, PresetsAreValidAndBadValuesNamed) {
  for (const char* name : {"dry_sand", "sandy_loam", "clayey_soil", "lunar_soil"})
    EXPECT_EQ(mobmanip::soil_error(preset(name)), "") << name;
  SoilParameters unknown;
  EXPECT_FALSE(mobmanip::soil_preset("quicksand", unknown));
  const SoilParameters good = preset("dry_sand");
  auto error_with = [&](auto change) {
    SoilParameters s = good;
    change(s);
    return mobmanip::soil_error(s);
  };
  EXPECT_NE(error_with([](SoilParameters& s) { s.n = 0.0; }).find("n"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.k_phi = 0.0; }).find("k_phi"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.k_c = -1.0; }).find("k_c"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.cohesion = -1.0; }).find("cohesion"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.friction_angle = 1.5; }).find("friction"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.shear_modulus = 0.0; }).find("shear"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.max_stress_a1 = 0.7; }).find("a0"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.exit_angle_ratio = 1.0; }).find("exit"), std::string::npos);
  EXPECT_NE(error_with([](SoilParameters& s) { s.n = std::nan(""); }).find("finite"), std::string::npos);
}

TEST(WheelSlip, DefinitionAndRegularisation) {
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(1.0, 0.8, 0.01), 0.2);   // driving: (r w - v) / r w
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(0.8, 1.0, 0.01), -0.2);  // braking: (r w - v) / v
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(1.0, 0.0, 0.01), 1.0);   // spinning in place
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(0.0, 1.0, 0.01), -1.0);  // locked and sliding
  // the formula is signed, so callers look along the rim's motion: reversing at r w = -1, v = -0.8 is
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(1.0, 0.8, 0.01), 0.2);     // the same slip as driving forward
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(0.0, 0.001, 0.01), -0.1);  // creeping: linear below v_min
  EXPECT_DOUBLE_EQ(mobmanip::wheel_slip(0.0, 0.0, 0.01), 0.0);
}

}  // namespace
