// Error types of the master. A plain Error is a problem of the FMU file or of the user's
// options; FmuError is a failed FMI call and carries what a user needs to diagnose it.
#pragma once

#include <stdexcept>
#include <string>

#include "fmi2FunctionTypes.h"

namespace fmumaster {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const char* statusName(fmi2Status status) noexcept;

class FmuError : public Error {
 public:
  FmuError(std::string function, fmi2Status status, std::string lastLogMessage);

  const std::string& function() const noexcept { return function_; }
  fmi2Status status() const noexcept { return status_; }
  // The FMU's last log message before the failure, often the only explanation it gives.
  const std::string& lastLogMessage() const noexcept { return lastLogMessage_; }

 private:
  std::string function_;
  fmi2Status status_;
  std::string lastLogMessage_;
};

// A failed FMI call of one component of a co-simulated system: the FmuError's function,
// status and last log message, with the component's name and the simulation time.
class ComponentError : public Error {
 public:
  ComponentError(std::string component, const std::string& fmuFile, const FmuError& cause, double time);

  const std::string& component() const noexcept { return component_; }
  const std::string& function() const noexcept { return function_; }
  fmi2Status status() const noexcept { return status_; }
  const std::string& lastLogMessage() const noexcept { return lastLogMessage_; }

 private:
  std::string component_;
  std::string function_;
  fmi2Status status_;
  std::string lastLogMessage_;
};

}  // namespace fmumaster
