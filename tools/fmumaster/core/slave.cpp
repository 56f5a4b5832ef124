#include "core/slave.hpp"

#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>

#include "core/error.hpp"

namespace fmumaster {
namespace {

// The FMI logger is a C variadic function: format the message with vsnprintf, sizing
// the buffer with a first pass on a copy of the argument list.
std::string vformat(const char* format, va_list args) {
  if (format == nullptr) return {};
  va_list copy;
  va_copy(copy, args);
  const int size = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  if (size < 0) return format;
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  std::vsnprintf(text.data(), text.size(), format, args);
  text.resize(static_cast<std::size_t>(size));
  return text;
}

void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
            fmi2String message, ...) {
  if (env == nullptr) return;
  va_list args;
  va_start(args, message);
  std::string text = vformat(message, args);
  va_end(args);
  // An exception must not unwind through the FMU's C frames.
  try {
    auto& state = *static_cast<Slave::LogState*>(env);
    if (status == fmi2Warning && state.warnings != nullptr) ++*state.warnings;
    state.last = text;
    if (state.sink) state.sink({instance != nullptr ? instance : "", status, category != nullptr ? category : "", text});
  } catch (...) {
  }
}

std::string number(const double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

template <typename T>
std::string list(std::span<const T> values) {
  std::string text = "{";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ", ";
    if constexpr (std::is_floating_point_v<T>) {
      text += number(values[i]);
    } else {
      text += std::to_string(values[i]);
    }
  }
  return text + "}";
}

std::string strings(const std::vector<std::string>& values) {
  std::string text = "{";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i > 0 ? ", \"" : "\"") + values[i] + "\"";
  return text + "}";
}

const char* boolName(const bool value) { return value ? "fmi2True" : "fmi2False"; }

// A function of an undeclared capability may be missing (Fmi2Library records it): refuse the
// call instead of jumping through a null pointer.
template <typename F>
void requireFunction(const char* function, F* pointer) {
  if (pointer == nullptr) throw Error(std::string("the FMU does not export ") + function);
}

void requireSameSize(const char* function, const std::size_t a, const std::size_t b) {
  if (a != b) throw Error(std::string(function) + ": value references and values differ in count");
}

}  // namespace

template <typename Args>
void Slave::check(const char* function, const fmi2Status status, Args&& describeArguments) {
  if (options_.callSink) options_.callSink(std::string(function) + "(" + describeArguments() + ") -> " + statusName(status));
  if (status == fmi2OK) return;
  if (status == fmi2Warning) {
    ++warnings_;
    return;
  }
  if (status == fmi2Fatal) fatal_ = true;
  throw FmuError(function, status, log_.last);
}

Slave::Slave(const Fmu& fmu, SlaveOptions options)
    : description_(fmu.description()),
      options_(std::move(options)),
      library_(fmu.binary(), fmu.description().coSimulation) {
  log_.sink = options_.logSink;
  log_.warnings = &warnings_;
  callbacks_.logger = logger;
  // Wrapped: the address of a standard library function is not portable C++.
  callbacks_.allocateMemory = [](const std::size_t n, const std::size_t size) { return std::calloc(n, size); };
  callbacks_.freeMemory = [](void* p) { std::free(p); };
  callbacks_.componentEnvironment = &log_;
  const std::string uri = options_.resourceUri.value_or(fmu.resourceUri());
  const std::string guid = options_.guid.value_or(description_.guid);
  component_ = library_.api().instantiate(options_.instanceName.c_str(), fmi2CoSimulation, guid.c_str(), uri.c_str(),
                                          &callbacks_, options_.visible ? fmi2True : fmi2False,
                                          options_.loggingOn ? fmi2True : fmi2False);
  const auto args = [&] {
    return "\"" + options_.instanceName + "\", fmi2CoSimulation, \"" + guid + "\", \"" + uri +
           "\", callbacks, " + boolName(options_.visible) + ", " + boolName(options_.loggingOn);
  };
  if (options_.callSink) options_.callSink("fmi2Instantiate(" + args() + ") -> " + (component_ ? "instance" : "NULL"));
  if (component_ == nullptr) throw FmuError("fmi2Instantiate", fmi2Error, log_.last);
}

