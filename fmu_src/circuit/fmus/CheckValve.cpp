// The CheckValve FMU (fmu_src/circuit/components/check_valve.hpp).
#include "circuit/components/check_valve.hpp"
#include "circuit/runtime/component_model.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::checkValveType().info; }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::ComponentModel>(context, circuit::checkValveType());
}
}  // namespace gp::fmi2
