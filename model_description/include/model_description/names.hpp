// The FMI 2.0 spelling of the table's enums, as written into modelDescription.xml.
#pragma once

#include <string_view>

#include "model_description/model_info.hpp"

namespace gp::md {

std::string_view toString(ScalarType type);
std::string_view toString(Causality causality);
std::string_view toString(Variability variability);
// Empty for Initial::unset.
std::string_view toString(Initial initial);

}  // namespace gp::md
