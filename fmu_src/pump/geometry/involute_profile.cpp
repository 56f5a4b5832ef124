#include "pump/geometry/involute_profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gp::pump::geometry {

double involute(double angle) { return std::tan(angle) - angle; }

double inverseInvolute(double value) {
  if (value <= 0.0) return 0.0;
  // inv(t) ~ t^3 / 3 for small t; Newton on tan(t) - t - v, derivative tan^2(t).
  double t = std::cbrt(3.0 * value);
  t = std::min(t, 1.5);
  for (int k = 0; k < 50; ++k) {
    const double tn = std::tan(t);
    const double step = (tn - t - value) / (tn * tn);
    t -= step;
    if (t <= 0.0) t = 1e-9;
    if (t >= 1.57) t = 1.5699;
    if (std::abs(step) < 1e-15) break;
  }
  return t;
}

double ToothProfile::halfPitchAngle() const { return std::numbers::pi / teeth; }

double ToothProfile::halfAngle(double radius) const {
  if (radius <= baseRadius) return baseHalfAngle;
  return baseHalfAngle - involute(std::acos(baseRadius / radius));
}

double ToothProfile::radiusAtHalfAngle(double angle) const {
  return baseRadius / std::cos(inverseInvolute(baseHalfAngle - angle));
}

double ToothProfile::flankStartRadius() const { return std::max(baseRadius, rootRadius); }

double ToothProfile::tipLandThickness() const { return 2.0 * tipRadius * tipHalfAngle(); }

double ToothProfile::outlineRadius(double delta) const {
  const double pitch = 2.0 * halfPitchAngle();
  double d = std::remainder(delta, pitch);  // offset from the nearest tooth centre
  d = std::abs(d);
  if (d <= tipHalfAngle()) return tipRadius;
  if (d < halfAngle(flankStartRadius())) return radiusAtHalfAngle(d);
  return rootRadius;
}

double ToothProfile::thicknessAt(double radius) const { return 2.0 * radius * halfAngle(radius); }

ToothProfile makeToothProfile(int teeth, double normalModule, double normalPressureAngle, double helixAngle,
                              double profileShift, double addendumCoefficient, double dedendumCoefficient) {
  ToothProfile p;
  p.teeth = teeth;
  p.normalModule = normalModule;
  p.transverseModule = normalModule / std::cos(helixAngle);
  p.transversePressureAngle = std::atan(std::tan(normalPressureAngle) / std::cos(helixAngle));
  p.profileShift = profileShift;
  p.pitchRadius = 0.5 * p.transverseModule * teeth;
  p.baseRadius = p.pitchRadius * std::cos(p.transversePressureAngle);
  p.tipRadius = p.pitchRadius + normalModule * (addendumCoefficient + profileShift);
  p.rootRadius = p.pitchRadius - normalModule * (dedendumCoefficient - profileShift);
  const double pitchThickness = 0.5 * std::numbers::pi * p.transverseModule +
                                2.0 * profileShift * normalModule * std::tan(p.transversePressureAngle);
  p.baseHalfAngle = pitchThickness / (2.0 * p.pitchRadius) + involute(p.transversePressureAngle);
  return p;
}

}  // namespace gp::pump::geometry
