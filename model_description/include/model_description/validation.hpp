// Checks a variable table against the FMI 2.0 rules before anything is generated from it,
// so an illegal table fails the build (in the generator) and instantiation (in the FMU)
// with a message naming the variable, instead of producing a description tools reject.
#pragma once

#include <stdexcept>

#include "model_description/model_info.hpp"

namespace gp::md {

struct InvalidModelInfo : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// The initial attribute in force: the explicit one, else the FMI 2.0 default for the
// causality/variability pair (Initial::unset where initial is not allowed at all).
Initial effectiveInitial(const Variable& v);
// Whether the description carries a start value for v (FMI 2.0: required for inputs and
// initial exact/approx, forbidden for initial calculated and independent variables).
bool hasStartInDescription(const Variable& v);

// Throws InvalidModelInfo naming the first offending variable or field.
void validateModelInfo(const ModelInfo& info);

}  // namespace gp::md