Slave::~Slave() {
  // After fmi2Fatal the spec allows no further call, not even fmi2FreeInstance.
  if (component_ == nullptr || fatal_) return;
  library_.api().freeInstance(component_);
  if (options_.callSink) options_.callSink("fmi2FreeInstance()");
}

void Slave::setDebugLogging(const bool loggingOn, const std::vector<std::string>& categories) {
  std::vector<fmi2String> names;
  for (const auto& c : categories) names.push_back(c.c_str());
  check("fmi2SetDebugLogging",
        library_.api().setDebugLogging(component_, loggingOn ? fmi2True : fmi2False, names.size(), names.data()),
        [&] { return std::string(boolName(loggingOn)) + ", " + std::to_string(names.size()) + ", " + strings(categories); });
}

void Slave::setupExperiment(const std::optional<double> tolerance, const double startTime,
                            const std::optional<double> stopTime) {
  check("fmi2SetupExperiment",
        library_.api().setupExperiment(component_, tolerance ? fmi2True : fmi2False, tolerance.value_or(0.0), startTime,
                                       stopTime ? fmi2True : fmi2False, stopTime.value_or(0.0)),
        [&] {
          return std::string(boolName(tolerance.has_value())) + ", " + number(tolerance.value_or(0.0)) + ", " +
                 number(startTime) + ", " + boolName(stopTime.has_value()) + ", " + number(stopTime.value_or(0.0));
        });
}

void Slave::enterInitializationMode() {
  check("fmi2EnterInitializationMode", library_.api().enterInitializationMode(component_), [] { return std::string(); });
}

void Slave::exitInitializationMode() {
  check("fmi2ExitInitializationMode", library_.api().exitInitializationMode(component_), [] { return std::string(); });
}

StepResult Slave::doStep(const double currentTime, const double stepSize, const bool noSetPrior) {
  const fmi2Status status = library_.api().doStep(component_, currentTime, stepSize, noSetPrior ? fmi2True : fmi2False);
  const auto args = [&] { return number(currentTime) + ", " + number(stepSize) + ", " + boolName(noSetPrior); };
  if (status == fmi2Discard && library_.api().getBooleanStatus != nullptr) {
    if (options_.callSink) options_.callSink("fmi2DoStep(" + args() + ") -> fmi2Discard");
    fmi2Boolean terminated = fmi2False;
    const fmi2Status s = library_.api().getBooleanStatus(component_, fmi2Terminated, &terminated);
    check("fmi2GetBooleanStatus", s, [&] { return "fmi2Terminated, " + std::string(boolName(terminated != 0)); });
    if (terminated != fmi2False) return StepResult::terminated;
    throw FmuError("fmi2DoStep", status, log_.last);
  }
  check("fmi2DoStep", status, args);
  return StepResult::ok;
}

void Slave::terminate() { check("fmi2Terminate", library_.api().terminate(component_), [] { return std::string(); }); }

void Slave::reset() { check("fmi2Reset", library_.api().reset(component_), [] { return std::string(); }); }

