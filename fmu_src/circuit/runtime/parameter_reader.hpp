// Reads a component's parameters from the value store by name, each checked on the way:
// finite and within the variable's declared [min, max]. A value the component refuses for a
// reason of its own (a bound set by another parameter) goes through refuse(), so every
// message names the variable, its value and what is allowed.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

#include "fmi2/model.hpp"

namespace gp::circuit {

class ParameterReader {
 public:
  ParameterReader(const md::ModelInfo& info, const fmi2::ValueStore& values);

  double real(std::string_view name) const;
  bool boolean(std::string_view name) const;
  // Throws fmi2::ModelError "variable '<name>' = <value>: <reason>".
  [[noreturn]] void refuse(std::string_view name, double value, std::string_view reason) const;

 private:
  const md::Variable& variable(std::string_view name, md::ScalarType type) const;

  const md::ModelInfo& info_;
  const fmi2::ValueStore& values_;
  std::unordered_map<std::string, std::size_t> index_;
};

}  // namespace gp::circuit
