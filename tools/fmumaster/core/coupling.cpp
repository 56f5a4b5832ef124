#include "core/coupling.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <system_error>

#include "core/error.hpp"
#include "core/fmu_states.hpp"
#include "core/recorder.hpp"

namespace fmumaster {
namespace {

// A number attribute as written, or `fallback` when absent or not a number.
double number(const std::optional<std::string>& text, const double fallback) {
  if (!text) return fallback;
  double value = fallback;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
  return ec == std::errc() && end == text->data() + text->size() ? value : fallback;
}

double startOf(const ScalarVariable& v) {
  if (v.type == VariableType::Boolean) return v.start && (*v.start == "true" || *v.start == "1") ? 1.0 : 0.0;
  return number(v.start, 0.0);
}

double nominalOf(const ScalarVariable& v) {
  // FMI 2.0 sec. 2.2.7: without information, "nominal = 1 is assumed".
  const double n = std::abs(number(v.nominal, 1.0));
  return n > 0.0 && std::isfinite(n) ? n : 1.0;
}

}  // namespace

Coupling::Coupling(System& system, const SystemGraph& graph, const CouplingSettings& settings)
    : system_(system), graph_(graph), settings_(settings), pool_(settings.threads) {
  for (const Connection& c : system_.connections()) {
    values_.push_back(startOf(*c.destination.variable));
    absoluteTolerance_.push_back(settings_.tolerance * nominalOf(*c.destination.variable));
  }
}

double Coupling::read(const Port& port) {
  Component& c = system_.component(port.component);
  const fmi2ValueReference vr[] = {port.variable->valueReference};
  return c.call([&] {
    switch (port.variable->type) {
      case VariableType::Real: {
        fmi2Real v[1] = {};
        c.slave().getReal(vr, v);
        return v[0];
      }
      case VariableType::Integer:
      case VariableType::Enumeration: {
        fmi2Integer v[1] = {};
        c.slave().getInteger(vr, v);
        return static_cast<double>(v[0]);
      }
      case VariableType::Boolean: {
        fmi2Boolean v[1] = {};
        c.slave().getBoolean(vr, v);
        return v[0] != fmi2False ? 1.0 : 0.0;
      }
      case VariableType::String: break;  // refused by System
    }
    return 0.0;
  });
}

void Coupling::restoreValues(const std::vector<double>& values) {
  values_ = values;
  const auto& connections = system_.connections();
  for (std::size_t k = 0; k < connections.size(); ++k) write(connections[k].destination, values_[k]);
}

void Coupling::write(const Port& port, const double value) {
  Component& c = system_.component(port.component);
  const fmi2ValueReference vr[] = {port.variable->valueReference};
  c.call([&] {
    switch (port.variable->type) {
      case VariableType::Real: {
        const fmi2Real v[] = {value};
        c.slave().setReal(vr, v);
        break;
      }
      case VariableType::Integer:
      case VariableType::Enumeration: {
        const fmi2Integer v[] = {static_cast<fmi2Integer>(std::lround(value))};
        c.slave().setInteger(vr, v);
        break;
      }
      case VariableType::Boolean: {
        const fmi2Boolean v[] = {value != 0.0 ? fmi2True : fmi2False};
        c.slave().setBoolean(vr, v);
        break;
      }
      case VariableType::String: break;
    }
  });
}

double Coupling::transformed(const std::size_t connection) {
  const Connection& c = system_.connections()[connection];
  const double v = read(c.source);
  return c.source.variable->type == VariableType::Real ? c.factor * v + c.offset : v;
}

double Coupling::scaledError(const std::size_t connection, const double value, const double reference) const {
  const double scale = absoluteTolerance_[connection] + settings_.tolerance * std::max(std::abs(value), std::abs(reference));
  return std::abs(value - reference) / scale;
}

void Coupling::setTime(const double time) {
  for (std::size_t i = 0; i < system_.size(); ++i) system_.component(i).setTime(time);
}

void Coupling::loopFailed(const std::size_t connection, const double time, const double error) const {
  std::string cycle = system_.connections()[connection].name;
  for (const AlgebraicLoop& loop : graph_.loops) {
    if (std::find(loop.connections.begin(), loop.connections.end(), connection) != loop.connections.end()) {
      cycle = loop.cycle;
    }
  }
  throw Error("the algebraic loop " + cycle + " did not converge in " + std::to_string(settings_.maxLoopIterations) +
              " iterations at t = " + formatDouble(time) + " (" + system_.connections()[connection].name +
              " still changes by " + formatDouble(error) +
              " tolerances): fixed-point iteration needs a loop gain below 1; try --max-loop-iterations");
}

void Coupling::initialize(const double startTime, const double stopTime) {
  setTime(startTime);
  for (std::size_t i = 0; i < system_.size(); ++i) {
    Component& c = system_.component(i);
    c.call([&] { c.slave().setupExperiment(c.description().defaultExperiment.tolerance, startTime, stopTime); });
  }
  for (const ComponentStartValue& sv : system_.startValues()) {
    Component& c = system_.component(sv.port.component);
    c.call([&] { setValue(c.slave(), *sv.port.variable, sv.value); });
  }
  for (std::size_t i = 0; i < system_.size(); ++i) {
    Component& c = system_.component(i);
    c.call([&] { c.slave().enterInitializationMode(); });
  }
  evaluate(startTime);
  for (std::size_t i = 0; i < system_.size(); ++i) {
    Component& c = system_.component(i);
    c.call([&] { c.slave().exitInitializationMode(); });
  }
  evaluate(startTime);
}

void Coupling::evaluate(const double time) {
  setTime(time);
  const auto& connections = system_.connections();
  for (const EvaluationBlock& block : graph_.evaluation) {
    for (int pass = 1;; ++pass) {
      if (block.loop) ++counters_.loopIterations;
      double worst = 0.0;
      std::size_t worstConnection = block.connections.front();
      for (const std::size_t k : block.connections) {
        const double v = transformed(k);
        const double e = scaledError(k, v, values_[k]);
        if (e > worst) {
          worst = e;
          worstConnection = k;
        }
        values_[k] = v;
        write(connections[k].destination, v);
      }
      if (!block.loop || worst <= 1.0) break;
      if (pass >= settings_.maxLoopIterations) loopFailed(worstConnection, time, worst);
    }
  }
}

bool Coupling::stepUnit(const StepUnit& unit, const double time, const double step, CouplingCounters& counters) {
  if (!unit.loop) {
    for (const std::size_t c : unit.components) {
      if (system_.component(c).doStep(time, step) == StepResult::terminated) return false;
    }
    return true;
  }
  // Fixed-point iteration over the step: the loop's inputs are held at a guess, the units
  // step, and the step is redone from the saved states with the outputs it produced until
  // guess and outputs agree within the tolerance.
  const auto& connections = system_.connections();
  FmuStates states(system_, unit.components);
  std::vector<double> next(unit.internalConnections.size());
  for (int iteration = 1;; ++iteration) {
    ++counters.loopIterations;
    for (const std::size_t c : unit.components) {
      if (system_.component(c).doStep(time, step) == StepResult::terminated) return false;
    }
    double worst = 0.0;
    std::size_t worstConnection = unit.internalConnections.front();
    for (std::size_t i = 0; i < next.size(); ++i) {
      const std::size_t k = unit.internalConnections[i];
      next[i] = transformed(k);
      const double e = scaledError(k, next[i], values_[k]);
      if (e > worst) {
        worst = e;
        worstConnection = k;
      }
    }
    if (worst <= 1.0) return true;
    if (iteration >= settings_.maxLoopIterations) loopFailed(worstConnection, time, worst);
    states.restore();
    ++counters.rollbacks;
    // The loop's inputs from outside again (an FMU state need not hold the inputs), then the
    // loop's own from this iteration.
    for (std::size_t k = 0; k < connections.size(); ++k) {
      const std::size_t destination = connections[k].destination.component;
      if (std::find(unit.components.begin(), unit.components.end(), destination) != unit.components.end())
        write(connections[k].destination, values_[k]);
    }
    for (std::size_t i = 0; i < next.size(); ++i) {
      const std::size_t k = unit.internalConnections[i];
      values_[k] = next[i];
      write(connections[k].destination, next[i]);
    }
  }
}

bool Coupling::stepJacobi(const double time, const double step) {
  setTime(time);
  const std::size_t n = graph_.units.size();
  // One slot per unit: the threads never share a counter (std::vector<bool> packs bits).
  std::vector<CouplingCounters> counters(n);
  std::vector<char> running(n, 0);
  pool_.run(n, [&](const std::size_t u) { running[u] = stepUnit(graph_.units[u], time, step, counters[u]) ? 1 : 0; });
  bool all = true;
  for (std::size_t u = 0; u < n; ++u) {
    counters_.rollbacks += counters[u].rollbacks;
    counters_.loopIterations += counters[u].loopIterations;
    all = all && running[u] != 0;
  }
  return all;
}

bool Coupling::stepGaussSeidel(const double time, const double step) {
  setTime(time);
  const auto& connections = system_.connections();
  std::vector<bool> stepped(graph_.units.size(), false);
  for (std::size_t u = 0; u < graph_.units.size(); ++u) {
    for (std::size_t k = 0; k < connections.size(); ++k) {
      const Connection& c = connections[k];
      if (graph_.unitOf[c.destination.component] != u || !stepped[graph_.unitOf[c.source.component]]) continue;
      values_[k] = transformed(k);
      write(c.destination, values_[k]);
    }
    if (!stepUnit(graph_.units[u], time, step, counters_)) return false;
    stepped[u] = true;
  }
  return true;
}

void Coupling::terminate() {
  for (std::size_t i = 0; i < system_.size(); ++i) {
    Component& c = system_.component(i);
    c.call([&] { c.slave().terminate(); });
  }
}

}  // namespace fmumaster
