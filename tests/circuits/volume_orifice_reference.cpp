#include "volume_orifice_reference.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fluid/flow_laws.hpp"
#include "solvers/smooth_functions.hpp"

namespace circuittest {

using gp::fluid::FluidState;

VolumeOrificeReference::VolumeOrificeReference(const VolumeOrificeCircuit& circuit)
    : c_(circuit),
      fluid_(gp::fluid::FluidParameters{}),  // the FMUs' defaults are FluidParameters' own
      area_(std::numbers::pi * circuit.orificeDiameter * circuit.orificeDiameter / 4.0) {}

double VolumeOrificeReference::volume(double p) const {
  return c_.referenceVolume * std::exp((p - fluid_.parameters().referencePressure) / c_.wallBulkModulus);
}

double VolumeOrificeReference::mass(double p) const { return fluid_.at(p, c_.temperature).density * volume(p); }

double VolumeOrificeReference::capacitance(double p) const {
  const FluidState s = fluid_.at(p, c_.temperature);
  return s.density * volume(p) * (1.0 / s.bulkModulus + 1.0 / c_.wallBulkModulus);
}

// mass(p) rises with p: Newton on mass(p) - m, bisecting whenever a step leaves the bracket
// of the pressures seen on either side of the root.
double VolumeOrificeReference::pressureOf(double m, double guess) const {
  double lo = 0.0, hi = std::numeric_limits<double>::infinity(), p = guess;
  for (int i = 0; i < 200; ++i) {
    const double g = mass(p) - m;
    if (g == 0.0) return p;
    (g < 0.0 ? lo : hi) = p;
    double next = p - g / capacitance(p);
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * p;
    if (std::abs(next - p) <= 1e-13 * p) return next;
    p = next;
  }
  throw std::runtime_error("reference: no pressure for the mass");
}

double VolumeOrificeReference::transitionPressure(double pa) const {
  const FluidState s = fluid_.at(pa, c_.temperature);
  return gp::fluid::orificeTransitionPressure(c_.orificeDiameter, c_.dischargeCoefficient, s.density,
                                              s.kinematicViscosity, c_.criticalReynolds);
}

double VolumeOrificeReference::orificeFlow(double pa) const {
  const double pb = c_.tankPressure;
  const FluidState in = fluid_.at(pa, c_.temperature), out = fluid_.at(pb, c_.temperature);
  const double d = c_.orificeDiameter, cd = c_.dischargeCoefficient, re = c_.criticalReynolds;
  const double pcrIn = gp::fluid::orificeTransitionPressure(d, cd, in.density, in.kinematicViscosity, re);
  const double pcrOut = gp::fluid::orificeTransitionPressure(d, cd, out.density, out.kinematicViscosity, re);
  const double mIn = gp::fluid::orificeMassFlow(cd, area_, in.density, pa, pb, pcrIn);
  const double mOut = gp::fluid::orificeMassFlow(cd, area_, out.density, pa, pb, pcrOut);
  // Upstream properties, the two sides blended over |dp| < p_w (two_port_flow.hpp).
  const double pw = 0.5 * (pcrIn + pcrOut);
  const double w = gp::solvers::smoothStep((pa - pb + pw) / (2.0 * pw));
  return w * mIn + (1.0 - w) * mOut;
}

double VolumeOrificeReference::turbulentSteadyPressure() const {
  const double q = c_.sourceMassFlow / (c_.dischargeCoefficient * area_);
  double p = c_.tankPressure + q * q / (2.0 * fluid_.at(c_.tankPressure, c_.temperature).density);
  // The contraction factor is dp/K ~ 1e-2: converged to rounding in a dozen iterations.
  for (int i = 0; i < 100; ++i) {
    const double next = c_.tankPressure + q * q / (2.0 * fluid_.at(p, c_.temperature).density);
    if (next == p) return p;
    p = next;
  }
  return p;
}

double VolumeOrificeReference::regularisedSteadyPressure() const {
  // orificeFlow rises with p; the regularised law passes less than the turbulent one, so
  // the root lies above the turbulent steady pressure and below twice its rise.
  const double turbulent = turbulentSteadyPressure();
  double lo = turbulent - 1e-3 * (turbulent - c_.tankPressure);
  double hi = c_.tankPressure + 2.0 * (turbulent - c_.tankPressure);
  if (!(orificeFlow(lo) < c_.sourceMassFlow && orificeFlow(hi) > c_.sourceMassFlow))
    throw std::runtime_error("reference: the regularised steady state is not bracketed");
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) return mid;
    (orificeFlow(mid) < c_.sourceMassFlow ? lo : hi) = mid;
  }
}

double VolumeOrificeReference::timeConstant() const {
  const double p = regularisedSteadyPressure(), dp = 1e-4 * (p - c_.tankPressure);
  const double conductance = (orificeFlow(p + dp) - orificeFlow(p - dp)) / (2.0 * dp);
  return capacitance(p) / conductance;
}

std::vector<double> VolumeOrificeReference::transient(double interval, int intervals, int substeps) const {
  const double dt = interval / substeps, q = c_.sourceMassFlow;
  double p = c_.tankPressure, m = mass(p);
  // The rate of the mass at mass x; p carries the last pressure as the next Newton guess.
  const auto rate = [&](double x) {
    p = pressureOf(x, p);
    return q - orificeFlow(p);
  };
  std::vector<double> pressures{p};
  for (int k = 0; k < intervals; ++k) {
    for (int j = 0; j < substeps; ++j) {
      const double k1 = rate(m);
      const double k2 = rate(m + 0.5 * dt * k1);
      const double k3 = rate(m + 0.5 * dt * k2);
      const double k4 = rate(m + dt * k3);
      m += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    p = pressureOf(m, p);
    pressures.push_back(p);
  }
  return pressures;
}

double constantPropertyTime(double a, double b, double q, double u) {
  return (-2.0 * u / b - 2.0 * q / (b * b) * std::log1p(-b * u / q)) / a;
}

}  // namespace circuittest
