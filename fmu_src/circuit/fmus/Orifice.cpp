// The Orifice FMU (fmu_src/circuit/components/orifice.hpp).
#include "circuit/components/orifice.hpp"
#include "circuit/runtime/component_model.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::orificeType().info; }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::ComponentModel>(context, circuit::orificeType());
}
}  // namespace gp::fmi2
