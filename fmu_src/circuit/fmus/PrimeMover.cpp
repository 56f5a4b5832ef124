// The PrimeMover FMU (fmu_src/circuit/prime_mover/prime_mover_component.hpp).
#include "circuit/prime_mover/prime_mover_component.hpp"
#include "circuit/runtime/component_model.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::primeMoverType().info; }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::ComponentModel>(context, circuit::primeMoverType());
}
}  // namespace gp::fmi2
