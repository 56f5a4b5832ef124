// Adaptive communication steps for Jacobi coupling, controlled by the coupling error.
//
// Every receiver assumes its inputs over a step: held at u(t_k), or, for an FMU that can
// interpolate its inputs, extrapolated u(t_k) + s h with the slope s from the source's
// output derivative at t_k (maxOutputDerivativeOrder >= 1) or from the last two accepted
// values. At t_k + h each connection's new value is compared with the assumed one, in units
// of the tolerance (|new - assumed| / (rtol nominal + rtol max(|new|, |assumed|))); the max
// over the continuous Real connections is the step's error. A step with error > 1 is
// rolled back (fmi2SetFMUstate of every FMU to its state at t_k) and redone smaller; after
// an accepted step the next grows. The controller is the standard one (Hairer, Norsett,
// Wanner, "Solving ODEs I", sec. II.4) per connection, with the order of its estimate: a held
// input's error grows as h (exponent 1), an extrapolated one's as h^2 (exponent 1/2):
// h_new = h min(facMax, max(facMin, safety min_k (1/err_k)^(1/q_k))), no growth right after a
// rejection.
// Extrapolation uses accepted values only: slopes are taken at t_k before the first attempt
// and the history advances at acceptance.
#include "core/cosim_adaptive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"
#include "core/fmu_states.hpp"
#include "core/recorder.hpp"

