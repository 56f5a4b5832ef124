#include "circuit/line/transmission_line.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gp::circuit {
namespace {

constexpr std::size_t kFixedStateSize = 4;  // time, c_a, c_b, mass gained

// Over a piece of length d on which the forcing f goes linearly from f0 to f1, the
// low-pass tau dc/dt = f - c from c0 (exact): c(d) = f1 - g tau + (c0 - f0 + g tau)
// e^(-d/tau), g = (f1 - f0)/d, and its integral (f0 + f1) d / 2 - tau (c(d) - c0).
struct Filtered {
  double value = 0.0;
  double integral = 0.0;
};

Filtered lowPass(double c0, double f0, double f1, double d, double tau) {
  const double mean = 0.5 * (f0 + f1) * d;
  if (tau == 0.0) return {f1, mean};
  const double g = (f1 - f0) / d;
  const double c = f1 - g * tau + (c0 - f0 + g * tau) * std::exp(-d / tau);
  return {c, mean - tau * (c - c0)};
}

std::string text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

}  // namespace

TransmissionLine::TransmissionLine(const LineParameters& parameters, double startTime)
    : parameters_(parameters), properties_(lineProperties(parameters)), time_(startTime) {
  // Steady flow q from a to b at uniform pressure p: m_a = q, m_b = -q, and
  // c_a = p - Zc q, c_b = p + Zc q solve the characteristics (p_a = p_b = p); the waves
  // sent in are w_a = 2 p - c_a = p + Zc q, w_b = p - Zc q.
  const double p = parameters.initialPressure;
  const double zq = properties_.impedance * parameters.initialMassFlow;
  c_ = {p - zq, p + zq};
  history_ = WaveHistory(startTime, p + zq, p - zq);
  filterTime_ = parameters.damping == 0.0 ? 0.0 : -properties_.delay / std::log(parameters.damping);
}

WaveSample TransmissionLine::sampleNow(const LineInputs& u) const {
  // w = c + 2 Zc m = 2 p - c at each end: p_a = c_a + Zc m_a, and at b the node pressure.
  return {time_, 2.0 * pressureA(u.massFlowA) - c_.a, 2.0 * u.pressureB - c_.b};
}

StepMasses TransmissionLine::advance(double from, double h, const LineInputs& u, const LineInputs& rates) {
  const double T = properties_.delay;
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::invalid_argument("communication step " + text(h) + " s must be positive");
  // A master computing t0 + n h may step a few ulps beyond the delay.
  if (h > T * (1.0 + 1e-12))
    throw std::invalid_argument("communication step " + text(h) + " s exceeds the line's delay " + text(T) +
                                " s (length / waveSpeed): the wave arriving at the step's end would have left the "
                                "other end during the step, from inputs not yet known; use steps <= delay");
  if (!std::isfinite(from) || std::abs(from - time_) > 1e-9 * (std::abs(time_) + T))
    throw std::invalid_argument("step from t = " + text(from) + " s, but the line is at t = " + text(time_) + " s");
  time_ = from;
  // This step's query starts at from - T: what lies before it is needed no more (pruned
  // here, with the caller's clock, rather than at the end of the last step, whose end may
  // differ from `from` by rounding).
  history_.forgetBefore(time_ - T);
  history_.append(sampleNow(u));
  const double end = time_ + h;
  // The characteristics over the step are the history over [t - T, t + h - T] (to <= t up
  // to rounding, where the history holds its last sample), low-pass filtered.
  LineCharacteristics next = c_;
  double integralB = 0.0;  // Pa.s, of c_b over the step
  for (const WavePiece& piece : history_.pieces(time_ - T, end - T)) {
    const double d = piece.end - piece.begin;
    if (!(d > 0.0)) continue;
    next.a = lowPass(next.a, piece.first.fromB, piece.last.fromB, d, filterTime_).value;
    const Filtered b = lowPass(next.b, piece.first.fromA, piece.last.fromA, d, filterTime_);
    next.b = b.value;
    integralB += b.integral;
  }
  // Flows over the step: m_a ramps; m_b = (p_b - c_b) / Zc with p_b ramping.
  const double Zc = properties_.impedance;
  const double inflowA = h * (u.massFlowA + 0.5 * h * rates.massFlowA);
  const double inflowB = (h * (u.pressureB + 0.5 * h * rates.pressureB) - integralB) / Zc;
  massGain_ += inflowA + inflowB;
  c_ = next;
  time_ = end;
  return {inflowA, inflowB};
}

LineCharacteristics TransmissionLine::characteristicRates(const LineInputs& u) const {
  const double T = properties_.delay;
  const WaveSample tentative = sampleNow(u);
  const double query = time_ - T;
  if (filterTime_ == 0.0) {
    const WaveSample s = history_.slopeAfter(query, &tentative);
    return {s.fromB, s.fromA};
  }
  const WaveSample w = history_.at(query, &tentative);
  return {(w.fromB - c_.a) / filterTime_, (w.fromA - c_.b) / filterTime_};
}

std::vector<double> TransmissionLine::serialize() const {
  std::vector<double> v{time_, c_.a, c_.b, massGain_};
  const std::vector<double> h = history_.serialize();
  v.insert(v.end(), h.begin(), h.end());
  return v;
}

void TransmissionLine::restore(std::span<const double> state) {
  if (state.size() < kFixedStateSize)
    throw std::invalid_argument("line state: " + std::to_string(state.size()) + " numbers, expected at least " +
                                std::to_string(kFixedStateSize));
  for (std::size_t i = 0; i < kFixedStateSize; ++i)
    if (!std::isfinite(state[i])) throw std::invalid_argument("line state: a number is not finite");
  WaveHistory history = WaveHistory::deserialize(state.subspan(kFixedStateSize));
  time_ = state[0];
  c_ = {state[1], state[2]};
  massGain_ = state[3];
  history_ = std::move(history);
}

}  // namespace gp::circuit
