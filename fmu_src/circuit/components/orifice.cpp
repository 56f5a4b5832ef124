#include "circuit/components/orifice.hpp"

#include <memory>
#include <numbers>

#include "circuit/runtime/circuit_variables.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit {

OrificeComponent::OrificeComponent(const ParameterReader& p) : fluid_(fluidModel(p)) {
  const double d = p.real("diameter");
  opening_ = {std::numbers::pi * d * d / 4.0, d, p.real("dischargeCoefficient"), p.real("criticalReynolds")};
}

void OrificeComponent::outputs(double, Values, Values, Values u, Out y) const {
  const TwoPortFlow f = openingFlow(fluid_, {u[0], u[1], u[2], u[3]}, opening_);
  y[0] = f.massFlow;
  y[1] = f.volumeFlow;
}

void OrificeComponent::calculatedParameters(Out values) const { values[0] = opening_.area; }

ComponentType orificeType() {
  using models::calculatedParameter;
  using models::realParameter;
  ComponentType type;
  md::ModelInfo& info = type.info;
  info = componentInfo("Orifice",
                       "Fixed sharp-edged orifice: turbulent law C_d A sqrt(2 rho dp) with a laminar transition "
                       "below the critical Reynolds number (the pump's orifice law), static.");
  auto& vars = info.variables;
  for (const md::Variable& v : twoPortInputs()) vars.push_back(v);
  for (const md::Variable& v : twoPortOutputs()) vars.push_back(v);
  vars.push_back(realParameter("diameter", 2e-3, "m", "mm", {1e-5, 0.5},
                               "Orifice diameter d (flow area pi d^2/4, hydraulic diameter d)"));
  vars.push_back(realParameter("dischargeCoefficient", 0.7, "1", "", {0.1, 1.0}, "Discharge coefficient C_d"));
  vars.push_back(realParameter("criticalReynolds", 1000.0, "1", "", {1.0, 1e4},
                               "Reynolds number of the laminar-turbulent transition"));
  appendFluidParameters(vars);
  vars.push_back(calculatedParameter("area", "m2", "mm2", "Flow area pi d^2 / 4"));
  info.assignValueReferences();
  type.inputs = twoPortInputNames();
  type.outputs = {"m_flow", "V_flow"};
  type.stepMeans = {"m_flow"};
  type.calculatedParameters = {"area"};
  type.build = [](const ParameterReader& p) { return std::make_unique<OrificeComponent>(p); };
  return type;
}

}  // namespace gp::circuit
