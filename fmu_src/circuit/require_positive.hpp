// The argument check of the circuit physics classes (no FMI): a parameter that must be a
// positive finite number, refused naming it. The FMUs check their ranges before; this
// guards the classes used on their own.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace gp::circuit {

inline void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(name) + " = " + std::to_string(value) + " must be positive and finite");
}

}  // namespace gp::circuit
