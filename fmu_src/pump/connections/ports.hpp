// The port connections: each port chamber joined to its line (a boundary at the pressure
// the circuit imposes) through the port's orifice (paper 002 Eq. 4, a circle of the port
// diameter). Fluid entering has the line's state at the port's entering temperature (inlet.T,
// outlet.T; backflow included); fluid leaving carries the chamber's enthalpy (Eq. 6). Also
// the port flows, their enthalpy flows and, for the outputs, the temperature of what leaves:
// the chamber's enthalpy at the line pressure (an isenthalpic throttle).
#pragma once

#include "fluid/fluid_properties.hpp"
#include "pump/connections/connection.hpp"
#include "pump/gaps/gap_flow.hpp"

namespace gp::pump::connections {

class Ports final : public Connection {
 public:
  Ports(const OrificeParameters& law, double inletDiameter, double outletDiameter, const fluid::FluidModel& fluid);
  // Keeps a reference to the network's fluid model: neither copied nor moved.
  Ports(const Ports&) = delete;
  Ports& operator=(const Ports&) = delete;
  void apply(const NetworkContext& c, fluid::FlowAccumulator& acc, ConnectionResults& r) const override;

  // A port at the end of a transmission line (PumpInputs: a line impedance Z_c > 0): the
  // line pressure p at which the port's flow m into the line satisfies the line's
  // characteristic p = c + Z_c m (Krus et al. 1990, the TLM element of Hopsan), with the
  // chamber at (chamberPressure, chamber) and the line's fluid at (p, lineTemperature).
  // g(p) = p - c - Z_c m(p) rises strictly (dg/dp = 1 + Z_c G, G the orifice's
  // conductance), and its root lies between c and the chamber pressure: Newton, kept
  // inside that bracket by bisection. Converged to 1e-9 of |c| + |p_chamber| + 1 bar (about
  // 20 mPa at 100 bar), from the same start every time, so the result is a function of its
  // arguments.
  double linePressure(bool inlet, double chamberPressure, const fluid::FluidState& chamber, double waveVariable,
                      double impedance, double lineTemperature) const;

 private:
  // Mass flow from the line at linePressure into the chamber, and its conductance.
  gaps::GapFlow portFlow(bool inlet, double linePressure, const fluid::FluidState& line, double chamberPressure,
                         const fluid::FluidState& chamber) const;
  double outflowTemperature(const NetworkContext& c, int chamber, double linePressure, double startTemperature) const;
  OrificeParameters law_;
  double inletArea_, outletArea_;
  double inletDiameter_, outletDiameter_;
  const fluid::FluidModel& fluid_;
};

}  // namespace gp::pump::connections
