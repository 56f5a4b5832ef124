// The HydraulicLine FMU (fmu_src/circuit/line/hydraulic_line_model.hpp).
#include "circuit/line/hydraulic_line_model.hpp"
#include "circuit/line/hydraulic_line_variables.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::hydraulicLineInfo(); }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::HydraulicLineModel>(context);
}
}  // namespace gp::fmi2
