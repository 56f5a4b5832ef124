// The HydraulicVolume FMU (fmu_src/circuit/components/hydraulic_volume.hpp).
#include "circuit/components/hydraulic_volume.hpp"
#include "circuit/runtime/component_model.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return circuit::hydraulicVolumeType().info; }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return std::make_unique<circuit::ComponentModel>(context, circuit::hydraulicVolumeType());
}
}  // namespace gp::fmi2
