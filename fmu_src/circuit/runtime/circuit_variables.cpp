#include "circuit/runtime/circuit_variables.hpp"

#include <stdexcept>
#include <utility>

#include "models/fluid_parameter_variables.hpp"

namespace gp::circuit {

md::Variable booleanParameter(std::string name, bool start, std::string description) {
  md::Variable v = models::integerParameter(std::move(name), start ? 1 : 0, {}, std::move(description));
  v.type = md::ScalarType::Boolean;
  return v;
}

md::Variable pressureInput(std::string name, double start, std::string description) {
  // No bounds: a coupled volume may undershoot below zero for an instant; the fluid maps
  // pressures below fluid.minimumPressure onto the cavitation floor (FluidModel::at).
  return models::realInput(std::move(name), start, "Pa", "bar", {}, std::move(description));
}

md::Variable temperatureInput(std::string name, std::string description) {
  return models::realInput(std::move(name), kDefaultTemperature, "K", "degC", {200.0, 600.0},
                           std::move(description));
}

void appendFluidParameters(std::vector<md::Variable>& variables) {
  for (const models::FluidParameterRow& row : models::fluidParameterRows()) variables.push_back(row.variable);
}

fluid::FluidModel fluidModel(const ParameterReader& parameters) {
  fluid::FluidParameters f;
  for (const models::FluidParameterRow& row : models::fluidParameterRows())
    f.*row.field = parameters.real(row.variable.name);
  try {
    return fluid::FluidModel(f);
  } catch (const std::invalid_argument& e) {
    throw fmi2::ModelError(std::string("invalid fluid.* parameters: ") + e.what());
  }
}

std::vector<md::Variable> twoPortInputs() {
  return {
      pressureInput("inlet.p", kAtmosphere, "Absolute pressure at the inlet"),
      pressureInput("outlet.p", kAtmosphere, "Absolute pressure at the outlet"),
      temperatureInput("inlet.T", "Temperature of the fluid arriving at the inlet (properties of flow inlet -> outlet)"),
      temperatureInput("outlet.T",
                       "Temperature of the fluid arriving at the outlet (properties of flow outlet -> inlet)"),
  };
}

std::vector<std::string> twoPortInputNames() { return {"inlet.p", "outlet.p", "inlet.T", "outlet.T"}; }

std::string stepMeanName(const std::string& flow) { return flow + kStepMeanSuffix; }

md::Variable stepMeanOutput(const md::Variable& flow) {
  md::Variable v = models::realOutput(stepMeanName(flow.name), flow.unit, flow.displayUnit, {},
                                      "Mean of " + flow.name +
                                          " over the last completed communication step (mass passed / step; "
                                          "the instantaneous value before the first step)");
  v.variability = md::Variability::discrete;
  return v;
}

std::vector<md::Variable> twoPortOutputs() {
  const std::vector<std::string> all = twoPortInputNames();
  const md::Variable massFlow =
      models::realOutput("m_flow", "kg/s", "", all, "Mass flow rate, positive from inlet to outlet");
  return {
      massFlow,
      models::realOutput("V_flow", "m3/s", "L/min", all,
                         "Volume flow rate at the upstream side's density, positive from inlet to outlet"),
      stepMeanOutput(massFlow),
  };
}

std::vector<md::Variable> nodePortInputs() {
  std::vector<md::Variable> v;
  for (int i = 1; i <= kNodePorts; ++i)
    v.push_back(models::realInput("inflow[" + std::to_string(i) + "].m_flow", 0.0, "kg/s", "", {},
                                  "Mass flow rate into the node at inflow port " + std::to_string(i)));
  for (int i = 1; i <= kNodePorts; ++i)
    v.push_back(temperatureInput("inflow[" + std::to_string(i) + "].T",
                                 "Temperature of the fluid entering at inflow port " + std::to_string(i)));
  for (int i = 1; i <= kNodePorts; ++i)
    v.push_back(models::realInput("outflow[" + std::to_string(i) + "].m_flow", 0.0, "kg/s", "", {},
                                  "Mass flow rate out of the node at outflow port " + std::to_string(i) +
                                      " (leaves at the node's temperature)"));
  return v;
}

std::vector<std::string> nodePortInputNames() {
  std::vector<std::string> names;
  for (const md::Variable& v : nodePortInputs()) names.push_back(v.name);
  return names;
}

md::ModelInfo componentInfo(std::string identifier, std::string description) {
  md::ModelInfo info;
  info.modelName = identifier;
  info.modelIdentifier = std::move(identifier);
  info.description = std::move(description);
  info.defaultExperiment = {0.0, 1.0, 1e-6, 1e-4};
  info.canHandleVariableCommunicationStepSize = true;
  info.canInterpolateInputs = true;
  info.maxOutputDerivativeOrder = 1;
  info.canGetAndSetFMUstate = true;
  info.canSerializeFMUstate = true;
  return info;
}

}  // namespace gp::circuit
