// The FMI 2.0 co-simulation state machine (section 4.2.4) as bit flags, and for each
// fmi2 function the set of states in which a call is legal (as in the Reference FMUs).
#pragma once

#include <string_view>

namespace gp::fmi2 {

enum class State : unsigned {
  instantiated = 1u << 0,
  initializationMode = 1u << 1,
  stepComplete = 1u << 2,
  stepFailed = 1u << 3,  // fmi2DoStep returned fmi2Discard
  terminated = 1u << 4,
  error = 1u << 5,
  fatal = 1u << 6,
};

using StateMask = unsigned;

constexpr StateMask operator|(State a, State b) {
  return static_cast<StateMask>(a) | static_cast<StateMask>(b);
}
constexpr StateMask operator|(StateMask a, State b) { return a | static_cast<StateMask>(b); }
constexpr bool contains(StateMask mask, State s) {
  return (mask & static_cast<StateMask>(s)) != 0;
}

std::string_view toString(State state);

namespace masks {
using enum State;
// Everything but fatal: where the instance can still answer.
constexpr StateMask notFatal =
    instantiated | initializationMode | stepComplete | stepFailed | terminated | error;
constexpr StateMask setDebugLogging = notFatal;
constexpr StateMask reset = notFatal;
constexpr StateMask setupExperiment = static_cast<StateMask>(instantiated);
constexpr StateMask enterInitializationMode = static_cast<StateMask>(instantiated);
constexpr StateMask exitInitializationMode = static_cast<StateMask>(initializationMode);
constexpr StateMask terminate = stepComplete | stepFailed;
constexpr StateMask get = initializationMode | stepComplete | stepFailed | terminated | error;
constexpr StateMask set = instantiated | initializationMode | stepComplete;
constexpr StateMask doStep = static_cast<StateMask>(stepComplete);
constexpr StateMask status = stepComplete | stepFailed | terminated;
}  // namespace masks

}  // namespace gp::fmi2
