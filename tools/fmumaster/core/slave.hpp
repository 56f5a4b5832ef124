// One instance of an FMU (libcosim calls it a slave): owns the loaded library and the
// fmi2Component, checks the status of every call and turns failures into FmuError.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/fmi2_library.hpp"
#include "core/fmu.hpp"

namespace fmumaster {

struct LogMessage {
  std::string instance;
  fmi2Status status = fmi2OK;
  std::string category;
  std::string message;
};
using LogSink = std::function<void(const LogMessage&)>;
// Receives one line per FMI call, e.g. "fmi2DoStep(...) -> fmi2OK".
using CallSink = std::function<void(const std::string&)>;

struct SlaveOptions {
  std::string instanceName = "instance";
  bool loggingOn = false;
  bool visible = false;
  LogSink logSink;    // FMU log messages; may be empty
  CallSink callSink;  // --log-fmi-calls; empty: no call logging
  // Overrides for the checker, which also instantiates with a wrong GUID and with other
  // forms of the resource URI; unset: the description's guid and Fmu::resourceUri().
  std::optional<std::string> guid;
  std::optional<std::string> resourceUri;
};

enum class StepResult { ok, terminated };

class Slave {
 public:
  // Loads the binary and calls fmi2Instantiate. The Fmu must outlive the Slave.
  Slave(const Fmu& fmu, SlaveOptions options);
  ~Slave();  // fmi2FreeInstance (unless the FMU reported fmi2Fatal), then dlclose
  Slave(const Slave&) = delete;
  Slave& operator=(const Slave&) = delete;

  const ModelDescription& description() const noexcept { return description_; }
  const Fmi2Library& library() const noexcept { return library_; }
  fmi2Component component() const noexcept { return component_; }
  int warningCount() const noexcept { return warnings_; }
  const std::string& lastLogMessage() const noexcept { return log_.last; }

  void setDebugLogging(bool loggingOn, const std::vector<std::string>& categories);
  void setupExperiment(std::optional<double> tolerance, double startTime, std::optional<double> stopTime);
  void enterInitializationMode();
  void exitInitializationMode();
  // fmi2Discard with fmi2Terminated set means the FMU asks to end the simulation early.
  StepResult doStep(double currentTime, double stepSize, bool noSetFMUStatePriorToCurrentPoint = true);
  void terminate();
  void reset();

  void getReal(std::span<const fmi2ValueReference> vr, std::span<fmi2Real> values);
  void getInteger(std::span<const fmi2ValueReference> vr, std::span<fmi2Integer> values);
  void getBoolean(std::span<const fmi2ValueReference> vr, std::span<fmi2Boolean> values);
  std::vector<std::string> getString(std::span<const fmi2ValueReference> vr);
  void setReal(std::span<const fmi2ValueReference> vr, std::span<const fmi2Real> values);
  void setInteger(std::span<const fmi2ValueReference> vr, std::span<const fmi2Integer> values);
  void setBoolean(std::span<const fmi2ValueReference> vr, std::span<const fmi2Boolean> values);
  void setString(std::span<const fmi2ValueReference> vr, const std::vector<std::string>& values);

  // FMU state (canGetAndSetFMUstate): a master that rolls back takes a state and restores it.
  // getFMUstate allocates a new state (the pointer given must be null); free it with
  // freeFMUstate, which sets it back to null and does nothing after fmi2Fatal.
  void getFMUstate(fmi2FMUstate& state);
  void setFMUstate(fmi2FMUstate state);
  void freeFMUstate(fmi2FMUstate& state) noexcept;
  // First derivatives (order 1) of continuous Real inputs for the next step
  // (canInterpolateInputs) and of outputs at the current time (maxOutputDerivativeOrder >= 1).
  void setRealInputDerivatives(std::span<const fmi2ValueReference> vr, std::span<const fmi2Real> firstDerivatives);
  void getRealOutputDerivatives(std::span<const fmi2ValueReference> vr, std::span<fmi2Real> firstDerivatives);

  // Receives the FMU's log messages; public only because the C callback needs it.
  struct LogState {
    LogSink sink;
    std::string last;
    int* warnings = nullptr;
  };

 private:
  // Logs the call, counts warnings, throws FmuError for fmi2Discard and worse.
  template <typename Args>
  void check(const char* function, fmi2Status status, Args&& describeArguments);

  const ModelDescription& description_;
  SlaveOptions options_;
  int warnings_ = 0;
  bool fatal_ = false;
  LogState log_;
  // FMI 2.0 lets the FMU keep the pointer, so the struct lives as long as the instance.
  fmi2CallbackFunctions callbacks_{};
  Fmi2Library library_;  // declared before component_: freed after it
  fmi2Component component_ = nullptr;
};

}  // namespace fmumaster
