// The fluid.* parameter rows every FMU of the project declares (the pump and the circuit
// components), bound to the fields of gp::fluid::FluidParameters: one table, so that a
// circuit sees the pump's fluid with the same names, units, ranges and defaults.
#pragma once

#include <vector>

#include "fluid/fluid_properties.hpp"
#include "models/variable_builders.hpp"

namespace gp::models {

struct FluidParameterRow {
  md::Variable variable;
  double fluid::FluidParameters::*field;
};

// The defaults are FluidParameters' own (ISO VG 46 with 0.5 % entrained air, fluid_properties.hpp).
inline std::vector<FluidParameterRow> fluidParameterRows() {
  using F = fluid::FluidParameters;
  const F d{};
  return {
      {realParameter("fluid.density15C", d.density15C, "kg/m3", "", {600.0, 1300.0},
                     "Liquid density at 15 degC and atmospheric pressure"),
       &F::density15C},
      {realParameter("fluid.thermalExpansion", d.thermalExpansion, "1/K", "", {0.0, 2e-3},
                     "Volumetric thermal expansion coefficient alpha_p"),
       &F::thermalExpansion},
      {realParameter("fluid.bulkModulus40C", d.bulkModulus40C, "Pa", "bar", {1e8, 5e9},
                     "Liquid isothermal tangent bulk modulus at 40 degC, atmospheric pressure"),
       &F::bulkModulus40C},
      {realParameter("fluid.bulkModulusTemperatureCoefficient", d.bulkModulusTemperatureCoefficient, "1/K", "",
                     {0.0, 0.05}, "K_0(T) = K_40 exp(-c (T - 40 degC))"),
       &F::bulkModulusTemperatureCoefficient},
      {realParameter("fluid.bulkModulusPressureSlope", d.bulkModulusPressureSlope, "1", "", {0.0, 20.0},
                     "dK/dp of the liquid (Murnaghan)"),
       &F::bulkModulusPressureSlope},
      {realParameter("fluid.viscosity40C", d.viscosity40C, "m2/s", "cSt", {1e-6, 1e-2},
                     "Kinematic viscosity at 40 degC (ISO VG grade, 46e-6 for VG 46)"),
       &F::viscosity40C},
      {realParameter("fluid.viscosity100C", d.viscosity100C, "m2/s", "cSt", {0.5e-6, 1e-3},
                     "Kinematic viscosity at 100 degC (Walther fit through both points)"),
       &F::viscosity100C},
      {realParameter("fluid.viscosityPressureCoefficient", d.viscosityPressureCoefficient, "1/Pa", "", {0.0, 1e-7},
                     "Barus pressure-viscosity coefficient"),
       &F::viscosityPressureCoefficient},
      {realParameter("fluid.specificHeat40C", d.specificHeat40C, "J/(kg.K)", "", {500.0, 5000.0},
                     "Liquid specific heat c_p at 40 degC and atmospheric pressure"),
       &F::specificHeat40C},
      {realParameter("fluid.specificHeatTemperatureSlope", d.specificHeatTemperatureSlope, "J/(kg.K2)", "",
                     {-20.0, 20.0}, "Rise of c_p per kelvin"),
       &F::specificHeatTemperatureSlope},
      {realParameter("fluid.airFraction", d.airFraction, "1", "%", {0.0, 0.2},
                     "Entrained free-air volume fraction at atmospheric pressure"),
       &F::airFraction},
      {realParameter("fluid.airPolytropicExponent", d.airPolytropicExponent, "1", "", {1.0, 1.4},
                     "Polytropic exponent of the entrained air"),
       &F::airPolytropicExponent},
      {realParameter("fluid.minimumPressure", d.minimumPressure, "Pa", "bar", {1.0, 1e5},
                     "Cavitation floor: properties are evaluated no lower than this pressure"),
       &F::minimumPressure},
  };
}

}  // namespace gp::models
