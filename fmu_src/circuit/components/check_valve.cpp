#include "circuit/components/check_valve.hpp"

#include <memory>
#include <numbers>

#include "circuit/runtime/circuit_variables.hpp"
#include "model_description/xml_writer.hpp"
#include "models/variable_builders.hpp"
#include "solvers/smooth_functions.hpp"

namespace gp::circuit {

CheckValveComponent::CheckValveComponent(const ParameterReader& p)
    : fluid_(fluidModel(p)),
      leakageArea_(p.real("leakageArea")),
      crackingPressure_(p.real("crackingPressure")),
      fullOpenPressure_(p.real("fullOpenPressure")) {
  const double d = p.real("diameter");
  maximumArea_ = std::numbers::pi * d * d / 4.0;
  if (!(fullOpenPressure_ > crackingPressure_))
    p.refuse("fullOpenPressure", fullOpenPressure_,
             "must exceed crackingPressure = " + md::formatReal(crackingPressure_));
  opening_ = {0.0, d, p.real("dischargeCoefficient"), p.real("criticalReynolds")};
}

double CheckValveComponent::opening(double dp) const {
  return solvers::smoothStep((dp - crackingPressure_) / (fullOpenPressure_ - crackingPressure_));
}

void CheckValveComponent::outputs(double, Values, Values, Values u, Out y) const {
  const double s = opening(u[0] - u[1]);
  OpeningGeometry g = opening_;
  g.area = leakageArea_ + s * maximumArea_;
  const TwoPortFlow f = openingFlow(fluid_, {u[0], u[1], u[2], u[3]}, g);
  y[0] = f.massFlow;
  y[1] = f.volumeFlow;
  y[2] = s;
}

ComponentType checkValveType() {
  using models::realOutput;
  using models::realParameter;
  ComponentType type;
  md::ModelInfo& info = type.info;
  info = componentInfo("CheckValve",
                       "Check valve without poppet dynamics: the flow area opens smoothly between the cracking "
                       "and the full-open pressure difference, a leakage area when closed, orifice law.");
  auto& vars = info.variables;
  for (const md::Variable& v : twoPortInputs()) vars.push_back(v);
  for (const md::Variable& v : twoPortOutputs()) vars.push_back(v);
  vars.push_back(realOutput("opening", "1", "%", twoPortInputNames(),
                            "Opening s in [0, 1]: flow area leakageArea + s pi d^2/4"));
  vars.push_back(realParameter("diameter", 6e-3, "m", "mm", {1e-4, 0.5},
                               "Diameter d of the full opening (area pi d^2/4, hydraulic diameter d)"));
  vars.push_back(realParameter("crackingPressure", 0.5e5, "Pa", "bar", {0.0, 1e8},
                               "Pressure difference inlet - outlet at which the valve starts to open"));
  vars.push_back(realParameter("fullOpenPressure", 2e5, "Pa", "bar", {1.0, 1e8},
                               "Pressure difference at which it is fully open (above crackingPressure)"));
  vars.push_back(realParameter("leakageArea", 1e-10, "m2", "mm2", {0.0, 1e-4},
                               "Flow area of the closed valve (leakage; also keeps a closed circuit solvable)"));
  vars.push_back(realParameter("dischargeCoefficient", 0.7, "1", "", {0.1, 1.0}, "Discharge coefficient C_d"));
  vars.push_back(realParameter("criticalReynolds", 1000.0, "1", "", {1.0, 1e4},
                               "Reynolds number of the laminar-turbulent transition"));
  appendFluidParameters(vars);
  info.assignValueReferences();
  type.inputs = twoPortInputNames();
  type.outputs = {"m_flow", "V_flow", "opening"};
  type.stepMeans = {"m_flow"};
  type.build = [](const ParameterReader& p) { return std::make_unique<CheckValveComponent>(p); };
  return type;
}

}  // namespace gp::circuit
