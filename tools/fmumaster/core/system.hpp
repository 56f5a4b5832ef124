// A co-simulated system: its components (each an FMU), their connections resolved to
// variables and value references, and the start values of the parameter bindings. Built
// from an SspSystem; every name is checked against the FMUs' descriptions here, so a
// mistake in the system file fails before any binary is loaded.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/component.hpp"
#include "core/ssp.hpp"
#include "core/values.hpp"

namespace fmumaster {

// A variable of one component.
struct Port {
  std::size_t component = 0;
  const ScalarVariable* variable = nullptr;
  bool operator==(const Port&) const = default;
};

struct Connection {
  Port source;       // an output
  Port destination;  // an input
  double factor = 1.0;  // destination = factor * source + offset (Real connections)
  double offset = 0.0;
  std::string name;  // "A.y -> B.u"
};

struct ComponentStartValue {
  Port port;
  Value value;
  std::string origin;  // where it was given: "x.ssd:12", "--parameter"
};

class System {
 public:
  // Opens every FMU and checks the system against the descriptions: connectors name
  // variables of the FMU with the matching causality and type, connections go from an
  // output to an input of the same type (Real, Integer, Boolean, Enumeration; a
  // LinearTransformation only between Reals), equal units unless suppressUnitConversion,
  // every input connected at most once. Start values: the components' bindings, then the
  // system's, then `overrides` ("component.variable", text), later ones winning; only
  // variables that may be set before initialization (FMI 2.0 sec. 2.2.7: not constant, an
  // input, or initial exact/approx). A bound name that matches no variable is ignored as
  // SSP 1.0 sec. 5.3.4 asks, with a warning; an override must match.
  System(const SspSystem& ssp, const std::vector<std::pair<std::string, std::string>>& overrides);

  std::size_t size() const noexcept { return components_.size(); }
  Component& component(std::size_t i) { return *components_[i]; }
  const Component& component(std::size_t i) const { return *components_[i]; }
  const std::vector<Connection>& connections() const noexcept { return connections_; }
  const std::vector<ComponentStartValue>& startValues() const noexcept { return startValues_; }
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  const SspSystem& description() const noexcept { return ssp_; }

  // "component.variable" (the longest component name that fits); throws Error naming it.
  Port findPort(const std::string& qualifiedName) const;
  std::string portName(const Port& port) const;

 private:
  void addConnection(const SspConnection& c);
  void addStartValue(const Port& port, const SspParameter* parameter, const std::string& text, const std::string& origin);
  void bindParameters(const std::vector<SspParameter>& parameters, std::size_t component);

  SspSystem ssp_;
  std::vector<std::unique_ptr<Component>> components_;  // stable addresses: slaves refer to their Fmu
  std::vector<Connection> connections_;
  std::vector<ComponentStartValue> startValues_;
  std::vector<std::string> warnings_;
};

// May the variable be given a value before initialization (FMI 2.0 sec. 2.2.7)? Empty when
// yes, else why not.
std::string whyNotSettable(const ScalarVariable& variable);

}  // namespace fmumaster
