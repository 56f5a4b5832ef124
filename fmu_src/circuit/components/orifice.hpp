// Orifice: a fixed sharp-edged orifice of diameter d, static (no states).
//   m = C_d A sqrt(2 rho dp) regularised below p_cr (fluid/flow_laws.hpp), A = pi d^2 / 4,
//   p_cr from the critical Reynolds number with the hydraulic diameter d.
#pragma once

#include "circuit/components/two_port_flow.hpp"
#include "circuit/runtime/circuit_component.hpp"

namespace gp::circuit {

class OrificeComponent final : public CircuitComponent {
 public:
  explicit OrificeComponent(const ParameterReader& parameters);
  std::size_t stateCount() const override { return 0; }
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
  void calculatedParameters(Out values) const override;

  const OpeningGeometry& opening() const { return opening_; }
  const fluid::FluidModel& fluid() const { return fluid_; }

 private:
  fluid::FluidModel fluid_;
  OpeningGeometry opening_;
};

ComponentType orificeType();

}  // namespace gp::circuit
