#include "circuit/line/line_properties.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "circuit/require_positive.hpp"

namespace gp::circuit {

LineProperties lineProperties(const LineParameters& p) {
  requirePositive(p.length, "length");
  requirePositive(p.diameter, "diameter");
  requirePositive(p.wallBulkModulus, "wall.bulkModulus");
  requirePositive(p.referencePressure, "referencePressure");
  requirePositive(p.referenceTemperature, "referenceTemperature");
  if (!(p.damping >= 0.0 && p.damping < 1.0))
    throw std::invalid_argument("damping = " + std::to_string(p.damping) +
                                " must lie in [0, 1): 1 would freeze the characteristics");
  if (!std::isfinite(p.initialPressure) || !std::isfinite(p.initialMassFlow))
    throw std::invalid_argument("initialPressure and initialMassFlow must be finite");
  if (p.referencePressure < p.fluid.minimumPressure)
    throw std::invalid_argument("referencePressure = " + std::to_string(p.referencePressure) +
                                " Pa lies below the fluid's cavitation floor " +
                                std::to_string(p.fluid.minimumPressure) + " Pa: no wave speed there");
  const fluid::FluidModel model(p.fluid);
  const fluid::FluidState state = model.at(p.referencePressure, p.referenceTemperature);
  LineProperties r;
  r.area = 0.25 * std::numbers::pi * p.diameter * p.diameter;
  r.density = state.density;
  r.fluidBulkModulus = state.bulkModulus;
  r.effectiveBulkModulus = 1.0 / (1.0 / state.bulkModulus + 1.0 / p.wallBulkModulus);
  r.waveSpeed = std::sqrt(r.effectiveBulkModulus / r.density);
  r.impedance = r.waveSpeed / r.area;
  r.delay = p.length / r.waveSpeed;
  r.initialMass =
      r.area * p.length * (r.density + (p.initialPressure - p.referencePressure) / (r.waveSpeed * r.waveSpeed));
  return r;
}

}  // namespace gp::circuit
