// PressureSource: an ideal pressure node (a tank, a supply): p = p_set and T = T_set whatever
// flows in or out, the TLM characteristic c = p with Zc = 0 for a line's wave port, and the
// mass it has taken, m_net = integral of (sum inflow - sum outflow) dt since the start, for
// the circuit's mass balances. m_net is its one state, an input integral (exact over ramps).
#pragma once

#include "circuit/runtime/circuit_component.hpp"

namespace gp::circuit {

class PressureSourceComponent final : public CircuitComponent {
 public:
  explicit PressureSourceComponent(const ParameterReader&) {}
  std::size_t stateCount() const override { return 1; }
  std::size_t inputIntegralCount() const override { return 1; }
  void inputIntegralRates(Values u, Out rates) const override;
  void rates(double, Values, Values u, Out xdot) const override { inputIntegralRates(u, xdot); }
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
};

ComponentType pressureSourceType();

}  // namespace gp::circuit
