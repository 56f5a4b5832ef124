// The HydraulicLine FMU's variable table (contract: /work/notes/circuit_contract.md) and
// its parameters read back, checked, as LineParameters.
#pragma once

#include "circuit/line/line_properties.hpp"
#include "circuit/runtime/parameter_reader.hpp"
#include "model_description/model_info.hpp"

namespace gp::circuit {

md::ModelInfo hydraulicLineInfo();
// fmi2::ModelError naming the variable for a value without a line.
LineParameters readLineParameters(const ParameterReader& parameters);

}  // namespace gp::circuit