namespace fmumaster {
namespace {

constexpr double kSafety = 0.9;
constexpr double kFacMin = 0.2;
constexpr double kFacMax = 2.0;

struct ConnectionRole {
  bool estimated = false;     // enters the error: a continuous Real not iterated in a loop unit
  bool interpolated = false;  // the receiver gets an input derivative
  bool sourceDerivative = false;
};

std::vector<ConnectionRole> rolesOf(Coupling& coupling) {
  System& system = coupling.system();
  const auto& connections = system.connections();
  std::vector<bool> inLoopUnit(connections.size(), false);
  for (const StepUnit& u : coupling.graph().units) {
    for (const std::size_t k : u.internalConnections) inLoopUnit[k] = true;
  }
  std::vector<ConnectionRole> roles(connections.size());
  for (std::size_t k = 0; k < connections.size(); ++k) {
    const Connection& c = connections[k];
    const bool continuous = c.source.variable->type == VariableType::Real &&
                            c.source.variable->variability == Variability::continuous;
    roles[k].estimated = continuous && !inLoopUnit[k];
    roles[k].interpolated = roles[k].estimated && system.component(c.destination.component).capabilities().canInterpolateInputs &&
                            c.destination.variable->variability == Variability::continuous;
    roles[k].sourceDerivative = system.component(c.source.component).capabilities().maxOutputDerivativeOrder >= 1;
  }
  return roles;
}

// The accepted values at the last two communication points, for slopes.
struct History {
  bool hasPrevious = false;
  double previousTime = 0.0;
  std::vector<double> previous;
};

std::vector<double> slopesAt(Coupling& coupling, const std::vector<ConnectionRole>& roles, const History& history,
                             const double time) {
  System& system = coupling.system();
  const auto& connections = system.connections();
  std::vector<double> slopes(connections.size(), 0.0);
  for (std::size_t k = 0; k < connections.size(); ++k) {
    if (!roles[k].interpolated) continue;
    const Connection& c = connections[k];
    if (roles[k].sourceDerivative) {
      Component& source = system.component(c.source.component);
      const fmi2ValueReference vr[] = {c.source.variable->valueReference};
      fmi2Real d[1] = {};
      source.call([&] { source.slave().getRealOutputDerivatives(vr, d); });
      slopes[k] = c.factor * d[0];
    } else if (history.hasPrevious) {
      slopes[k] = (coupling.values()[k] - history.previous[k]) / (time - history.previousTime);
    }
  }
  return slopes;
}

void setInputDerivatives(Coupling& coupling, const std::vector<ConnectionRole>& roles, const std::vector<double>& slopes) {
  System& system = coupling.system();
  const auto& connections = system.connections();
  std::map<std::size_t, std::pair<std::vector<fmi2ValueReference>, std::vector<fmi2Real>>> perComponent;
  for (std::size_t k = 0; k < connections.size(); ++k) {
    if (!roles[k].interpolated) continue;
    auto& [vrs, values] = perComponent[connections[k].destination.component];
    vrs.push_back(connections[k].destination.variable->valueReference);
    values.push_back(slopes[k]);
  }
  for (auto& [index, data] : perComponent) {
    Component& c = system.component(index);
    c.call([&] { c.slave().setRealInputDerivatives(data.first, data.second); });
  }
}

// The step's error in tolerances (how far each connection's new value lies from the one
// its receiver assumed; the largest decides acceptance) and the step factor each
// connection's error asks for, (1/err)^(1/q) with q its estimate's order (the smallest wins).
struct CouplingError {
  double worst = 0.0;
  double factor = std::numeric_limits<double>::infinity();
};

CouplingError couplingError(Coupling& coupling, const std::vector<ConnectionRole>& roles,
                            const std::vector<double>& before, const std::vector<double>& slopes, const double step) {
  CouplingError e;
  for (std::size_t k = 0; k < roles.size(); ++k) {
    if (!roles[k].estimated) continue;
    const double assumed = before[k] + (roles[k].interpolated ? slopes[k] * step : 0.0);
    const double error = coupling.scaledError(k, coupling.values()[k], assumed);
    e.worst = std::max(e.worst, error);
    if (error > 0.0) e.factor = std::min(e.factor, std::pow(1.0 / error, roles[k].interpolated ? 0.5 : 1.0));
  }
  return e;
}

std::vector<std::size_t> allComponents(const System& system) {
  std::vector<std::size_t> all(system.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return all;
}

[[noreturn]] void sequenceMismatch(const std::size_t index, const double logged, const double actual) {
  throw Error("the step sequence does not fit this run: step " + std::to_string(index + 1) + " starts at t = " +
              formatDouble(logged) + " in the log but at t = " + formatDouble(actual) +
              " here (another start time, or a log of another run?)");
}

}  // namespace

void runAdaptive(Coupling& coupling, const CosimSettings& settings, const std::vector<CosimObserver*>& observers,
                 CosimStats& stats, std::vector<AcceptedStep>* stepLog) {
  System& system = coupling.system();
  const double span = settings.stopTime - settings.startTime;
  const double minStep = settings.minStep > 0.0 ? settings.minStep : 1e-6 * span;
  const double maxStep = settings.maxStep > 0.0 ? settings.maxStep : 0.1 * span;
  if (minStep > maxStep) throw Error("the minimum step " + formatDouble(minStep) + " exceeds the maximum step " + formatDouble(maxStep));
  const std::vector<AcceptedStep>* replay = settings.replay ? &*settings.replay : nullptr;
  if (replay != nullptr && replay->empty()) throw Error("the step sequence is empty");
  const std::vector<ConnectionRole> roles = rolesOf(coupling);
  const std::vector<std::size_t> everyone = allComponents(system);
  History history;
  double t = settings.startTime;
  double proposal = std::clamp(settings.stepSize, minStep, maxStep);
  for (std::size_t index = 0; replay != nullptr ? index < replay->size() : t < settings.stopTime; ++index) {
    if (replay != nullptr && (*replay)[index].time != t) sequenceMismatch(index, (*replay)[index].time, t);
    const std::vector<double> slopes = slopesAt(coupling, roles, history, t);
    const std::vector<double> before = coupling.values();
    FmuStates states(system, everyone);
    int rejected = 0;
    if (replay != nullptr) {
      // The same calls as the run that logged the step, minus its rejected attempts.
      for (int r = 0; r < (*replay)[index].rejected; ++r) {
        states.restore();
        coupling.restoreValues(before);
      }
      rejected = (*replay)[index].rejected;
    }
    double h = replay != nullptr ? (*replay)[index].step : proposal;
    if (replay != nullptr) {
      const bool lastEntry = index + 1 == replay->size();
      if (lastEntry ? std::abs(t + h - settings.stopTime) > 1e-9 * span : t + h >= settings.stopTime) {
        throw Error("the step sequence " + std::string(lastEntry ? "ends" : "passes the stop time") + " at t = " +
                    formatDouble(t + h) + ", the stop time is " + formatDouble(settings.stopTime));
      }
    }
    CouplingError error;
    bool last = false;
    for (;;) {
      last = replay != nullptr ? index + 1 == replay->size() : settings.stopTime - t <= std::min(1.01 * h, maxStep);
      if (last && replay == nullptr) h = settings.stopTime - t;
      setInputDerivatives(coupling, roles, slopes);
      bool running = true;
      try {
        running = coupling.stepJacobi(t, h);
      } catch (const ComponentError& e) {
        // An FMU that could not complete the step (fmi2Discard, e.g. its integrator failed)
        // keeps its state before the step: roll everyone back and try a quarter of the step,
        // down to the minimum step. Not in a replay: it never logged such an attempt.
        if (replay != nullptr || e.function() != "fmi2DoStep" || e.status() != fmi2Discard) throw;
        if (h <= minStep) {
          throw Error(std::string(e.what()) + " (rolled back and retried " + std::to_string(rejected) +
                      " times down to the minimum step " + formatDouble(minStep) + " s)");
        }
        ++rejected;
        ++stats.rejectedSteps;
        ++stats.rollbacks;
        states.restore();
        coupling.restoreValues(before);
        h = std::max(minStep, 0.25 * h);
        continue;
      }
      if (!running) {
        stats.terminatedByFmu = true;
        return;
      }
      const double next = last ? settings.stopTime : t + h;
      coupling.evaluate(next);
      if (replay != nullptr) break;
      error = couplingError(coupling, roles, before, slopes, h);
      if (error.worst <= 1.0) break;
      if (h <= minStep) {
        ++stats.forcedSteps;
        break;
      }
      ++rejected;
      ++stats.rejectedSteps;
      ++stats.rollbacks;
      states.restore();
      coupling.restoreValues(before);
      h = std::max(minStep, h * std::max(kFacMin, kSafety * error.factor));
    }
    if (stepLog != nullptr) stepLog->push_back({t, h, rejected});
    history.hasPrevious = true;
    history.previousTime = t;
    history.previous = before;
    t = last ? settings.stopTime : t + h;
    ++stats.steps;
    stats.endTime = t;
    stats.smallestStep = stats.steps == 1 ? h : std::min(stats.smallestStep, h);
    stats.largestStep = std::max(stats.largestStep, h);
    for (CosimObserver* o : observers) o->communicationPoint(t);
    double factor = std::isinf(error.factor) ? kFacMax : std::clamp(kSafety * error.factor, kFacMin, kFacMax);
    if (rejected > 0) factor = std::min(factor, 1.0);
    proposal = std::clamp(h * factor, minStep, maxStep);
  }
}

}  // namespace fmumaster
