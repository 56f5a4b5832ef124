#include "pump/fluid/fluid_properties.hpp"

#include <cmath>
#include <stdexcept>

#include "solvers/smooth_functions.hpp"

namespace gp::pump {
namespace {
constexpr double kT40 = 313.15;
constexpr double kT100 = 373.15;
constexpr double kT15 = 288.15;
double doubleLog(double nuCentiStokes) { return std::log10(std::log10(nuCentiStokes + 0.7)); }
}  // namespace

FluidModel::FluidModel(const FluidParameters& parameters) : parameters_(parameters) {
  const double y40 = doubleLog(parameters.viscosity40C * 1e6);
  const double y100 = doubleLog(parameters.viscosity100C * 1e6);
  waltherB_ = (y40 - y100) / (std::log10(kT100) - std::log10(kT40));
  waltherA_ = y40 + waltherB_ * std::log10(kT40);
  if (!(waltherB_ > 0)) throw std::invalid_argument("fluid viscosity must fall with temperature");
}

FluidState FluidModel::at(double pressure, double temperature) const {
  const FluidParameters& f = parameters_;
  // Evaluate at a pressure no lower than the floor; smooth so the Jacobian stays continuous.
  const double p = solvers::smoothMax(pressure, f.minimumPressure, 0.5 * f.minimumPressure);
  const double dpRef = p - f.referencePressure;

  // Liquid (Murnaghan): K_l = K0 + K' dp, rho_l = rho0 (K_l/K0)^(1/K').
  const double rho0 = f.density15C * std::exp(-f.thermalExpansion * (temperature - kT15));
  const double k0 = f.bulkModulus40C * std::exp(-f.bulkModulusTemperatureCoefficient * (temperature - kT40));
  const double kl = std::max(k0 + f.bulkModulusPressureSlope * dpRef, 0.05 * k0);
  const double rhoL = rho0 * std::pow(kl / k0, 1.0 / f.bulkModulusPressureSlope);

  // Mixture per unit mass: specific volume v = 1/rho_l + (a / rho0) (p_ref/p)^(1/n).
  const double n = f.airPolytropicExponent;
  const double airVolume = (f.airFraction / rho0) * std::pow(f.referencePressure / p, 1.0 / n);
  const double v = 1.0 / rhoL + airVolume;
  // -dv/dp = 1/(rho_l K_l) + airVolume / (n p)
  const double minusDvDp = 1.0 / (rhoL * kl) + airVolume / (n * p);

  FluidState s{};
  s.density = 1.0 / v;
  s.bulkModulus = v / minusDvDp;  // K = -v dp/dv = rho / (d rho/dp)
  const double nuCentiStokes = std::pow(10.0, std::pow(10.0, waltherA_ - waltherB_ * std::log10(temperature))) - 0.7;
  const double nu0 = nuCentiStokes * 1e-6;
  const double mu0 = nu0 * rho0;
  s.dynamicViscosity = mu0 * std::exp(f.viscosityPressureCoefficient * dpRef);
  s.kinematicViscosity = s.dynamicViscosity / rhoL;  // of the liquid, as the Walther points
  return s;
}

}  // namespace gp::pump
