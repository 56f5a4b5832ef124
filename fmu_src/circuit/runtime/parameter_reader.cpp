#include "circuit/runtime/parameter_reader.hpp"

#include <cmath>
#include <stdexcept>

#include "model_description/xml_writer.hpp"

namespace gp::circuit {

ParameterReader::ParameterReader(const md::ModelInfo& info, const fmi2::ValueStore& values)
    : info_(info), values_(values) {
  for (std::size_t i = 0; i < info.variables.size(); ++i) index_.emplace(info.variables[i].name, i);
}

const md::Variable& ParameterReader::variable(std::string_view name, md::ScalarType type) const {
  const auto it = index_.find(std::string(name));
  // A name missing from the component's own table is a programming error, not bad input.
  if (it == index_.end()) throw std::logic_error("no variable '" + std::string(name) + "' in the table");
  const md::Variable& v = info_.variables[it->second];
  if (v.type != type) throw std::logic_error("variable '" + std::string(name) + "' has another type");
  return v;
}

double ParameterReader::real(std::string_view name) const {
  const md::Variable& v = variable(name, md::ScalarType::Real);
  const double x = values_.reals.at(v.valueReference);
  if (!std::isfinite(x)) refuse(name, x, "must be finite");
  // The layer checks [min, max] on every fmi2SetReal; checked again here for a model driven
  // directly (tests) and for values restored from an FMU state.
  if (v.min && x < *v.min) refuse(name, x, "below the minimum " + md::formatReal(*v.min));
  if (v.max && x > *v.max) refuse(name, x, "above the maximum " + md::formatReal(*v.max));
  return x;
}

bool ParameterReader::boolean(std::string_view name) const {
  return values_.booleans.at(variable(name, md::ScalarType::Boolean).valueReference) != 0;
}

void ParameterReader::refuse(std::string_view name, double value, std::string_view reason) const {
  throw fmi2::ModelError("variable '" + std::string(name) + "' = " + md::formatReal(value) + ": " +
                         std::string(reason));
}

}  // namespace gp::circuit
