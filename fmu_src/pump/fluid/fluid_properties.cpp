#include "pump/fluid/fluid_properties.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>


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

const FluidModel::AtTemperature& FluidModel::atTemperature(double temperature) const {
  if (temperature == cache_.temperature) return cache_;
  const FluidParameters& f = parameters_;
  cache_.temperature = temperature;
  cache_.liquidDensity0 = f.density15C * std::exp(-f.thermalExpansion * (temperature - kT15));
  cache_.bulkModulus0 = f.bulkModulus40C * std::exp(-f.bulkModulusTemperatureCoefficient * (temperature - kT40));
  const double nuCentiStokes = std::pow(10.0, std::pow(10.0, waltherA_ - waltherB_ * std::log10(temperature))) - 0.7;
  cache_.viscosity0 = nuCentiStokes * 1e-6 * cache_.liquidDensity0;
  return cache_;
}

double FluidModel::mappedPressure(double pressure, double& slope) const {
  // Below the floor the state pressure is mapped onto (0, floor) by p_s = floor exp((p - floor)
  // / floor): continuously differentiable, strictly increasing, never zero. The density is
  // rho(p_s) and the modulus is K(p_s) / (dp_s/dp), so K = rho / (d rho/dp) holds for the
  // state pressure itself and a cavitating volume still conserves its mass exactly.
  const double floor = parameters_.minimumPressure;
  slope = 1.0;
  if (pressure >= floor) return pressure;
  // Bounded below so that absurd Newton iterates (p << 0) still give finite numbers.
  slope = std::max(std::exp((pressure - floor) / floor), 1e-12);
  return floor * slope;
}

double FluidModel::viscosity(double pressure, double temperature) const {
  double slope = 1.0;
  const double p = mappedPressure(pressure, slope);
  return atTemperature(temperature).viscosity0 *
         std::exp(parameters_.viscosityPressureCoefficient * (p - parameters_.referencePressure));
}

FluidState FluidModel::at(double pressure, double temperature) const {
  const FluidParameters& f = parameters_;
  double slope = 1.0;  // dp_s/dp
  const double p = mappedPressure(pressure, slope);
  const double dpRef = p - f.referencePressure;

  // Liquid (Murnaghan): K_l = K0 + K' dp, rho_l = rho0 (K_l/K0)^(1/K').
  const AtTemperature& base = atTemperature(temperature);
  const double rho0 = base.liquidDensity0;
  const double k0 = base.bulkModulus0;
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
  s.bulkModulus = v / minusDvDp / slope;  // K = -v dp/dv = rho / (d rho/dp)
  s.dynamicViscosity = base.viscosity0 * std::exp(f.viscosityPressureCoefficient * dpRef);
  s.kinematicViscosity = s.dynamicViscosity / rhoL;  // of the liquid, as the Walther points
  return s;
}

}  // namespace gp::pump
