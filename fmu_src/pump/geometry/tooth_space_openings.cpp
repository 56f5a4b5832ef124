#include "pump/geometry/tooth_space_openings.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gp::pump::geometry {
namespace {
constexpr double kPi = std::numbers::pi;

// Antiderivative of smoothstep s(t) = 3t^2 - 2t^3 on [0, 1], continued by 0 and t - 1/2.
double smoothstepIntegral(double t) {
  if (t <= 0) return 0.0;
  if (t >= 1) return t - 0.5;
  return t * t * t - 0.5 * t * t * t * t;
}

// Integral over [from, to] of the indicator of [lower, upper], edges smoothed.
double smoothArcMeasure(double from, double to, double lower, double upper) {
  return smoothRiseIntegral(from, to, lower, kCasingEdgeSmoothing) -
         smoothRiseIntegral(from, to, upper, kCasingEdgeSmoothing);
}
}  // namespace

double smoothRise(double x, double edge, double width) {
  const double t = std::clamp((x - edge) / width + 0.5, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

double smoothRiseIntegral(double from, double to, double edge, double width) {
  auto F = [&](double x) { return width * smoothstepIntegral((x - edge) / width + 0.5); };
  return F(to) - F(from);
}

double casingOutletWidth(const ToothProfile& g, double psi, double sealEnd) {
  psi = std::remainder(psi, 2.0 * kPi);
  const double half = g.halfPitchAngle() - g.tipHalfAngle();
  return g.tipRadius * smoothArcMeasure(psi - half, psi + half, sealEnd - 2.0 * kPi, 0.0);
}

double casingInletWidth(const ToothProfile& g, double psi, double sealStart) {
  psi = std::remainder(psi, 2.0 * kPi);
  const double half = g.halfPitchAngle() - g.tipHalfAngle();
  return g.tipRadius * smoothArcMeasure(psi - half, psi + half, 0.0, sealStart);
}

double leadingTipSealFraction(const ToothProfile& g, double psi, double sealStart, double sealEnd) {
  double centre = std::fmod(psi + g.halfPitchAngle(), 2.0 * kPi);
  if (centre < 0) centre += 2.0 * kPi;
  const double half = g.tipHalfAngle();
  return std::clamp(smoothArcMeasure(centre - half, centre + half, sealStart, sealEnd) / (2.0 * half), 0.0, 1.0);
}

}  // namespace gp::pump::geometry
