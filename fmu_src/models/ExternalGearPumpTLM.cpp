// The ExternalGearPumpTLM FMU: the same pump with its ports at the ends of transmission
// lines (TLM, as in Hopsan): inputs the lines' wave variables inlet.c, outlet.c and
// impedances inlet.Zc, outlet.Zc; outputs the port pressures p = c + Zc m, solved with the
// port flows at every evaluation of the model (pump/connections/ports.hpp). Coupled to a
// HydraulicLine FMU, the line's delay decouples the two without iteration.
#include "models/external_gear_pump_model.hpp"
#include "models/external_gear_pump_variables.hpp"

namespace gp::fmi2 {
md::ModelInfo describeModel() { return models::egp::describe(models::egp::PortCoupling::transmissionLine); }
std::unique_ptr<Model> createModel(const ModelContext& context) {
  return models::egp::createModel(context, models::egp::PortCoupling::transmissionLine);
}
}  // namespace gp::fmi2
