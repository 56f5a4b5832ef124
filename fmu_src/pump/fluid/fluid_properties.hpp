// Properties of the working fluid as functions of absolute pressure p (Pa) and temperature
// T (K): mineral oil ISO VG 46 by default (PHYSICS.md "Fluid"), with entrained air.
//
// Liquid: Murnaghan (linearised Tait) compressibility, tangent bulk modulus
//   K_l(p, T) = K_0(T) + K' (p - p_ref), density rho_l = rho_0(T) (K_l / K_0(T))^(1/K'),
// so that K_l = rho_l / (d rho_l / dp) holds exactly and a lumped volume conserves mass.
// Entrained air: a free-air volume fraction a at p_ref compresses polytropically, giving the
// mixture density rho = m / (m / rho_l + a V_ref (p_ref / p)^(1/n)); its effective bulk
// modulus K = rho / (d rho / dp) is PHYSICS.md's gas-fraction formula, and it falls to
// zero as p -> 0, which keeps pressures positive (the cavitation floor).
// Viscosity: Walther / ASTM D341 through two kinematic viscosity points, Barus pressure
// dependence mu = mu_0 exp(alpha_mu p).
#pragma once

namespace gp::pump {

struct FluidParameters {
  double density15C = 870.0;              // kg/m3 at 15 degC and p_ref
  double thermalExpansion = 6.5e-4;       // 1/K, alpha_p
  double bulkModulus40C = 1.60e9;         // Pa, liquid tangent modulus at 40 degC, p_ref
  double bulkModulusTemperatureCoefficient = 5.2e-3;  // 1/K, K_0(T) = K_40 exp(-c (T - 313.15))
  double bulkModulusPressureSlope = 10.5;  // dK/dp, K'
  double viscosity40C = 46.0e-6;          // m2/s (46 cSt)
  double viscosity100C = 6.8e-6;          // m2/s (6.8 cSt)
  double viscosityPressureCoefficient = 2.0e-8;  // 1/Pa, Barus alpha_mu
  double airFraction = 0.005;             // free-air volume fraction at p_ref, a
  double airPolytropicExponent = 1.4;     // n
  double referencePressure = 101325.0;    // Pa, p_ref (atmospheric)
  // Pa: below this the fluid is cavitating; its properties follow a pressure mapped
  // smoothly onto (0, minimumPressure), see FluidModel::at.
  double minimumPressure = 1000.0;
};

struct FluidState {
  double density;          // kg/m3, mixture
  double bulkModulus;      // Pa, effective isothermal tangent modulus of the mixture
  double dynamicViscosity; // Pa s
  double kinematicViscosity;  // m2/s, of the liquid (dynamic viscosity / liquid density)
};

class FluidModel {
 public:
  explicit FluidModel(const FluidParameters& parameters);
  FluidState at(double pressure, double temperature) const;
  // The dynamic viscosity alone (equal to at().dynamicViscosity, at a fraction of the cost).
  double viscosity(double pressure, double temperature) const;
  const FluidParameters& parameters() const { return parameters_; }
  // Walther coefficients (log10 log10 (nu_cSt + 0.7) = A - B log10 T), from the two points.
  double waltherA() const { return waltherA_; }
  double waltherB() const { return waltherB_; }

 private:
  // The temperature-only part of the properties. Evaluating it is most of the cost, and a
  // right-hand side evaluates many volumes at one temperature, so the last one is kept.
  struct AtTemperature {
    double temperature = -1.0;
    double liquidDensity0 = 0;  // rho_0(T) at p_ref
    double bulkModulus0 = 0;    // K_0(T)
    double viscosity0 = 0;      // mu_0(T) at p_ref, Pa s
  };
  const AtTemperature& atTemperature(double temperature) const;
  // The state pressure mapped onto (0, floor) below the cavitation floor, and dp_s/dp.
  double mappedPressure(double pressure, double& slope) const;

  FluidParameters parameters_;
  double waltherA_;
  double waltherB_;
  mutable AtTemperature cache_;  // per instance; instances are never shared between threads
};

}  // namespace gp::pump
