// Rows shared by the circuit components' variable tables: the fluid.* parameters (the
// pump's, fmu_src/models/fluid_parameter_variables.hpp), the two-port inputs and outputs of
// the contract (/work/notes/circuit_contract.md: inlet.p, outlet.p, inlet.T, outlet.T,
// m_flow, V_flow) and the capabilities every component FMU declares.
#pragma once

#include <string>
#include <vector>

#include "circuit/runtime/parameter_reader.hpp"
#include "fluid/fluid_properties.hpp"
#include "model_description/model_info.hpp"

namespace gp::circuit {

// The temperature an unconnected temperature input holds (the contract's 323.15 K, 50 degC).
inline constexpr double kDefaultTemperature = 323.15;
// Atmospheric pressure, start of the pressure inputs (as fluid.referencePressure).
inline constexpr double kAtmosphere = 101325.0;

md::Variable booleanParameter(std::string name, bool start, std::string description);
// Absolute pressure input (unbounded) and temperature input (200 ... 600 K).
md::Variable pressureInput(std::string name, double start, std::string description);
md::Variable temperatureInput(std::string name, std::string description);

// The fluid.* rows, appended to a table.
void appendFluidParameters(std::vector<md::Variable>& variables);
// The fluid of the fluid.* parameters (ModelError when they give no valid fluid).
fluid::FluidModel fluidModel(const ParameterReader& parameters);

// The step mean of the output `flow` (a row of the table): "<flow>_step", the mean of the
// flow over the last completed communication step, (mass passed in [t_k - h, t_k]) / h, so
// that a receiving node integrating it held over the step gets exactly the mass the
// component passed. variability discrete (piecewise constant between communication points:
// a master neither extrapolates it nor puts it in an error estimate), no direct feedthrough
// (fixed when the step completes; inputs set afterwards act on the next step), initial
// calculated (the instantaneous flow until the first step), unit and display unit of `flow`.
inline constexpr const char* kStepMeanSuffix = "_step";
std::string stepMeanName(const std::string& flow);
md::Variable stepMeanOutput(const md::Variable& flow);

// inlet.p, outlet.p, inlet.T, outlet.T: the inputs of a two-port element, in this order.
std::vector<md::Variable> twoPortInputs();
std::vector<std::string> twoPortInputNames();
// m_flow (inlet to outlet) and V_flow (at the upstream density), direct feedthrough of the
// four inputs, and m_flow_step, the step mean of m_flow (ComponentType::stepMeans = {"m_flow"}).
std::vector<md::Variable> twoPortOutputs();

// The ports of a capacitive node (HydraulicVolume, PressureSource): inflow[1..4].m_flow
// (positive into the node), inflow[1..4].T (of what enters there), outflow[1..4].m_flow
// (positive out of the node, leaving at its temperature), in this order; unconnected they
// keep their start values 0 kg/s and 323.15 K.
inline constexpr int kNodePorts = 4;
std::vector<md::Variable> nodePortInputs();
std::vector<std::string> nodePortInputNames();

// Model name, identifier, description and the co-simulation capabilities every component
// FMU declares (ComponentModel implements them all).
md::ModelInfo componentInfo(std::string identifier, std::string description);

}  // namespace gp::circuit
