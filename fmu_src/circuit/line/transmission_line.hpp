// A lossless hydraulic transmission line (TLM, Krus, Jansson, Palmberg 1990; the Hopsan
// TLM line HydraulicTLMlossless) between end a and end b, advanced between communication
// points. With m_x the mass flow INTO the line at end x and p_x = c_x + Zc m_x there,
//   c_a(t) = c_b(t - T) + 2 Zc m_b(t - T) = 2 p_b(t - T) - c_b(t - T),
//   c_b(t) = c_a(t - T) + 2 Zc m_a(t - T) = 2 p_a(t - T) - c_a(t - T):
// the characteristics at t are known from the history alone, so a communication step
// h <= T never needs the present step's inputs (the point of TLM); h > T is refused.
// The history is sampled at the communication points and interpolated linearly at t - T.
//
// Damping (Krus et al.; Hopsan's low-pass coefficient alpha, c = alpha c + (1 - alpha)
// c_new per time step): here the first-order low-pass that formula discretises,
//   tau dc/dt = c_new(t) - c,   tau = -T / ln(alpha),
// solved exactly over the piecewise-linear history, so that the result does not depend
// on the communication step; alpha is Krus' factor for a step of one delay (a step h
// with c_new held gives alpha^(h/T)). Hopsan applies its alpha per simulation step h,
// so its alpha_H corresponds to alpha = alpha_H^(T/h) here. The filter stands for the
// friction losses only qualitatively: it damps the line's resonances, passes steady
// pressures and flows unchanged, and delays the waves by about tau, which adds tau / Zc
// to the line's capacitance T / Zc (a pressure step dp at the node stores dp (T + tau) / Zc
// once the waves have settled, against the lossless line's mean dp T / Zc).
//
// The history is sampled at the communication points and linear in between. A front
// therefore spreads over one step; where T is not a multiple of the step, every passage
// re-samples it and widens it by up to a step more (the numerical diffusion of the
// interpolation); steps that divide T keep it sharp. Over a step the inputs (m_a, p_b)
// follow their ramps and the stored mass integrates m_a + m_b exactly for that picture.
#pragma once

#include <span>
#include <vector>

#include "circuit/line/line_properties.hpp"
#include "circuit/line/wave_history.hpp"

namespace gp::circuit {

// The inputs at a communication point: the flow into the line at the wave port a, the
// node pressure at the pressure port b; and their rates over the next step.
struct LineInputs {
  double massFlowA = 0.0;  // kg/s, into the line at a
  double pressureB = 0.0;  // Pa
};

// The masses that entered the line over a step (kg): at a (the integral of a.m_flow) and at
// b (the integral of the flow into the line there, -(mass delivered to the node)).
struct StepMasses {
  double intoA = 0.0;
  double intoB = 0.0;
};

struct LineCharacteristics {
  double a = 0.0;  // Pa, c_a (or its rate, Pa/s)
  double b = 0.0;  // Pa, c_b
};

class TransmissionLine {
 public:
  // At rest at initialPressure, or in steady flow initialMassFlow from a to b, up to t0.
  TransmissionLine(const LineParameters& parameters, double startTime);

  const LineProperties& properties() const { return properties_; }
  double time() const { return time_; }
  const LineCharacteristics& characteristics() const { return c_; }
  // kg, the mass in the line: its initial mass plus the integral of m_a + m_b.
  double storedMass() const { return properties_.initialMass + massGain_; }
  // The port relations p = c + Zc m at the present characteristics.
  double pressureA(double massFlowA) const { return c_.a + properties_.impedance * massFlowA; }
  double massFlowIntoLineB(double pressureB) const { return (pressureB - c_.b) / properties_.impedance; }

  // Advances from `from` (the caller's clock: time() up to rounding) to from + h
  // (0 < h <= delay, std::invalid_argument otherwise, nothing changed) with the inputs at
  // `from` ramped over the step at `rates`; returns the masses that entered at each end over
  // the step (their sum is what storedMass() gained).
  StepMasses advance(double from, double h, const LineInputs& inputs, const LineInputs& rates);
  // d/dt of the characteristics at time() along the line's own trajectory (the present
  // inputs complete the history's last segment where the delay reaches it).
  LineCharacteristics characteristicRates(const LineInputs& inputs) const;

  // The state (time, characteristics, mass gained, history) as numbers, bitwise, and back
  // (std::invalid_argument for numbers that are no state of this line).
  std::vector<double> serialize() const;
  void restore(std::span<const double> state);

 private:
  WaveSample sampleNow(const LineInputs& inputs) const;

  LineParameters parameters_;
  LineProperties properties_;
  double filterTime_ = 0.0;  // s, tau (0: lossless)
  double time_ = 0.0;
  LineCharacteristics c_;
  double massGain_ = 0.0;  // kg
  WaveHistory history_;
};

}  // namespace gp::circuit
