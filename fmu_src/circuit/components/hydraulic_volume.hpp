// HydraulicVolume: a lumped, compliant control volume (a hose, a pipe, a chamber). States p
// (and T with model.thermal); the balances of fluid/volume_balance.hpp (paper 002 Eq. 1, 2)
// with the wall's compliance in the effective bulk modulus:
//   V(p) = V0 exp((p - p_ref) / K_wall), so that dV/dp = V / K_wall exactly,
//   1/K_eff = 1/K_fluid(p, T) + 1/K_wall         (Merritt sec. 2.6, "effective bulk modulus")
//   dp/dt = K_eff / (rho V) [sum m_in - sum m_out] + K_eff alpha_p dT/dt,
//   rho c_p V dT/dt = G (T_amb - T) + sum max(m_in, 0) (h(p, T_in) - h(p, T)) + V (1 - rho dh/dp) dp/dt,
// which is d(rho(p, T) V(p))/dt = net mass inflow exactly: the mass m = rho V is conserved to
// the integrator's tolerance. For a thin-walled hose or pipe of bore D, wall thickness s and
// Young's modulus E, K_wall = E s / D.
#pragma once

#include "circuit/runtime/circuit_component.hpp"
#include "fluid/fluid_properties.hpp"

namespace gp::circuit {

struct VolumeRates {
  double pressure;     // Pa/s
  double temperature;  // K/s (0 when isothermal)
};

class HydraulicVolumeComponent final : public CircuitComponent {
 public:
  explicit HydraulicVolumeComponent(const ParameterReader& parameters);
  std::size_t stateCount() const override { return thermal_ ? 2 : 1; }
  void initialState(Values u, Out x0) const override;
  void rates(double t, Values x, Values u, Out xdot) const override;
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
  void calculatedParameters(Out values) const override;
  solvers::IntegratorOptions integratorOptions() const override;

  // The compliant volume V(p) and the effective modulus of the fluid state s in it.
  double volume(double pressure) const;
  double effectiveBulkModulus(const fluid::FluidState& s) const;
  VolumeRates balance(double pressure, double temperature, Values u) const;
  const fluid::FluidModel& fluid() const { return fluid_; }
  bool thermal() const { return thermal_; }

 private:
  double temperatureOf(Values x) const { return thermal_ ? x[1] : startTemperature_; }

  fluid::FluidModel fluid_;
  bool thermal_;
  double referenceVolume_;  // V0, m3 at p_ref
  double wallBulkModulus_;
  double startPressure_;
  double startTemperature_;
  double conductance_;      // W/K to the ambient
  double ambientTemperature_;
};

ComponentType hydraulicVolumeType();

}  // namespace gp::circuit
