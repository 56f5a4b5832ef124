#include "circuit/line/hydraulic_line_variables.hpp"

#include "circuit/runtime/circuit_variables.hpp"
#include "model_description/xml_writer.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit {

md::ModelInfo hydraulicLineInfo() {
  using models::calculatedParameter;
  using models::realInput;
  using models::realOutput;
  using models::realParameter;
  const LineParameters d;
  md::ModelInfo info = componentInfo(
      "HydraulicLine",
      "Hydraulic transmission line (TLM, Krus et al. 1990, as the Hopsan TLM line): lossless characteristics "
      "delayed by length / waveSpeed, optional low-pass damping; end a a wave port (input a.m_flow, outputs a.c, "
      "a.Zc, a.p), end b a pressure port (input b.p, output b.m_flow). The communication step must not exceed "
      "the delay.");
  // The default line's delay is 1.5 ms: steps of 0.1 ms, as the pump's.
  info.defaultExperiment = {0.0, 0.1, 1e-6, 1e-4};
  auto& vars = info.variables;
  vars.push_back(realInput("a.m_flow", 0.0, "kg/s", "", {},
                           "Mass flow INTO the line at end a (from the wave-port component, e.g. the TLM pump)"));
  vars.push_back(pressureInput("b.p", kAtmosphere, "Pressure of the node at end b (a volume or a source)"));
  vars.push_back(realParameter("length", d.length, "m", "", {1e-3, 1e4}, "Line length L"));
  vars.push_back(realParameter("diameter", d.diameter, "m", "mm", {1e-4, 1.0}, "Bore diameter (area pi d^2 / 4)"));
  vars.push_back(realParameter("wall.bulkModulus", d.wallBulkModulus, "Pa", "bar", {1e6, 1e13},
                               "Bulk modulus of the wall's compliance K_wall (thin tube E s / D; steel tube "
                               "20 x 2 mm: 2.1e10, hoses 0.5e9-2e9); 1/K_eff = 1/K_fluid + 1/K_wall"));
  vars.push_back(realParameter("referencePressure", d.referencePressure, "Pa", "bar", {1e3, 1e9},
                               "Pressure at which the fluid's modulus and density (wave speed, Zc) are evaluated"));
  vars.push_back(realParameter("referenceTemperature", d.referenceTemperature, "K", "degC", {200.0, 600.0},
                               "Temperature at which the fluid's modulus and density are evaluated"));
  vars.push_back(realParameter("initialPressure", kAtmosphere, "Pa", "bar", {0.0, 1e9},
                               "Uniform pressure in the line at the start"));
  vars.push_back(realParameter("initialMassFlow", d.initialMassFlow, "kg/s", "", {-1e4, 1e4},
                               "Uniform mass flow from a to b at the start (steady)"));
  vars.push_back(realParameter("damping", d.damping, "1", "", {0.0, 0.999},
                               "Krus' low-pass factor alpha on the arriving characteristics, per a step of one "
                               "delay (0: lossless; tau = -delay / ln alpha)"));
  appendFluidParameters(vars);
  vars.push_back(realOutput("a.c", "Pa", "bar", {}, "Characteristic (wave variable) at end a: a.p = a.c + a.Zc a.m_flow"));
  vars.push_back(realOutput("a.Zc", "Pa.s/kg", "", {}, "Characteristic impedance at end a for mass flows (= Zc)"));
  vars.push_back(realOutput("a.p", "Pa", "bar", {"a.m_flow"}, "Pressure at end a, a.c + a.Zc a.m_flow"));
  vars.push_back(realOutput("b.c", "Pa", "bar", {}, "Characteristic at end b"));
  const md::Variable massFlowB = realOutput("b.m_flow", "kg/s", "", {"b.p"},
                                            "Mass flow OUT of the line at end b into the node, (b.c - b.p) / Zc");
  vars.push_back(massFlowB);
  // The mass delivered into the node over the step / h (what storedMass() lost there).
  vars.push_back(stepMeanOutput(massFlowB));
  vars.push_back(realOutput("m", "kg", "", {},
                            "Fluid mass in the line: A L rho (linearised about the reference state) plus the "
                            "integral of the flows in"));
  vars.push_back(calculatedParameter("waveSpeed", "m/s", "", "Wave speed a = sqrt(K_eff / rho)"));
  vars.push_back(calculatedParameter("Zc", "Pa.s/kg", "", "Characteristic impedance for mass flows a / A"));
  vars.push_back(calculatedParameter("delay", "s", "ms", "Wave travel time length / waveSpeed"));
  info.assignValueReferences();
  return info;
}

LineParameters readLineParameters(const ParameterReader& p) {
  LineParameters r;
  r.length = p.real("length");
  r.diameter = p.real("diameter");
  r.wallBulkModulus = p.real("wall.bulkModulus");
  r.referencePressure = p.real("referencePressure");
  r.referenceTemperature = p.real("referenceTemperature");
  r.initialPressure = p.real("initialPressure");
  r.initialMassFlow = p.real("initialMassFlow");
  r.damping = p.real("damping");
  r.fluid = fluidModel(p).parameters();
  if (r.referencePressure < r.fluid.minimumPressure)
    p.refuse("referencePressure", r.referencePressure,
             "below fluid.minimumPressure = " + md::formatReal(r.fluid.minimumPressure) +
                 " Pa, the cavitation floor: the line's wave speed needs a liquid state");
  return r;
}

}  // namespace gp::circuit
