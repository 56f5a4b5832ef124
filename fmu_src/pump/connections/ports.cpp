#include "pump/connections/ports.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pump/connections/orifice.hpp"

namespace gp::pump::connections {

Ports::Ports(const OrificeParameters& law, double inletDiameter, double outletDiameter, const fluid::FluidModel& fluid)
    : law_(law),
      inletArea_(0.25 * std::numbers::pi * inletDiameter * inletDiameter),
      outletArea_(0.25 * std::numbers::pi * outletDiameter * outletDiameter),
      inletDiameter_(inletDiameter),
      outletDiameter_(outletDiameter),
      fluid_(fluid) {}

gaps::GapFlow Ports::portFlow(bool inlet, double linePressure, const fluid::FluidState& line,
                              double chamberPressure, const fluid::FluidState& chamber) const {
  const OrificeOpening opening = inlet ? OrificeOpening{inletArea_, inletDiameter_}
                                       : OrificeOpening{outletArea_, outletDiameter_};
  const OrificeFluid f{linePressure, chamberPressure, 0.5 * (line.density + chamber.density),
                       0.5 * (line.kinematicViscosity + chamber.kinematicViscosity)};
  return orificeFlow(opening, f, law_, true);
}

double Ports::linePressure(bool inlet, double chamberPressure, const fluid::FluidState& chamber, double c,
                           double impedance, double lineTemperature) const {
  // m into the line is minus the flow into the pump at either port.
  const auto residual = [&](double p, double& slope) {
    const gaps::GapFlow g = portFlow(inlet, p, fluid_.at(p, lineTemperature), chamberPressure, chamber);
    slope = 1.0 + impedance * g.conductance;
    return p - c + impedance * g.massFlow;
  };
  double lo = std::min(c, chamberPressure), hi = std::max(c, chamberPressure);
  if (hi - lo <= 0.0) return c;
  // The start: the line as a resistor in series with the port's conductance at the
  // mean pressure difference, the weighted mean of c and the chamber pressure.
  double slope = 0.0;
  residual(0.5 * (lo + hi), slope);
  const double zg = slope - 1.0;
  double p = (c + zg * chamberPressure) / (1.0 + zg);
  const double tolerance = 1e-9 * (std::abs(c) + std::abs(chamberPressure) + 1e5);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double g = residual(p, slope);
    if (g > 0.0) hi = p;
    else lo = p;
    double next = p - g / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
    const double step = std::abs(next - p);
    p = next;
    if (step <= tolerance || hi - lo <= tolerance) break;
  }
  return p;
}

void Ports::apply(const NetworkContext& c, fluid::FlowAccumulator& acc, ConnectionResults& r) const {
  const NetworkLayout& L = c.layout;
  NetworkFlows& out = r.flows;
  // Port connection between line l and chamber ch, m positive into the pump.
  auto port = [&](int chamber, const OrificeOpening& opening, double linePressure, const fluid::FluidState& line,
                  bool inlet) {
    const std::size_t k = c.volume(chamber);
    const fluid::FluidState& ch = c.states[k];
    const OrificeFluid f{linePressure, c.pressures[k], 0.5 * (line.density + ch.density),
                         0.5 * (line.kinematicViscosity + ch.kinematicViscosity)};
    gaps::GapFlow g = orificeFlow(opening, f, law_, c.conductances);
    // At the end of a transmission line the line pressure gives way to the flow
    // (p = c + Z_c m): the chamber sees the port and the line in series,
    // dm/dp_chamber = G / (1 + Z_c G).
    const double impedance = inlet ? c.inputs.inletImpedance : c.inputs.outletImpedance;
    if (impedance != 0.0) g.conductance /= 1.0 + impedance * g.conductance;
    const double mIn = g.massFlow;
    const double hUp = mIn >= 0.0 ? line.specificEnthalpy : ch.specificEnthalpy;
    if (inlet) {
      out.inletMassFlow = mIn;
      out.inletVolumeFlow = mIn / line.density;
      out.inletEnthalpyFlow = mIn * hUp;
    } else {
      out.outletMassFlow = -mIn;
      out.outletVolumeFlow = -mIn / ch.density;
      out.outletEnthalpyFlow = -mIn * hUp;
    }
    if (c.balances) acc.boundaryFlow(k, line, mIn, g.conductance);
  };
  port(L.inletChamber(), {inletArea_, inletDiameter_}, c.inputs.inletPressure, c.lineStates[0], true);
  port(L.outletChamber(), {outletArea_, outletDiameter_}, c.inputs.outletPressure, c.lineStates[1], false);
  if (!c.withOutputs) return;
  out.inletOutflowTemperature = outflowTemperature(c, L.inletChamber(), c.inputs.inletPressure, c.inputs.inletTemperature);
  out.outletOutflowTemperature =
      outflowTemperature(c, L.outletChamber(), c.inputs.outletPressure, c.inputs.inletTemperature);
}

double Ports::outflowTemperature(const NetworkContext& c, int chamber, double linePressure, double inletT) const {
  if (!c.layout.thermal) return inletT;
  const fluid::FluidState& ch = c.states[c.volume(chamber)];
  double t = c.temperatures[c.volume(chamber)];
  for (int it = 0; it < 3; ++it) {  // Newton on h(p_line, T) = h_chamber; dh/dT = c_p
    const fluid::FluidState s = fluid_.at(linePressure, t);
    t += (ch.specificEnthalpy - s.specificEnthalpy) / s.specificHeat;
  }
  return t;
}

}  // namespace gp::pump::connections
