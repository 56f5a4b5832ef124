#include "core/system.hpp"

#include "core/error.hpp"

namespace fmumaster {
namespace {

bool integerLike(const VariableType t) { return t == VariableType::Integer || t == VariableType::Enumeration; }

bool sameKind(const VariableType a, const VariableType b) { return a == b || (integerLike(a) && integerLike(b)); }

// What an ssv value element may set: ssv:Integer also sets an Enumeration by its value.
bool parameterFits(const VariableType parameter, const VariableType variable) {
  return parameter == variable || (parameter == VariableType::Integer && variable == VariableType::Enumeration);
}

Initial effectiveInitial(const ScalarVariable& v) {
  if (v.initial) return *v.initial;
  // FMI 2.0 sec. 2.2.7, the default of initial per causality and variability.
  if (v.causality == Causality::parameter || v.variability == Variability::constant) return Initial::exact;
  return Initial::calculated;
}

}  // namespace

std::string whyNotSettable(const ScalarVariable& v) {
  if (v.variability == Variability::constant) return "it is a constant";
  if (v.causality == Causality::independent) return "it is the independent variable";
  if (v.causality == Causality::input) return {};
  if (v.causality == Causality::calculatedParameter) return "it is a calculated parameter";
  if (effectiveInitial(v) == Initial::calculated) return "its initial value is calculated by the FMU (initial=\"calculated\")";
  return {};
}

System::System(const SspSystem& ssp, const std::vector<std::pair<std::string, std::string>>& overrides) : ssp_(ssp) {
  for (const SspComponent& c : ssp_.components) {
    try {
      components_.push_back(std::make_unique<Component>(c.name, c.fmu));
    } catch (const Error& e) {
      throw Error(c.where + ": component \"" + c.name + "\": " + e.what());
    }
  }
  for (std::size_t i = 0; i < ssp_.components.size(); ++i) {
    const SspComponent& c = ssp_.components[i];
    const ModelDescription& md = components_[i]->description();
    for (const SspConnector& connector : c.connectors) {
      const std::string what = connector.where + ": connector \"" + c.name + "." + connector.name + "\"";
      const ScalarVariable* v = md.findVariable(connector.name);
      if (v == nullptr) {
        throw Error(what + " names no variable of the FMU " + c.fmu.filename().string() + " (names must match exactly)");
      }
      if (v->causality != connector.kind) {
        throw Error(what + " has kind " + toString(connector.kind) + " but the FMU's variable has causality " +
                    toString(v->causality));
      }
      if (connector.type && !sameKind(*connector.type, v->type)) {
        throw Error(what + " is declared " + toString(*connector.type) + " but the FMU's variable is " + toString(v->type));
      }
    }
  }
  for (const SspConnection& c : ssp_.connections) addConnection(c);
  for (std::size_t i = 0; i < ssp_.components.size(); ++i) bindParameters(ssp_.components[i].parameters, i);
  for (const SspParameter& p : ssp_.systemParameters) {
    Port port;
    try {
      port = findPort(p.name);
    } catch (const Error&) {
      warnings_.push_back(p.where + ": parameter \"" + p.name + "\" names no variable of the system: ignored");
      continue;
    }
    addStartValue(port, &p, p.value, p.where);
  }
  for (const auto& [name, text] : overrides) addStartValue(findPort(name), nullptr, text, "--parameter " + name);
}

void System::bindParameters(const std::vector<SspParameter>& parameters, const std::size_t component) {
  const ModelDescription& md = components_[component]->description();
  for (const SspParameter& p : parameters) {
    const ScalarVariable* v = md.findVariable(p.name);
    if (v == nullptr) {
      warnings_.push_back(p.where + ": parameter \"" + p.name + "\" names no variable of component \"" +
                          components_[component]->name() + "\": ignored");
      continue;
    }
    addStartValue({component, v}, &p, p.value, p.where);
  }
}

void System::addStartValue(const Port& port, const SspParameter* parameter, const std::string& text,
                           const std::string& origin) {
  const ScalarVariable& v = *port.variable;
  const std::string what = origin + ": " + portName(port);
  if (const std::string why = whyNotSettable(v); !why.empty()) throw Error(what + " cannot be set before initialization: " + why);
  if (parameter != nullptr) {
    if (!parameterFits(parameter->type, v.type)) {
      throw Error(what + " is of type " + toString(v.type) + ", the parameter gives a " + toString(parameter->type) +
                  " value");
    }
    if (!parameter->unit.empty() && !v.unit.empty() && parameter->unit != v.unit) {
      throw Error(what + ": the value is in " + parameter->unit + ", the variable in " + v.unit +
                  " (unit conversion is not supported)");
    }
  }
  Value value;
  try {
    value = parseValue(v, text, &components_[port.component]->description());
  } catch (const Error& e) {
    throw Error(what + ": " + e.what());
  }
  for (ComponentStartValue& existing : startValues_) {
    if (existing.port == port) {
      existing.value = std::move(value);
      existing.origin = origin;
      return;
    }
  }
  startValues_.push_back({port, std::move(value), origin});
}

void System::addConnection(const SspConnection& c) {
  const auto port = [&](const std::string& element, const std::string& connector) {
    for (std::size_t i = 0; i < components_.size(); ++i) {
      if (components_[i]->name() == element) return Port{i, components_[i]->description().findVariable(connector)};
    }
    throw Error(c.where + ": no component \"" + element + "\"");  // the reader checked this already
  };
  Connection connection{port(c.startElement, c.startConnector), port(c.endElement, c.endConnector), 1.0, 0.0, {}};
  connection.name = portName(connection.source) + " -> " + portName(connection.destination);
  const std::string what = c.where + ": connection " + connection.name;
  const ScalarVariable& from = *connection.source.variable;
  const ScalarVariable& to = *connection.destination.variable;
  if (from.causality != Causality::output) throw Error(what + " starts at a variable of causality " + toString(from.causality));
  if (to.causality != Causality::input) throw Error(what + " ends at a variable of causality " + toString(to.causality));
  if (!sameKind(from.type, to.type)) {
    throw Error(what + " joins a " + std::string(toString(from.type)) + " to a " + toString(to.type));
  }
  if (from.type == VariableType::String) throw Error(what + ": String connections are not supported");
  if (c.transformation) {
    if (from.type != VariableType::Real) throw Error(what + ": a LinearTransformation needs Real variables");
    connection.factor = c.transformation->factor;
    connection.offset = c.transformation->offset;
  }
  if (!c.suppressUnitConversion && !from.unit.empty() && !to.unit.empty() && from.unit != to.unit) {
    throw Error(what + " joins " + from.unit + " to " + to.unit +
                ": unit conversion is not supported (convert with a LinearTransformation and suppressUnitConversion)");
  }
  for (const Connection& existing : connections_) {
    if (existing.destination == connection.destination) {
      throw Error(what + ": the input " + portName(connection.destination) + " is connected twice (also from " +
                  portName(existing.source) + ")");
    }
  }
  connections_.push_back(std::move(connection));
}

Port System::findPort(const std::string& qualifiedName) const {
  const Component* best = nullptr;
  std::size_t bestIndex = 0;
  for (std::size_t i = 0; i < components_.size(); ++i) {
    const std::string& name = components_[i]->name();
    if (qualifiedName.size() > name.size() + 1 && qualifiedName.starts_with(name) && qualifiedName[name.size()] == '.' &&
        (best == nullptr || name.size() > best->name().size())) {
      best = components_[i].get();
      bestIndex = i;
    }
  }
  if (best == nullptr) {
    throw Error("\"" + qualifiedName + "\" names no component of the system (write COMPONENT.VARIABLE)");
  }
  const std::string variable = qualifiedName.substr(best->name().size() + 1);
  const ScalarVariable* v = best->description().findVariable(variable);
  if (v == nullptr) {
    throw Error("\"" + qualifiedName + "\" names no variable: component \"" + best->name() + "\" has no variable \"" +
                variable + "\"");
  }
  return {bestIndex, v};
}

std::string System::portName(const Port& port) const {
  return components_[port.component]->name() + "." + port.variable->name;
}

}  // namespace fmumaster
