// The PressureSource FMU (fmu_src/circuit/components/pressure_source.hpp).
#include "circuit/components/pressure_source.hpp"
#include "circuit/runtime/component_model.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::pressureSourceType().info; }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::ComponentModel>(context, circuit::pressureSourceType());
}
}  // namespace gp::fmi2
