// The circuit "ideal flow source -> HydraulicVolume -> Orifice -> tank" computed without the
// FMUs and without the master: the same laws (gp_fluid's properties, fluid/flow_laws.hpp's
// orifice law with the two-port elements' upstream-property rule, the volume's wall law),
// assembled and integrated here, so that the co-simulation can be measured against it.
//
//   dm/dt = Q - m_orifice(p, p_tank),   m = rho(p, T) V(p),   V(p) = V0 exp((p - p_ref)/K_wall)
//
// isothermal (model.thermal = false) at T. Also the steady states (the turbulent closed form
// with rho at the upstream state, and the root of the regularised law) and the closed form of
// the constant-property ODE, dp/dt = a (Q - b sqrt(p - p_tank)).
#pragma once

#include <vector>

#include "fluid/fluid_properties.hpp"

namespace circuittest {

struct VolumeOrificeCircuit {
  double sourceMassFlow;       // Q, kg/s
  double referenceVolume;      // V0, m3 at p_ref
  double wallBulkModulus;      // K_wall, Pa
  double orificeDiameter;      // d, m (A = pi d^2/4, d_h = d)
  double dischargeCoefficient;
  double criticalReynolds;
  double tankPressure;         // p_tank, Pa (also the volume's initial pressure)
  double temperature;          // K, of the volume and the tank
};

class VolumeOrificeReference {
 public:
  explicit VolumeOrificeReference(const VolumeOrificeCircuit& circuit);

  const VolumeOrificeCircuit& circuit() const { return c_; }
  const gp::fluid::FluidModel& fluid() const { return fluid_; }
  double area() const { return area_; }

  // The laws of the components.
  double volume(double pressure) const;
  double mass(double pressure) const;  // rho(p, T) V(p)
  // d(rho V)/dp = rho V (1/K + 1/K_wall): the volume's hydraulic capacitance (kg/Pa).
  double capacitance(double pressure) const;
  double pressureOf(double mass, double guess) const;  // inverse of mass(p), Newton with bisection
  // The orifice's mass flow inlet -> outlet, the upstream side's properties, blended over
  // the transition pressures as in circuit/components/two_port_flow.cpp.
  double orificeFlow(double inletPressure) const;
  // The inlet's transition pressure p_cr at this inlet pressure.
  double transitionPressure(double inletPressure) const;

  // Steady states: the turbulent law p = p_tank + (Q/(C_d A))^2 / (2 rho(p)) (fixed point of
  // rho at the upstream state), and the root of orificeFlow(p) = Q (the regularised law).
  double turbulentSteadyPressure() const;
  double regularisedSteadyPressure() const;
  // Linearised time constant at the steady state: C / (dm_orifice/dp).
  double timeConstant() const;

  // RK4 in the mass from m(p_tank) at t = 0 with `substeps` steps per `interval`: the
  // pressure at t = k interval, k = 0 .. intervals.
  std::vector<double> transient(double interval, int intervals, int substeps) const;

 private:
  VolumeOrificeCircuit c_;
  gp::fluid::FluidModel fluid_;
  double area_;
};

// Closed form of dp/dt = a (Q - b u), u = sqrt(p - p_tank), from u = 0 at t = 0 (a, b constant):
//   t(u) = [-2 u / b - (2 Q / b^2) ln(1 - b u / Q)] / a,   u < Q / b.
double constantPropertyTime(double a, double b, double sourceMassFlow, double u);

}  // namespace circuittest
