#include "core/cosim.hpp"

#include <chrono>
#include <cmath>

#include "core/algorithm.hpp"
#include "core/coupling.hpp"
#include "core/cosim_adaptive.hpp"
#include "core/error.hpp"
#include "core/recorder.hpp"

namespace fmumaster {

const char* toString(const CosimAlgorithm algorithm) noexcept {
  switch (algorithm) {
    case CosimAlgorithm::jacobi: return "jacobi";
    case CosimAlgorithm::gaussSeidel: return "gauss-seidel";
    case CosimAlgorithm::adaptive: return "adaptive";
  }
  return "?";
}

namespace {

std::string fmuOf(const System& system, const std::size_t c) {
  return "component \"" + system.component(c).name() + "\" (" + system.component(c).fmu().file().filename().string() +
         ")";
}

void requirePositive(const double value, const char* what) {
  if (!std::isfinite(value) || !(value > 0.0)) throw Error(std::string(what) + " " + formatDouble(value) + " must be a positive number");
}

void runFixedStep(Coupling& coupling, const CosimSettings& settings, const std::vector<CosimObserver*>& observers,
                  CosimStats& stats) {
  const CommunicationGrid grid(settings.startTime, settings.stopTime, settings.stepSize);
  for (std::int64_t i = 0; i < grid.stepCount(); ++i) {
    const double t = grid.time(i), h = grid.stepSize(i), next = grid.time(i + 1);
    const bool running = settings.algorithm == CosimAlgorithm::jacobi ? coupling.stepJacobi(t, h)
                                                                       : coupling.stepGaussSeidel(t, h);
    if (!running) {
      stats.terminatedByFmu = true;
      return;
    }
    coupling.evaluate(next);
    ++stats.steps;
    stats.endTime = next;
    stats.smallestStep = stats.steps == 1 ? h : std::min(stats.smallestStep, h);
    stats.largestStep = std::max(stats.largestStep, h);
    for (CosimObserver* o : observers) o->communicationPoint(next);
  }
}

}  // namespace

void checkCosimulation(const System& system, const SystemGraph& graph, const CosimSettings& settings) {
  if (!std::isfinite(settings.startTime) || !std::isfinite(settings.stopTime)) throw Error("start and stop time must be finite");
  if (!(settings.stopTime > settings.startTime)) {
    throw Error("stop time " + formatDouble(settings.stopTime) + " must be greater than start time " +
                formatDouble(settings.startTime));
  }
  requirePositive(settings.stepSize, "the communication step");
  requirePositive(settings.tolerance, "the tolerance");
  if (settings.minStep != 0.0) requirePositive(settings.minStep, "the minimum step");
  if (settings.maxStep != 0.0) requirePositive(settings.maxStep, "the maximum step");
  if (settings.maxLoopIterations < 1) throw Error("the maximum number of loop iterations must be at least 1");
  if (!graph.loops.empty() && !settings.solveLoops) {
    std::string text = "the system has " + std::to_string(graph.loops.size()) + " algebraic loop" +
                       (graph.loops.size() > 1 ? "s" : "") + ":";
    for (const AlgebraicLoop& loop : graph.loops) text += "\n  " + loop.cycle;
    throw Error(text + "\n(outputs that depend directly on inputs, by the FMUs' ModelStructure, in a cycle); "
                       "solve them per step with --solve-loops, or break the cycle");
  }
  for (const AlgebraicLoop& loop : graph.loops) {
    for (const std::size_t c : loop.components) {
      if (!system.component(c).capabilities().canGetAndSetFMUstate) {
        throw Error("--solve-loops: the algebraic loop " + loop.cycle + " is solved by redoing steps, which needs "
                    "fmi2GetFMUstate/fmi2SetFMUstate of every FMU in it, and " + fmuOf(system, c) +
                    " does not declare canGetAndSetFMUstate");
      }
    }
  }
  const bool adaptive = settings.algorithm == CosimAlgorithm::adaptive;
  if (settings.replay && !adaptive) throw Error("a step sequence is replayed by the adaptive algorithm only");
  const CommunicationGrid grid(settings.startTime, settings.stopTime, settings.stepSize);
  for (std::size_t c = 0; c < system.size(); ++c) {
    const CoSimulationInfo& cs = system.component(c).capabilities();
    if (adaptive && !cs.canGetAndSetFMUstate) {
      throw Error("--algorithm adaptive rolls rejected steps back with fmi2GetFMUstate/fmi2SetFMUstate, and " +
                  fmuOf(system, c) + " does not declare canGetAndSetFMUstate (use jacobi or gauss-seidel)");
    }
    if (adaptive && !cs.canHandleVariableCommunicationStepSize) {
      throw Error("--algorithm adaptive varies the step, and " + fmuOf(system, c) +
                  " does not declare canHandleVariableCommunicationStepSize");
    }
    if (!adaptive && grid.hasShortLastStep() && !cs.canHandleVariableCommunicationStepSize) {
      throw Error("the step " + formatDouble(settings.stepSize) + " does not divide the time span " +
                  formatDouble(settings.stopTime - settings.startTime) + " and " + fmuOf(system, c) +
                  " cannot vary its communication step size");
    }
  }
}

CosimStats runCosimulation(System& system, const SystemGraph& graph, const CosimSettings& settings,
                           const std::vector<CosimObserver*>& observers, std::vector<AcceptedStep>* stepLog) {
  checkCosimulation(system, graph, settings);
  const auto start = std::chrono::steady_clock::now();
  Coupling coupling(system, graph, {settings.tolerance, settings.maxLoopIterations, settings.threads});
  CosimStats stats;
  stats.endTime = settings.startTime;
  coupling.initialize(settings.startTime, settings.stopTime);
  for (CosimObserver* o : observers) o->communicationPoint(settings.startTime);
  if (settings.algorithm == CosimAlgorithm::adaptive) {
    runAdaptive(coupling, settings, observers, stats, stepLog);
  } else {
    runFixedStep(coupling, settings, observers, stats);
  }
  coupling.terminate();
  for (CosimObserver* o : observers) o->finished(stats.endTime);
  stats.rollbacks += coupling.counters().rollbacks;
  stats.loopIterations = coupling.counters().loopIterations;
  stats.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace fmumaster
