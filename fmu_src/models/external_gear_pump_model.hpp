// The model class shared by the ExternalGearPump and ExternalGearPumpTLM FMUs
// (external_gear_pump_model.cpp); each FMU's entry file binds it with its port coupling.
#pragma once

#include <memory>

#include "fmi2/model.hpp"
#include "models/external_gear_pump_outputs.hpp"

namespace gp::models::egp {

std::unique_ptr<fmi2::Model> createModel(const fmi2::ModelContext& context, PortCoupling coupling);

}  // namespace gp::models::egp
