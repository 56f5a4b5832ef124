// The ExternalGearPump FMU: the pump with its ports at the pressures the circuit imposes
// (inputs inlet.p, outlet.p). The model class: external_gear_pump_model.cpp.
#include "models/external_gear_pump_model.hpp"
#include "models/external_gear_pump_variables.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return models::egp::describe(models::egp::PortCoupling::pressure); }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return models::egp::createModel(context, models::egp::PortCoupling::pressure);
}
}  // namespace gp::fmi2