void Slave::getReal(std::span<const fmi2ValueReference> vr, std::span<fmi2Real> values) {
  requireSameSize("fmi2GetReal", vr.size(), values.size());
  check("fmi2GetReal", library_.api().getReal(component_, vr.data(), vr.size(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + list(std::span<const fmi2Real>(values)); });
}

void Slave::getInteger(std::span<const fmi2ValueReference> vr, std::span<fmi2Integer> values) {
  requireSameSize("fmi2GetInteger", vr.size(), values.size());
  check("fmi2GetInteger", library_.api().getInteger(component_, vr.data(), vr.size(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + list(std::span<const fmi2Integer>(values)); });
}

void Slave::getBoolean(std::span<const fmi2ValueReference> vr, std::span<fmi2Boolean> values) {
  requireSameSize("fmi2GetBoolean", vr.size(), values.size());
  check("fmi2GetBoolean", library_.api().getBoolean(component_, vr.data(), vr.size(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + list(std::span<const fmi2Boolean>(values)); });
}

std::vector<std::string> Slave::getString(std::span<const fmi2ValueReference> vr) {
  std::vector<fmi2String> raw(vr.size(), nullptr);
  const fmi2Status status = library_.api().getString(component_, vr.data(), vr.size(), raw.data());
  // Copy at once: the FMU may reuse its buffers on the next call.
  std::vector<std::string> values;
  for (const fmi2String s : raw) values.emplace_back(s != nullptr ? s : "");
  check("fmi2GetString", status, [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + strings(values); });
  return values;
}

void Slave::setReal(std::span<const fmi2ValueReference> vr, std::span<const fmi2Real> values) {
  requireSameSize("fmi2SetReal", vr.size(), values.size());
  check("fmi2SetReal", library_.api().setReal(component_, vr.data(), vr.size(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + list(values); });
}

void Slave::setInteger(std::span<const fmi2ValueReference> vr, std::span<const fmi2Integer> values) {
  requireSameSize("fmi2SetInteger", vr.size(), values.size());
  check("fmi2SetInteger", library_.api().setInteger(component_, vr.data(), vr.size(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + list(values); });
}

void Slave::setBoolean(std::span<const fmi2ValueReference> vr, std::span<const fmi2Boolean> values) {
  requireSameSize("fmi2SetBoolean", vr.size(), values.size());
  check("fmi2SetBoolean", library_.api().setBoolean(component_, vr.data(), vr.size(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + list(values); });
}

void Slave::setString(std::span<const fmi2ValueReference> vr, const std::vector<std::string>& values) {
  requireSameSize("fmi2SetString", vr.size(), values.size());
  std::vector<fmi2String> raw;
  for (const auto& v : values) raw.push_back(v.c_str());
  check("fmi2SetString", library_.api().setString(component_, vr.data(), vr.size(), raw.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", " + strings(values); });
}

void Slave::getFMUstate(fmi2FMUstate& state) {
  if (state != nullptr) throw Error("fmi2GetFMUstate: the state to fill must be a new one (null)");
  requireFunction("fmi2GetFMUstate", library_.api().getFMUstate);
  check("fmi2GetFMUstate", library_.api().getFMUstate(component_, &state), [] { return std::string("&state"); });
}

void Slave::setFMUstate(fmi2FMUstate state) {
  requireFunction("fmi2SetFMUstate", library_.api().setFMUstate);
  check("fmi2SetFMUstate", library_.api().setFMUstate(component_, state), [] { return std::string("state"); });
}

void Slave::freeFMUstate(fmi2FMUstate& state) noexcept {
  // Called from destructors: a failure to free cannot be reported, and after fmi2Fatal no
  // call is allowed at all.
  if (state == nullptr || fatal_ || library_.api().freeFMUstate == nullptr) return;
  const fmi2Status status = library_.api().freeFMUstate(component_, &state);
  if (options_.callSink) options_.callSink(std::string("fmi2FreeFMUstate(&state) -> ") + statusName(status));
  state = nullptr;
}

void Slave::setRealInputDerivatives(std::span<const fmi2ValueReference> vr, std::span<const fmi2Real> values) {
  requireSameSize("fmi2SetRealInputDerivatives", vr.size(), values.size());
  requireFunction("fmi2SetRealInputDerivatives", library_.api().setRealInputDerivatives);
  const std::vector<fmi2Integer> order(vr.size(), 1);
  check("fmi2SetRealInputDerivatives",
        library_.api().setRealInputDerivatives(component_, vr.data(), vr.size(), order.data(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", order 1, " + list(values); });
}

void Slave::getRealOutputDerivatives(std::span<const fmi2ValueReference> vr, std::span<fmi2Real> values) {
  requireSameSize("fmi2GetRealOutputDerivatives", vr.size(), values.size());
  requireFunction("fmi2GetRealOutputDerivatives", library_.api().getRealOutputDerivatives);
  const std::vector<fmi2Integer> order(vr.size(), 1);
  check("fmi2GetRealOutputDerivatives",
        library_.api().getRealOutputDerivatives(component_, vr.data(), vr.size(), order.data(), values.data()),
        [&] { return list(vr) + ", " + std::to_string(vr.size()) + ", order 1, " + list(std::span<const fmi2Real>(values)); });
}

}  // namespace fmumaster
