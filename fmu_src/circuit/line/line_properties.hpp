// The constants of a lossless hydraulic transmission line (Krus, Jansson, Palmberg,
// "Distributed simulation of hydromechanical systems", 3rd Bath Int. Fluid Power Workshop,
// 1990; the Hopsan TLM line): wave speed, characteristic impedance and delay, frozen at a
// reference state of the fluid.
//
// The fluid's modulus K_f and density rho come from gp_fluid (the pump's fluid model:
// liquid plus entrained air) at the reference pressure and temperature; the wall's
// compliance adds in series (Merritt, Hydraulic Control Systems, 1967, the effective bulk
// modulus of a liquid in a flexible container), 1/K_eff = 1/K_f + 1/K_wall, with
// K_wall = E s / D for a thin-walled tube. Then (Korteweg's wave speed)
//   a = sqrt(K_eff / rho),   Zc = a / A  (Pa.s/kg, the MASS flow impedance),   T = L / a.
// Zc is the volume flow impedance rho a / A divided by rho: p = c + Zc m with m in kg/s.
// K_f is the fluid library's isothermal tangent modulus; the waves are closer to
// isentropic (K_s = K_T c_p / c_v, ~15 % higher for mineral oils, ~7 % faster waves):
// raise fluid.bulkModulus40C to represent it.
#pragma once

#include "fluid/fluid_properties.hpp"

namespace gp::circuit {

struct LineParameters {
  double length = 2.0;      // m, L
  double diameter = 0.02;   // m, bore
  // Pa, K_wall: a steel tube (E = 210 GPa) with a 2 mm wall on a 20 mm bore, E s / D.
  // A hydraulic hose is far softer (0.5-2 GPa, pressure dependent): set it so.
  double wallBulkModulus = 2.1e10;
  double referencePressure = 100e5;     // Pa, where a, Zc, rho are evaluated
  double referenceTemperature = 323.15;  // K
  double initialPressure = 101325.0;     // Pa, uniform at the start (atmospheric)
  double initialMassFlow = 0.0;          // kg/s, uniform at the start, from a to b
  // Krus' low-pass factor alpha in [0, 1) on the arriving characteristics (0: lossless),
  // per a step of one delay; see TransmissionLine.
  double damping = 0.0;
  fluid::FluidParameters fluid;
};

struct LineProperties {
  double area = 0.0;                 // m2, A
  double density = 0.0;              // kg/m3, rho at the reference state
  double fluidBulkModulus = 0.0;     // Pa, K_f
  double effectiveBulkModulus = 0.0;  // Pa, K_eff
  double waveSpeed = 0.0;            // m/s, a
  double impedance = 0.0;            // Pa.s/kg, Zc
  double delay = 0.0;                // s, T
  // kg, the mass in the line at rest at the initial pressure, linearised about the
  // reference state as the line itself: A L (rho + (p_0 - p_ref) / a^2).
  double initialMass = 0.0;
};

// Throws std::invalid_argument naming the parameter (length, diameter, wall.bulkModulus,
// damping, fluid) for values that give no line.
LineProperties lineProperties(const LineParameters& parameters);

}  // namespace gp::circuit
