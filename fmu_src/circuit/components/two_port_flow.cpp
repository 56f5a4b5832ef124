#include "circuit/components/two_port_flow.hpp"

#include "fluid/flow_laws.hpp"
#include "solvers/smooth_functions.hpp"

namespace gp::circuit {

double transitionPressure(const fluid::FluidModel& fluid, double pressure, double temperature,
                          const OpeningGeometry& g) {
  const fluid::FluidState s = fluid.at(pressure, temperature);
  return fluid::orificeTransitionPressure(g.hydraulicDiameter, g.dischargeCoefficient, s.density,
                                          s.kinematicViscosity, g.criticalReynolds);
}

TwoPortFlow openingFlow(const fluid::FluidModel& fluid, const TwoPortInputs& u, const OpeningGeometry& g) {
  const fluid::FluidState in = fluid.at(u.inletPressure, u.inletTemperature);
  const fluid::FluidState out = fluid.at(u.outletPressure, u.outletTemperature);
  const double pcrIn = fluid::orificeTransitionPressure(g.hydraulicDiameter, g.dischargeCoefficient, in.density,
                                                        in.kinematicViscosity, g.criticalReynolds);
  const double pcrOut = fluid::orificeTransitionPressure(g.hydraulicDiameter, g.dischargeCoefficient, out.density,
                                                         out.kinematicViscosity, g.criticalReynolds);
  const double pa = u.inletPressure, pb = u.outletPressure;
  const double mIn = fluid::orificeMassFlow(g.dischargeCoefficient, g.area, in.density, pa, pb, pcrIn);
  const double mOut = fluid::orificeMassFlow(g.dischargeCoefficient, g.area, out.density, pa, pb, pcrOut);
  const double pw = 0.5 * (pcrIn + pcrOut);
  const double w = solvers::smoothStep((pa - pb + pw) / (2.0 * pw));
  return {w * mIn + (1.0 - w) * mOut, w * mIn / in.density + (1.0 - w) * mOut / out.density};
}

}  // namespace gp::circuit
