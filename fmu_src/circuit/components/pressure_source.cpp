#include "circuit/components/pressure_source.hpp"

#include <memory>

#include "circuit/runtime/circuit_variables.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit {
namespace {
// Inputs: p_set, T_set, then nodePortInputs().
constexpr std::size_t kPressure = 0, kTemperature = 1, kInflow = 2, kOutflow = 2 + 2 * kNodePorts;
}  // namespace

void PressureSourceComponent::quadratureRates(double, Values, Values u, Out qdot) const {
  double net = 0.0;
  for (int i = 0; i < kNodePorts; ++i) net += u[kInflow + i] - u[kOutflow + i];
  qdot[0] = net;
}

void PressureSourceComponent::outputs(double, Values, Values q, Values u, Out y) const {
  y[0] = u[kPressure];
  y[1] = u[kTemperature];
  y[2] = u[kPressure];  // c: the wave arriving from an ideal pressure node is its pressure
  y[3] = 0.0;           // Zc
  y[4] = q[0];
}

ComponentType pressureSourceType() {
  using models::realInput;
  using models::realOutput;
  ComponentType type;
  md::ModelInfo& info = type.info;
  info = componentInfo("PressureSource",
                       "Ideal pressure node (tank or supply): p = p_set, T = T_set, TLM characteristic c = p with "
                       "Zc = 0, and the net mass taken in since the start.");
  auto& vars = info.variables;
  vars.push_back(pressureInput("p_set", 1e5, "Pressure of the node (unconnected: a parameter through its start)"));
  vars.push_back(temperatureInput("T_set", "Temperature of what leaves the node (unconnected: through its start)"));
  for (const md::Variable& v : nodePortInputs()) vars.push_back(v);
  vars.push_back(realOutput("p", "Pa", "bar", {"p_set"}, "Pressure of the node"));
  vars.push_back(realOutput("T", "K", "degC", {"T_set"}, "Temperature of the node"));
  vars.push_back(realOutput("c", "Pa", "bar", {"p_set"}, "TLM wave variable towards a line: c = p"));
  vars.push_back(realOutput("Zc", "Pa.s/kg", "", {}, "TLM characteristic impedance of the node: 0 (ideal source)"));
  vars.push_back(realOutput("m_net", "kg", "", {},
                            "Integral of (sum of inflows - sum of outflows) since the start"));
  info.assignValueReferences();
  type.inputs = {"p_set", "T_set"};
  for (const std::string& name : nodePortInputNames()) type.inputs.push_back(name);
  type.outputs = {"p", "T", "c", "Zc", "m_net"};
  type.build = [](const ParameterReader& p) { return std::make_unique<PressureSourceComponent>(p); };
  return type;
}

}  // namespace gp::circuit
