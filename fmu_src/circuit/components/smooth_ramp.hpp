// A continuously differentiable max(x, 0) that is exact outside [0, w]: 0 for x <= 0, x for
// x >= w, and 2 x^2/w - x^3/w^2 between (the cubic matching value and slope at both ends,
// monotone). Valve openings and end-stop penetrations go through it, so a closed-form
// static balance holds exactly once the poppet is w off its seat.
#pragma once

namespace gp::circuit {

inline double smoothRamp(double x, double w) {
  if (x <= 0.0) return 0.0;
  if (x >= w) return x;
  const double s = x / w;
  return x * s * (2.0 - s);
}

// d smoothRamp / dx, in [0, 1].
inline double smoothRampSlope(double x, double w) {
  if (x <= 0.0) return 0.0;
  if (x >= w) return 1.0;
  const double s = x / w;
  return s * (4.0 - 3.0 * s);
}

}  // namespace gp::circuit
