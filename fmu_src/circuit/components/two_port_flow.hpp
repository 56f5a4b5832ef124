// The flow through the opening of a two-port element (Orifice, CheckValve, ReliefValve):
// the project's orifice law (fluid/flow_laws.hpp: turbulent C_d A sqrt(2 rho dp), laminar
// below the transition pressure of the critical Reynolds number) with the properties of the
// fluid that flows, i.e. of the upstream side (inlet.p, inlet.T for flow inlet -> outlet,
// outlet.p, outlet.T for the reverse).
//
// Upstream properties switch sides at dp = 0. The flow is zero there either way, but its
// slope would jump with the two sides' densities, so the two laws are blended over the
// transition pressure: m = w m_in + (1 - w) m_out, w = smoothStep((dp + p_w) / (2 p_w)),
// p_w the mean of the two transition pressures; exactly the inlet's law for dp >= p_w and
// the outlet's for dp <= -p_w, continuously differentiable in between (both have the sign of dp).
#pragma once

#include "fluid/fluid_properties.hpp"

namespace gp::circuit {

// The inputs of a two-port element, in the order of twoPortInputs().
struct TwoPortInputs {
  double inletPressure, outletPressure, inletTemperature, outletTemperature;
};

struct OpeningGeometry {
  double area;                // m2, flow area
  double hydraulicDiameter;   // m, of the transition pressure
  double dischargeCoefficient;
  double criticalReynolds;
};

struct TwoPortFlow {
  double massFlow;    // kg/s, inlet -> outlet
  double volumeFlow;  // m3/s, at the upstream density
};

TwoPortFlow openingFlow(const fluid::FluidModel& fluid, const TwoPortInputs& u, const OpeningGeometry& g);

// The transition pressure of the opening with the fluid at (p, T) (flow_laws.hpp).
double transitionPressure(const fluid::FluidModel& fluid, double pressure, double temperature,
                          const OpeningGeometry& g);

}  // namespace gp::circuit
