// The data exchange of a co-simulation: the value of every connection, set into its input
// after reading its output; the initialization of all components; stepping units of
// components, with algebraic loops solved by fixed-point iteration and rollback. The
// master algorithms (cosim.hpp) are built from these operations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/system.hpp"
#include "core/system_graph.hpp"
#include "core/worker_pool.hpp"

namespace fmumaster {

struct CouplingSettings {
  double tolerance = 1e-4;     // relative; absolute floor tolerance * nominal (1 when absent)
  int maxLoopIterations = 100;  // per loop and step (or communication point)
  unsigned threads = 1;         // for the units of a Jacobi step
};

struct CouplingCounters {
  std::int64_t rollbacks = 0;       // fmi2SetFMUstate of a loop unit to redo its step
  std::int64_t loopIterations = 0;  // steps of loop units, and passes over loops at communication points
};

class Coupling {
 public:
  Coupling(System& system, const SystemGraph& graph, const CouplingSettings& settings);

  System& system() noexcept { return system_; }
  const SystemGraph& graph() const noexcept { return graph_; }
  const CouplingSettings& settings() const noexcept { return settings_; }
  CouplingCounters& counters() noexcept { return counters_; }

  // setupExperiment, the start values, Initialization Mode with the connections evaluated,
  // then evaluated again after fmi2ExitInitializationMode (outputs may change there).
  void initialize(double startTime, double stopTime);
  // Sets every connection's input from its output, in the graph's order; loops are iterated
  // until the change is within the tolerance. The values are those at `time`.
  void evaluate(double time);
  // Every unit steps from the values now set (may run on threads). False when an FMU ended
  // the simulation (fmi2Discard with fmi2Terminated).
  bool stepJacobi(double time, double step);
  // Units in order; before a unit steps, its inputs from units already stepped are refreshed.
  bool stepGaussSeidel(double time, double step);
  void terminate();

  // Connection values: factor * output + offset, as last set into the input.
  const std::vector<double>& values() const noexcept { return values_; }
  // After a rollback: the values, and every input set to them again (an FMU state need not
  // hold the inputs that were set before it was taken).
  void restoreValues(const std::vector<double>& values);
  double transformed(std::size_t connection);  // reads the output now
  // Error of a value against a reference, in units of the tolerance (<= 1: within it).
  double scaledError(std::size_t connection, double value, double reference) const;

  double read(const Port& port);
  void write(const Port& port, double value);

 private:
  bool stepUnit(const StepUnit& unit, double time, double step, CouplingCounters& counters);
  void setTime(double time);
  [[noreturn]] void loopFailed(std::size_t connection, double time, double error) const;

  System& system_;
  const SystemGraph& graph_;
  CouplingSettings settings_;
  CouplingCounters counters_;
  std::vector<double> values_;
  std::vector<double> absoluteTolerance_;
  WorkerPool pool_;
};

}  // namespace fmumaster
