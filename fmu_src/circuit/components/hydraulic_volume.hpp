// HydraulicVolume: a lumped, compliant control volume (a hose, a pipe, a chamber). States:
// (T with model.thermal and) the fluid mass m; the pressure is the one at which the fluid of
// that mass and temperature fills the compliant volume, rho(p, T) V(p) = m (solved by a
// safeguarded Newton iteration). The balances of fluid/volume_balance.hpp (paper 002 Eq. 1, 2)
// with the wall's compliance in the effective bulk modulus:
//   V(p) = V0 exp((p - p_ref) / K_wall), so that dV/dp = V / K_wall exactly,
//   1/K_eff = 1/K_fluid(p, T) + 1/K_wall         (Merritt sec. 2.6, "effective bulk modulus")
//   dp/dt = K_eff / (rho V) [sum m_in - sum m_out] + K_eff alpha_p dT/dt,
//   rho c_p V dT/dt = G (T_amb - T) + sum max(m_in, 0) (h(p, T_in) - h(p, T)) + V (1 - rho dh/dp) dp/dt,
// where m = m_0 + integral of (sum m_in - sum m_out) is an input integral of the runtime
// (circuit_component.hpp), exact over ramped inputs: the mass is conserved to rounding, and
// p follows from it. (With p as the state, as in the pump, CVODES at rtol 1e-9 kept the mass
// to 4e-9 of itself over 100 ramped steps, its global error.) Isothermal, the volume needs
// no integrator at all. For a thin-walled hose or pipe of bore D, wall thickness s and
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
  std::size_t stateCount() const override { return thermal_ ? 2 : 1; }  // [T (K),] m (kg)
  std::size_t inputIntegralCount() const override { return 1; }
  void inputIntegralRates(Values u, Out rates) const override;
  void initialState(Values u, Out x0) const override;
  void rates(double t, Values x, Values u, Out xdot) const override;
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
  void calculatedParameters(Out values) const override;
  solvers::IntegratorOptions integratorOptions() const override;

  // The compliant volume V(p) and the effective modulus of the fluid state s in it.
  double volume(double pressure) const;
  double effectiveBulkModulus(const fluid::FluidState& s) const;
  // The pressure at which the fluid at `temperature` of this mass fills V(p).
  double pressureOf(double mass, double temperature) const;
  double massOf(double pressure, double temperature) const;
  VolumeRates balance(double pressure, double temperature, Values u) const;
  const fluid::FluidModel& fluid() const { return fluid_; }
  bool thermal() const { return thermal_; }

 private:
  double temperatureOf(Values x) const { return thermal_ ? x[0] : startTemperature_; }
  double massOf(Values x) const { return x[thermal_ ? 1 : 0]; }

  fluid::FluidModel fluid_;
  bool thermal_;
  double referenceVolume_;  // V0, m3 at p_ref
  double wallBulkModulus_;
  double startPressure_;
  double startTemperature_;
  double conductance_;      // W/K to the ambient
  double ambientTemperature_;
  double startMass_;
  double startModulus_;  // K_eff at the start: the Newton iteration's first guess
};

ComponentType hydraulicVolumeType();

}  // namespace gp::circuit
