// The balance of one lumped control volume (paper 000 Eq. 3.1, paper 002 Eq. 1 without its
// temperature term): from d(rho V)/dt = sum of mass inflows and K = rho dp/drho,
//   dp/dt = K / (rho V) (sum m_in - rho dV/dt).
#pragma once

#include "pump/fluid/fluid_properties.hpp"

namespace gp::pump {

inline double pressureRate(const FluidState& fluid, double volume, double volumeRate, double netMassInflow) {
  return fluid.bulkModulus / (fluid.density * volume) * (netMassInflow - fluid.density * volumeRate);
}

}  // namespace gp::pump
