#include "core/error.hpp"

#include <charconv>

namespace fmumaster {

const char* statusName(const fmi2Status status) noexcept {
  switch (status) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
  }
  return "invalid fmi2Status";
}

namespace {
std::string describe(const std::string& function, const fmi2Status status, const std::string& last) {
  std::string text = function + " returned " + statusName(status);
  if (!last.empty()) text += "; last FMU log message: " + last;
  return text;
}
}  // namespace

FmuError::FmuError(std::string function, const fmi2Status status, std::string lastLogMessage)
    : Error(describe(function, status, lastLogMessage)),
      function_(std::move(function)),
      status_(status),
      lastLogMessage_(std::move(lastLogMessage)) {}

namespace {
std::string timeText(const double t) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, t);
  return std::string(buffer, result.ptr);
}
}  // namespace

ComponentError::ComponentError(std::string component, const std::string& fmuFile, const FmuError& cause,
                               const double time)
    : Error("component \"" + component + "\" (" + fmuFile + ") at t = " + timeText(time) + ": " + cause.what()),
      component_(std::move(component)),
      function_(cause.function()),
      status_(cause.status()),
      lastLogMessage_(cause.lastLogMessage()) {}

}  // namespace fmumaster
