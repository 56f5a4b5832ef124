#include "circuit/components/hydraulic_volume.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "circuit/runtime/circuit_variables.hpp"
#include "fluid/volume_balance.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit {
namespace {
// Input layout of nodePortInputs().
constexpr std::size_t kInflow = 0, kInflowT = kNodePorts, kOutflow = 2 * kNodePorts;
}  // namespace

HydraulicVolumeComponent::HydraulicVolumeComponent(const ParameterReader& p)
    : fluid_(fluidModel(p)),
      thermal_(p.boolean("model.thermal")),
      referenceVolume_(p.real("V0")),
      wallBulkModulus_(p.real("wall.bulkModulus")),
      startPressure_(p.real("p_start")),
      startTemperature_(p.real("T_start")),
      conductance_(p.real("heatTransfer.conductance")),
      ambientTemperature_(p.real("ambient.T")) {}

double HydraulicVolumeComponent::volume(double pressure) const {
  return referenceVolume_ * std::exp((pressure - fluid_.parameters().referencePressure) / wallBulkModulus_);
}

double HydraulicVolumeComponent::effectiveBulkModulus(const fluid::FluidState& s) const {
  return 1.0 / (1.0 / s.bulkModulus + 1.0 / wallBulkModulus_);
}

VolumeRates HydraulicVolumeComponent::balance(double p, double T, Values u) const {
  const fluid::FluidState s = fluid_.at(p, T);
  double net = 0.0;
  for (int i = 0; i < kNodePorts; ++i) net += u[kInflow + i] - u[kOutflow + i];
  const double V = volume(p);
  // The wall's compliance enters Eq. (1) as the fluid's: d(rho V)/dt = rho V (dp/dt / K_eff
  // - alpha_p dT/dt), so the coupled balances are those of a fluid of modulus K_eff in a
  // rigid volume V (dV/dt folded into K_eff).
  fluid::FluidState effective = s;
  effective.bulkModulus = effectiveBulkModulus(s);
  const double isothermalRate = fluid::pressureRate(effective, V, 0.0, net);
  if (!thermal_) return {isothermalRate, 0.0};
  // Heat: from the ambient, and the enthalpy inflow above the volume's own (what leaves, and
  // a reversed inflow, leaves at the volume's state and carries no net enthalpy).
  double heat = conductance_ * (ambientTemperature_ - T);
  for (int i = 0; i < kNodePorts; ++i) {
    const double m = u[kInflow + i];
    if (m > 0.0) heat += m * (fluid_.at(p, u[kInflowT + i]).specificEnthalpy - s.specificEnthalpy);
  }
  const double heatRate = heat / (s.density * s.specificHeat * V);
  const fluid::ThermalCoupling c = fluid::thermalCoupling(effective);
  const double dp = c.coupling * (isothermalRate + c.pressureFromHeat * heatRate);
  return {dp, heatRate + c.temperatureFromPressure * dp};
}

void HydraulicVolumeComponent::initialState(Values, Out x0) const {
  x0[0] = startPressure_;
  if (thermal_) x0[1] = startTemperature_;
}

void HydraulicVolumeComponent::rates(double, Values x, Values u, Out xdot) const {
  const VolumeRates r = balance(x[0], temperatureOf(x), u);
  xdot[0] = r.pressure;
  if (thermal_) xdot[1] = r.temperature;
}

void HydraulicVolumeComponent::outputs(double, Values x, Values, Values, Out y) const {
  const double p = x[0], T = temperatureOf(x);
  const double V = volume(p);
  y[0] = p;
  y[1] = T;
  y[2] = fluid_.at(p, T).density * V;
  y[3] = V;
}

void HydraulicVolumeComponent::calculatedParameters(Out values) const {
  values[0] = effectiveBulkModulus(fluid_.at(startPressure_, startTemperature_));
}

solvers::IntegratorOptions HydraulicVolumeComponent::integratorOptions() const {
  solvers::IntegratorOptions o;
  // Tight: the volume is cheap, and its mass balance is what the circuit's balances rest on.
  o.relativeTolerance = 1e-9;
  o.absoluteTolerances = {1e-3};  // Pa
  if (thermal_) o.absoluteTolerances.push_back(1e-9);  // K
  return o;
}

ComponentType hydraulicVolumeType() {
  using models::calculatedParameter;
  using models::realOutput;
  using models::realParameter;
  ComponentType type;
  md::ModelInfo& info = type.info;
  info = componentInfo("HydraulicVolume",
                       "Lumped compliant hydraulic volume (hose, pipe, chamber): pressure and temperature states "
                       "from the mass and energy balances with the pump's fluid; wall compliance through the "
                       "effective bulk modulus 1/K_eff = 1/K_fluid + 1/K_wall.");
  auto& vars = info.variables;
  for (const md::Variable& v : nodePortInputs()) vars.push_back(v);
  vars.push_back(realOutput("p", "Pa", "bar", {}, "Absolute pressure in the volume"));
  vars.push_back(realOutput("T", "K", "degC", {}, "Temperature in the volume (T_start when isothermal)"));
  vars.push_back(realOutput("m", "kg", "", {}, "Fluid mass in the volume, rho(p, T) V(p)"));
  vars.push_back(realOutput("V", "m3", "cm3", {}, "Volume at the current pressure, V0 exp((p - p_ref)/K_wall)"));
  vars.push_back(realParameter("V0", 1e-4, "m3", "cm3", {1e-9, 10.0},
                               "Volume at atmospheric pressure (101325 Pa, the fluid's reference)"));
  vars.push_back(realParameter("wall.bulkModulus", 2.1e10, "Pa", "bar", {1e6, 1e14},
                               "Wall compliance as a bulk modulus V / (dV/dp); thin-walled pipe or hose: E s / D "
                               "(default: steel, E = 210 GPa, s/D = 0.1)"));
  vars.push_back(realParameter("p_start", kAtmosphere, "Pa", "bar", {0.0, 1e9}, "Initial pressure"));
  vars.push_back(realParameter("T_start", kDefaultTemperature, "K", "degC", {200.0, 600.0},
                               "Initial temperature (the temperature throughout when model.thermal = false)"));
  vars.push_back(booleanParameter("model.thermal", true,
                                  "true: a temperature state from the energy balance; false: isothermal at T_start"));
  vars.push_back(realParameter("heatTransfer.conductance", 0.0, "W/K", "", {0.0, 1e6},
                               "Thermal conductance from the fluid to the ambient (0 = adiabatic)"));
  vars.push_back(realParameter("ambient.T", 293.15, "K", "degC", {200.0, 600.0}, "Ambient temperature"));
  appendFluidParameters(vars);
  vars.push_back(calculatedParameter("effectiveBulkModulus", "Pa", "bar",
                                     "K_eff of fluid and wall at p_start, T_start"));
  info.assignValueReferences();
  type.inputs = nodePortInputNames();
  type.outputs = {"p", "T", "m", "V"};
  type.calculatedParameters = {"effectiveBulkModulus"};
  type.build = [](const ParameterReader& p) { return std::make_unique<HydraulicVolumeComponent>(p); };
  return type;
}

}  // namespace gp::circuit
