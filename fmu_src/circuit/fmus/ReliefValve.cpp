// The ReliefValve FMU (fmu_src/circuit/components/relief_valve.hpp).
#include "circuit/components/relief_valve.hpp"
#include "circuit/runtime/component_model.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::reliefValveType().info; }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::ComponentModel>(context, circuit::reliefValveType());
}
}  // namespace gp::fmi2
