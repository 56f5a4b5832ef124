// PressureSource: an ideal pressure node (a tank, a supply): p = p_set and T = T_set whatever
// flows in or out, the TLM characteristic c = p with Zc = 0 for a line's wave port, and the
// mass it has taken, m_net = integral of (sum inflow - sum outflow) dt since the start, for
// the circuit's mass balances. Static: m_net is a quadrature of the ramped inputs.
#pragma once

#include "circuit/runtime/circuit_component.hpp"

namespace gp::circuit {

class PressureSourceComponent final : public CircuitComponent {
 public:
  explicit PressureSourceComponent(const ParameterReader&) {}
  std::size_t stateCount() const override { return 0; }
  std::size_t quadratureCount() const override { return 1; }
  void quadratureRates(double t, Values x, Values u, Out qdot) const override;
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
};

ComponentType pressureSourceType();

}  // namespace gp::circuit
