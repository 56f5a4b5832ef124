// ISO VG 46 properties against the figures of PHYSICS.md and their own definitions.
#include <gtest/gtest.h>

#include <cmath>

#include "pump/fluid/fluid_properties.hpp"

using gp::pump::FluidModel;
using gp::pump::FluidParameters;

namespace {
FluidParameters liquidOnly() {
  FluidParameters f;
  f.airFraction = 0.0;
  return f;
}
}  // namespace

TEST(FluidProperties, WaltherFitReproducesBothViscosityPoints) {
  const FluidModel fluid{FluidParameters{}};
  const double pRef = fluid.parameters().referencePressure;
  EXPECT_NEAR(fluid.at(pRef, 313.15).kinematicViscosity, 46e-6, 46e-6 * 2e-3);
  EXPECT_NEAR(fluid.at(pRef, 373.15).kinematicViscosity, 6.8e-6, 6.8e-6 * 2e-3);
  // Between the points the viscosity falls monotonically (about 28-31 cSt at 50 degC for VG 46).
  const double nu50 = fluid.at(pRef, 323.15).kinematicViscosity;
  EXPECT_GT(nu50, 26e-6);
  EXPECT_LT(nu50, 32e-6);
}

TEST(FluidProperties, DensityAndBulkModulusOfTheLiquid) {
  const FluidModel fluid{liquidOnly()};
  const double pRef = fluid.parameters().referencePressure;
  EXPECT_NEAR(fluid.at(pRef, 288.15).density, 870.0, 1e-9);
  // Thermal expansion: rho(50 C) = rho(15 C) exp(-alpha 35 K).
  EXPECT_NEAR(fluid.at(pRef, 323.15).density, 870.0 * std::exp(-6.5e-4 * 35.0), 1e-9);
  const double k50 = fluid.at(pRef, 323.15).bulkModulus;
  EXPECT_GT(k50, 1.4e9);
  EXPECT_LT(k50, 1.8e9);
  // dK/dp of the liquid equals the Murnaghan slope.
  const double dKdp = (fluid.at(200e5, 323.15).bulkModulus - fluid.at(100e5, 323.15).bulkModulus) / 100e5;
  EXPECT_NEAR(dKdp, 10.5, 1e-6);
}

TEST(FluidProperties, BulkModulusIsConsistentWithDensity) {
  // K = rho / (d rho / dp): the definition the pressure build-up equation relies on, checked
  // by a central difference of the density, with and without entrained air.
  for (double air : {0.0, 0.005, 0.05}) {
    FluidParameters parameters;
    parameters.airFraction = air;
    const FluidModel fluid{parameters};
    // Including a cavitating state below the floor (1000 Pa) and a negative state pressure.
    for (double p : {-2e4, 300.0, 0.3e5, 1e5, 5e5, 50e5, 250e5}) {
      if (p < 0 && air == 0.0) continue;  // liquid only: K ~ 1e18 there, beyond a difference quotient
      const double dp = 1e-4 * std::max(std::abs(p), 1e4);
      const double drho = fluid.at(p + dp, 323.15).density - fluid.at(p - dp, 323.15).density;
      const double kNumeric = fluid.at(p, 323.15).density * 2.0 * dp / drho;
      EXPECT_NEAR(fluid.at(p, 323.15).bulkModulus / kNumeric, 1.0, 1e-5) << "air " << air << " p " << p;
    }
  }
}

TEST(FluidProperties, EntrainedAirSoftensTheFluidAtLowPressureOnly) {
  const FluidModel withAir{FluidParameters{}};
  const FluidModel liquid{liquidOnly()};
  const double kAir1 = withAir.at(1e5, 323.15).bulkModulus;
  const double kLiq1 = liquid.at(1e5, 323.15).bulkModulus;
  EXPECT_LT(kAir1, 0.1 * kLiq1);  // 0.5 % free air at 1 bar: K of order n p / a ~ 0.03 GPa
  // At 200 bar the air is dissolved down to a negligible volume: within 2 % of the liquid.
  EXPECT_NEAR(withAir.at(200e5, 323.15).bulkModulus / liquid.at(200e5, 323.15).bulkModulus, 1.0, 0.02);
  // Gas-fraction formula of PHYSICS.md evaluated independently at 1 bar (p = p_a).
  const double n = 1.4, a = 0.005, pa = 101325.0, p = 1e5;
  const double el = liquid.at(p, 323.15).bulkModulus;
  const double e = el * (1 + a * std::pow(pa / p, 1 / n)) / (1 + a * std::pow(pa, 1 / n) * el / (n * std::pow(p, (n + 1) / n)));
  EXPECT_NEAR(kAir1 / e, 1.0, 0.01);
}

TEST(FluidProperties, CavitatingStatesStayFiniteAndMonotone) {
  const FluidModel fluid{FluidParameters{}};
  double last = 0.0;
  EXPECT_TRUE(std::isfinite(fluid.at(-1e7, 323.15).bulkModulus));  // an absurd Newton iterate
  for (double p : {-2e4, -1e4, 0.0, 500.0, 1000.0, 2000.0}) {
    const auto s = fluid.at(p, 323.15);
    EXPECT_TRUE(std::isfinite(s.density) && std::isfinite(s.bulkModulus)) << p;
    EXPECT_GT(s.density, last) << p;  // density strictly increasing: mass stays a function of p
    EXPECT_GT(s.bulkModulus, 0.0) << p;
    last = s.density;
  }
}
