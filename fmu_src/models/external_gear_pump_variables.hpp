// The ExternalGearPump FMU's variable table: names, units, ranges and defaults. The
// defaults are read from the C++ parameter structs, so the description, the binary and
// the model can never disagree. Variable names are a contract with users: keep them.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model_description/model_info.hpp"
#include "models/external_gear_pump_outputs.hpp"
#include "pump/pump_parameters.hpp"

namespace gp::models::egp {

using pump::ExternalGearPumpParameters;

// A Real parameter row and the field of the parameter struct it sets (a std::function: the
// fluid.* rows are bound through the shared table's member pointers).
struct RealParameterBinding {
  md::Variable variable;
  std::function<double&(ExternalGearPumpParameters&)> field;
};
// Integer and Enumeration parameters (an Enumeration is an Integer of the C API).
struct IntegerParameterBinding {
  md::Variable variable;
  int& (*field)(ExternalGearPumpParameters&);
};

struct BooleanParameterBinding {
  md::Variable variable;
  bool& (*field)(ExternalGearPumpParameters&);
};

// Parameters of the FMU that are not parameters of the pump model.
struct FmuOptions {
  std::string propertyTable;  // file name in resources/, empty = built-in correlations
};
struct StringParameterBinding {
  md::Variable variable;
  std::string& (*field)(FmuOptions&);
};

// The declared Enumeration types of the parameters (<TypeDefinitions>).
std::vector<md::EnumerationType> enumerationTypes();
std::vector<RealParameterBinding> realParameters();
std::vector<StringParameterBinding> stringParameters();
std::vector<IntegerParameterBinding> integerParameters();
std::vector<BooleanParameterBinding> booleanParameters();

// The ExternalGearPump FMU's description, or with transmission-line ports the
// ExternalGearPumpTLM's (external_gear_pump_outputs.hpp: PortCoupling).
md::ModelInfo describe(PortCoupling coupling);

}  // namespace gp::models::egp
