// CheckValve: closed (leakage area), opening between cracking and full-open pressure, full
// open and reversed, each against the orifice law through the expected area.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "circuit/components/check_valve.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

constexpr double kD = 6e-3, kCrack = 0.5e5, kOpen = 2e5, kLeak = 1e-10, kCd = 0.7, kRe = 1000.0;
const double kAmax = std::numbers::pi * kD * kD / 4.0;

// Orifice law through `area`, transition at the full opening's diameter, upstream fluid.
double law(double pin, double pout, double area) {
  const fluid::FluidState s = defaultFluid().at(pin > pout ? pin : pout, 323.15);
  const double v = kRe * s.kinematicViscosity / (kCd * kD);
  const double pcr = 0.5 * s.density * v * v;
  const double dp = pin - pout;
  return kCd * area * std::sqrt(2.0 * s.density) * dp / std::pow(dp * dp + pcr * pcr, 0.25);
}

struct Result {
  double m, opening;
};
Result valve(double pin, double pout) {
  Harness h(checkValveType());
  h.real("inlet.p") = pin;
  h.real("outlet.p") = pout;
  h.initialize();
  return {h.get("m_flow"), h.get("opening")};
}

TEST(CheckValve, ClosedBelowCrackingLeaksThroughTheLeakageArea) {
  const double pout = 10e5;
  for (const double dp : {0.2e5, 0.49e5}) {
    const Result r = valve(pout + dp, pout);
    EXPECT_EQ(r.opening, 0.0);
    // Within the transition (0.22 bar here) the laws of the two sides are blended; their
    // densities differ by dp / K ~ 1e-5.
    EXPECT_NEAR(r.m / law(pout + dp, pout, kLeak), 1.0, 1e-5) << dp;
  }
  // Reversed: closed, the leakage flows back.
  const Result back = valve(pout, pout + 50e5);
  EXPECT_EQ(back.opening, 0.0);
  EXPECT_LT(back.m, 0.0);
  EXPECT_NEAR(back.m / law(pout, pout + 50e5, kLeak), 1.0, 1e-6);  // the blend of sides: exact beyond p_w
}

TEST(CheckValve, OpensSmoothlyBetweenCrackingAndFullOpen) {
  const double pout = 10e5;
  // Halfway: smoothStep(1/2) = 1/2; a quarter: 3/16 - 2/64 = 0.15625.
  const Result half = valve(pout + 0.5 * (kCrack + kOpen), pout);
  EXPECT_DOUBLE_EQ(half.opening, 0.5);
  EXPECT_NEAR(half.m / law(pout + 0.5 * (kCrack + kOpen), pout, kLeak + 0.5 * kAmax), 1.0, 1e-9);
  const Result quarter = valve(pout + kCrack + 0.25 * (kOpen - kCrack), pout);
  EXPECT_NEAR(quarter.opening, 0.15625, 1e-12);
  // Monotone, continuous opening and flow.
  double lastOpening = -1.0, lastFlow = -1.0;
  for (double dp = 0.0; dp <= 3e5; dp += 0.05e5) {
    const Result r = valve(pout + dp, pout);
    EXPECT_GE(r.opening, lastOpening);
    EXPECT_GT(r.m, lastFlow);
    lastOpening = r.opening;
    lastFlow = r.m;
  }
}

TEST(CheckValve, FullyOpenIsAnOrificeOfTheFullArea) {
  const double pin = 40e5, pout = 30e5;
  const Result r = valve(pin, pout);
  EXPECT_EQ(r.opening, 1.0);
  EXPECT_NEAR(r.m / law(pin, pout, kLeak + kAmax), 1.0, 1e-9);
  // Figure: 10 bar across a 6 mm check valve, 0.82 kg/s (about 57 L/min).
  EXPECT_NEAR(r.m, 0.817, 0.001);
}

TEST(CheckValve, RefusesAFullOpenPressureBelowCracking) {
  Harness h(checkValveType());
  h.real("fullOpenPressure") = 0.4e5;
  try {
    h.initialize();
    FAIL() << "accepted fullOpenPressure < crackingPressure";
  } catch (const fmi2::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'fullOpenPressure' = 40000: must exceed crackingPressure = 50000"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace gp::circuit::test
