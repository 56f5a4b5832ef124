#include "simulation/pump_inputs.hpp"

#include <cmath>

namespace gp::simulation {

PumpInputs rampedInputs(const PumpInputs& u, const PumpInputRates& r, double dt) {
  // x + 0 * dt is x: held inputs give bitwise the values of the step's start.
  PumpInputs v = u;
  v.shaftSpeed += r.shaftAcceleration * dt;
  v.inletPressure += r.inletPressure * dt;
  v.outletPressure += r.outletPressure * dt;
  v.inletTemperature += r.inletTemperature * dt;
  v.outletTemperature += r.outletTemperature * dt;
  v.inletImpedance += r.inletImpedance * dt;
  v.outletImpedance += r.outletImpedance * dt;
  return v;
}

double timeToTurn(double delta, double speed, double acceleration) {
  if (acceleration == 0.0) {
    // The constant-speed case as before the ramps (bitwise): delta / speed.
    if (speed == 0.0) return -1.0;
    const double t = delta / speed;
    return t >= 0.0 ? t : -1.0;
  }
  // a t^2 + b t + c = 0 with a = acceleration / 2, b = speed, c = -delta; the stable
  // pair of roots q / a and c / q (no cancellation between b and the square root).
  const double a = 0.5 * acceleration, b = speed, c = -delta;
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0) return -1.0;  // the shaft turns back before it gets there
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double best = -1.0;
  auto consider = [&](double t) {
    if (std::isfinite(t) && t >= 0.0 && (best < 0.0 || t < best)) best = t;
  };
  if (q != 0.0) {
    consider(q / a);
    consider(c / q);
  } else {
    consider(0.0);  // b = 0 and delta = 0
  }
  return best;
}

}  // namespace gp::simulation
