#include "pump/geometry/angle_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gp::pump {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::vector<double> sampled(int n, double (*f)(double)) {
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) y[k] = f(kTwoPi * k / n);
  return y;
}
double smooth(double x) { return std::sin(3 * x) + 0.5 * std::cos(7 * x); }
double smoothDerivative(double x) { return 3 * std::cos(3 * x) - 3.5 * std::sin(7 * x); }

double maxError(const PeriodicTable& t, bool derivative) {
  double e = 0;
  for (int k = 0; k < 1000; ++k) {
    const double x = kTwoPi * (k + 0.37) / 1000;
    e = std::max(e, std::abs((derivative ? t.derivative(x) : t.value(x)) - (derivative ? smoothDerivative(x) : smooth(x))));
  }
  return e;
}

TEST(PeriodicTable, SplineIsFourthOrderAccurate) {
  const double e1 = maxError(PeriodicTable(sampled(100, smooth)), false);
  const double e2 = maxError(PeriodicTable(sampled(200, smooth)), false);
  EXPECT_LT(e1, 1e-4);
  EXPECT_GT(e1 / e2, 12.0);  // ~16 for fourth order
  const double d1 = maxError(PeriodicTable(sampled(100, smooth)), true);
  const double d2 = maxError(PeriodicTable(sampled(200, smooth)), true);
  EXPECT_LT(d1, 5e-3);
  EXPECT_GT(d1 / d2, 6.0);  // ~8 for third order in the derivative
}

TEST(PeriodicTable, InterpolatesSamplesAndWrapsAnyAngle) {
  const std::vector<double> y = sampled(64, smooth);
  for (auto kind : {PeriodicTable::Kind::spline, PeriodicTable::Kind::monotone}) {
    const PeriodicTable t(y, kind);
    for (int k = 0; k < 64; ++k) EXPECT_NEAR(t.value(kTwoPi * k / 64), y[k], 1e-12);
    for (double x : {0.3, 2.9, 6.1}) {
      EXPECT_NEAR(t.value(x + 3 * kTwoPi), t.value(x), 1e-10);
      EXPECT_NEAR(t.value(x - 5 * kTwoPi), t.value(x), 1e-10);
      EXPECT_NEAR(t.derivative(x - kTwoPi), t.derivative(x), 1e-9);
    }
    // Continuous across 2 pi.
    EXPECT_NEAR(t.value(kTwoPi - 1e-9), t.value(0.0), 1e-7);
    EXPECT_NEAR(t.derivative(kTwoPi - 1e-9), t.derivative(1e-9), 1e-6);
  }
}

TEST(PeriodicTable, SplineDerivativeIntegratesToZero) {
  const PeriodicTable t(sampled(50, smooth));
  double integral = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) integral += t.derivative(kTwoPi * (k + 0.5) / n) * kTwoPi / n;
  EXPECT_NEAR(integral, 0.0, 1e-8);
}

TEST(PeriodicTable, MonotoneKindDoesNotOvershootANonNegativePulse) {
  // An opening-area-like column: zero, a steep ramp, a plateau, zero.
  std::vector<double> y(90, 0.0);
  for (int k = 20; k < 40; ++k) y[k] = 1.0;
  y[19] = 0.5;
  const PeriodicTable monotone(y, PeriodicTable::Kind::monotone);
  const PeriodicTable spline(y, PeriodicTable::Kind::spline);
  double lo = 1, hi = 0, splineLo = 1;
  for (int k = 0; k < 9000; ++k) {
    const double x = kTwoPi * k / 9000;
    lo = std::min(lo, monotone.value(x));
    hi = std::max(hi, monotone.value(x));
    splineLo = std::min(splineLo, spline.value(x));
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
  EXPECT_LT(splineLo, -1e-3);  // the spline would (the reason for the monotone kind)
}

}  // namespace
}  // namespace gp::pump
