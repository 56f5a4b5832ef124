// CheckValve: static. The flow area opens with the pressure difference dp = p_in - p_out
// from the leakage area alone at the cracking pressure to full open at the full-open one,
//   A = A_leak + A_max s,  s = smoothStep((dp - p_crack) / (p_open - p_crack)) in [0, 1],
// A_max = pi d^2 / 4, through the orifice law (two_port_flow.hpp); the laminar transition
// uses the hydraulic diameter of the full opening, d, at every opening (a constant: the
// leakage and the partly open valve are not developed gap flows). Without poppet dynamics:
// for a valve whose opening is fast against the circuit (the usual case for check valves).
#pragma once

#include "circuit/components/two_port_flow.hpp"
#include "circuit/runtime/circuit_component.hpp"

namespace gp::circuit {

class CheckValveComponent final : public CircuitComponent {
 public:
  explicit CheckValveComponent(const ParameterReader& parameters);
  std::size_t stateCount() const override { return 0; }
  void outputs(double t, Values x, Values q, Values u, Out y) const override;

  // The opening s in [0, 1] at the pressure difference dp.
  double opening(double pressureDifference) const;
  double maximumArea() const { return maximumArea_; }
  double leakageArea() const { return leakageArea_; }
  const fluid::FluidModel& fluid() const { return fluid_; }

 private:
  fluid::FluidModel fluid_;
  double maximumArea_, leakageArea_, crackingPressure_, fullOpenPressure_;
  OpeningGeometry opening_;  // area set per evaluation
};

ComponentType checkValveType();

}  // namespace gp::circuit
