// Master algorithms for a system of FMUs (libcosim and OMSimulator have the same three):
//   jacobi        every unit steps from the values at t_k (in parallel on --threads);
//   gauss-seidel  units in the graph's order, each taking the outputs at t_k+1 of those
//                 already stepped;
//   adaptive      Jacobi steps of variable size: the coupling error (each connection's new
//                 value against the one its receiver assumed, held or extrapolated) is kept
//                 within the tolerance, rejected steps are rolled back with FMU states.
// A replay (--step-sequence) runs the accepted steps of an adaptive run again without
// error control, with the same FMI calls minus the rejected attempts, and gives the same
// results bitwise.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/system.hpp"
#include "core/system_graph.hpp"

namespace fmumaster {

enum class CosimAlgorithm { jacobi, gaussSeidel, adaptive };
const char* toString(CosimAlgorithm algorithm) noexcept;

// One accepted step: it started at `time`, was `step` long and came after `rejected`
// attempts that were rolled back.
struct AcceptedStep {
  double time = 0.0;
  double step = 0.0;
  int rejected = 0;
};

struct CosimSettings {
  CosimAlgorithm algorithm = CosimAlgorithm::gaussSeidel;
  double startTime = 0.0;
  double stopTime = 1.0;
  double stepSize = 0.002;  // the communication step; adaptive: the first step
  double tolerance = 1e-4;  // relative; coupling error (adaptive) and algebraic loops
  double minStep = 0.0;     // adaptive; 0: 1e-6 of the time span
  double maxStep = 0.0;     // adaptive; 0: a tenth of the time span
  bool solveLoops = false;
  int maxLoopIterations = 100;
  unsigned threads = 1;
  std::optional<std::vector<AcceptedStep>> replay;  // adaptive without error control
};

struct CosimStats {
  std::int64_t steps = 0;             // accepted communication steps
  std::int64_t rejectedSteps = 0;     // adaptive attempts rolled back
  std::int64_t forcedSteps = 0;       // accepted at the minimum step above the tolerance
  std::int64_t rollbacks = 0;         // fmi2SetFMUstate rounds (rejected steps and loop iterations)
  std::int64_t loopIterations = 0;
  double smallestStep = 0.0, largestStep = 0.0;
  double endTime = 0.0;
  bool terminatedByFmu = false;
  double wallSeconds = 0.0;
};

// Sees the system after initialization and at every accepted communication point.
class CosimObserver {
 public:
  virtual ~CosimObserver() = default;
  virtual void communicationPoint(double time) = 0;
  virtual void finished(double /*time*/) {}
};

// Refuses, with a message naming the loop or the FMU, what the settings cannot run: an
// algebraic loop without solveLoops, a loop with an FMU that cannot get and set its state,
// adaptive steps with an FMU that cannot get and set its state or vary its step, a ragged
// last step for an FMU that cannot vary its step, and bad numbers.
void checkCosimulation(const System& system, const SystemGraph& graph, const CosimSettings& settings);

// Initializes the instantiated components, runs the algorithm to stopTime (or until an
// FMU ends the simulation) and terminates them. Adaptive: `stepLog` receives every
// accepted step.
CosimStats runCosimulation(System& system, const SystemGraph& graph, const CosimSettings& settings,
                           const std::vector<CosimObserver*>& observers, std::vector<AcceptedStep>* stepLog = nullptr);

}  // namespace fmumaster
