// Orifice: the turbulent law against C_d A sqrt(2 rho dp) (rho of the upstream side), the
// laminar branch against its closed-form conductance 2 C_d^2 A d / (Re_cr nu), refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "circuit/components/orifice.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

constexpr double kD = 2e-3, kCd = 0.7, kRe = 1000.0;
const double kArea = std::numbers::pi * kD * kD / 4.0;

struct Flow {
  double m, V;
};

Flow orificeAt(double pin, double pout, double Tin, double Tout) {
  Harness h(orificeType());
  h.real("inlet.p") = pin;
  h.real("outlet.p") = pout;
  h.real("inlet.T") = Tin;
  h.real("outlet.T") = Tout;
  h.initialize();
  return {h.get("m_flow"), h.get("V_flow")};
}

// rho (Re nu / (C_d d))^2 / 2 (flow_laws.hpp), independently.
double transition(const fluid::FluidState& s) {
  const double v = kRe * s.kinematicViscosity / (kCd * kD);
  return 0.5 * s.density * v * v;
}

TEST(Orifice, TurbulentFlowIsCdATimesSqrtTwoRhoDp) {
  const fluid::FluidModel fluid = defaultFluid();
  const double pin = 80e5, pout = 3e5, T = 323.15;
  const fluid::FluidState up = fluid.at(pin, T);
  const double dp = pin - pout;
  const double turbulent = kCd * kArea * std::sqrt(2.0 * up.density * dp);
  const double pcr = transition(up);
  ASSERT_LT(pcr, 0.05 * dp);  // well turbulent
  const Flow f = orificeAt(pin, pout, T, T);
  // The regularised law is the turbulent one times (1 + (p_cr/dp)^2)^(-1/4).
  EXPECT_NEAR(f.m / turbulent, std::pow(1.0 + (pcr / dp) * (pcr / dp), -0.25), 1e-12);
  EXPECT_NEAR(f.m / turbulent, 1.0, 0.25 * (pcr / dp) * (pcr / dp) + 1e-12);
  EXPECT_NEAR(f.V, f.m / up.density, 1e-15);
  // Figure: 0.252 kg/s (17.6 L/min) through 2 mm at 77 bar.
  EXPECT_NEAR(f.m, 0.2522, 1e-3);
}

TEST(Orifice, ReverseFlowTakesTheOutletsFluid) {
  const fluid::FluidModel fluid = defaultFluid();
  const double pin = 2e5, pout = 60e5, Tin = 300.0, Tout = 360.0;
  const fluid::FluidState up = fluid.at(pout, Tout);
  const double dp = pout - pin;
  const Flow f = orificeAt(pin, pout, Tin, Tout);
  const double pcr = transition(up);
  const double expected = -kCd * kArea * std::sqrt(2.0 * up.density) * dp / std::pow(dp * dp + pcr * pcr, 0.25);
  EXPECT_NEAR(f.m / expected, 1.0, 1e-12);
  EXPECT_NEAR(f.V, f.m / up.density, 1e-15);
  // The inlet's (colder, denser) fluid would give a different flow: the side matters.
  EXPECT_GT(std::abs(std::sqrt(fluid.at(pin, Tin).density / up.density) - 1.0), 0.01);
}

TEST(Orifice, LaminarBranchIsLinearWithTheReynoldsConductance) {
  const fluid::FluidModel fluid = defaultFluid();
  const double p = 10e5, T = 323.15;
  const fluid::FluidState s = fluid.at(p, T);
  const double pcr = transition(s);
  // Far below the transition: m = [2 C_d^2 A d / (Re_cr nu)] dp, the laminar law the
  // critical Reynolds number defines (Re = C_d d sqrt(2 dp/rho) / nu at p_cr).
  const double conductance = 2.0 * kCd * kCd * kArea * kD / (kRe * s.kinematicViscosity);
  for (const double dp : {1e-4 * pcr, 1e-3 * pcr}) {
    const Flow f = orificeAt(p + 0.5 * dp, p - 0.5 * dp, T, T);
    EXPECT_NEAR(f.m / (conductance * dp), 1.0, 1e-5) << dp;
  }
  // And the same backwards, antisymmetric.
  const Flow forward = orificeAt(p + 50.0, p - 50.0, T, T), backward = orificeAt(p - 50.0, p + 50.0, T, T);
  EXPECT_NEAR(forward.m, -backward.m, 1e-9 * std::abs(forward.m));
  EXPECT_GT(pcr, 1e4);  // figure: ~3.3 bar for 2 mm at Re_cr 1000, 50 degC
}

TEST(Orifice, RefusesADiameterOutsideItsRangeNamingIt) {
  Harness h(orificeType());
  h.real("diameter") = -1e-3;
  try {
    h.initialize();
    FAIL() << "accepted a negative diameter";
  } catch (const fmi2::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'diameter' = -0.001"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("minimum"), std::string::npos) << e.what();
  }
}

TEST(Orifice, OutputDerivativeFollowsTheRampedPressure) {
  Harness h(orificeType());
  h.real("inlet.p") = 50e5;
  h.initialize();
  h.ramp("inlet.p", 1e8);  // Pa/s
  const double m0 = h.get("m_flow");
  const double dm = h.outputDerivative("m_flow");
  // dm/dt = dm/dp_in dp_in/dt, dm/dp_in of the law written out here (density, viscosity
  // and transition at the inlet pressure), by a central difference over +-10 Pa.
  const fluid::FluidModel fluid = defaultFluid();
  const auto law = [&](double pin) {
    const fluid::FluidState s = fluid.at(pin, 323.15);
    const double dp = pin - 101325.0, pcr = transition(s);
    return kCd * kArea * std::sqrt(2.0 * s.density) * dp / std::pow(dp * dp + pcr * pcr, 0.25);
  };
  EXPECT_NEAR(m0 / law(50e5), 1.0, 1e-12);
  const double slope = (law(50e5 + 10.0) - law(50e5 - 10.0)) / 20.0;
  EXPECT_NEAR(dm / (slope * 1e8), 1.0, 1e-6);
  // The naive m/(2 dp) misses the density and transition terms by ~2e-3: the test sees them.
  EXPECT_GT(std::abs(dm / (m0 / (2.0 * (50e5 - 101325.0)) * 1e8) - 1.0), 1e-3);
  h.step(1e-4);
  EXPECT_DOUBLE_EQ(h.get("inlet.p"), 50e5 + 1e4);
}

}  // namespace
}  // namespace gp::circuit::test
