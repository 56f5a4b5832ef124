// Logging of an instance: always logger(env, instanceName, status, category, "%s", msg), so
// a message is never interpreted as a format string.
#include <algorithm>
#include <string>

#include "instance.hpp"

namespace gp::fmi2 {
namespace {

std::string_view categoryOf(fmi2Status status) {
  switch (status) {
    case fmi2Warning: return "logStatusWarning";
    case fmi2Discard: return "logStatusDiscard";
    case fmi2Error: return "logStatusError";
    case fmi2Fatal: return "logStatusFatal";
    default: return "logCalls";
  }
}

}  // namespace

bool Instance::isLogging(std::string_view category) const noexcept {
  const auto it = std::find(categories_.begin(), categories_.end(), category);
  if (it == categories_.end()) {
    // A model category missing from its table: shown whenever any logging is on.
    return std::find(categoryOn_.begin(), categoryOn_.end(), true) != categoryOn_.end();
  }
  return categoryOn_[static_cast<std::size_t>(it - categories_.begin())];
}

void Instance::log(fmi2Status status, std::string_view category,
                   std::string_view message) const noexcept {
  // Problems are reported whatever the logging switches say.
  if (status == fmi2OK && !isLogging(category)) return;
  try {
    const std::string categoryText(category);
    const std::string text(message);
    functions_.logger(functions_.componentEnvironment, name_.c_str(), status,
                      categoryText.c_str(), "%s", text.c_str());
  } catch (...) {
    // Out of memory while logging: the status code still tells the master.
  }
}

void Instance::logStatus(fmi2Status status, std::string_view message) const noexcept {
  log(status, categoryOf(status), message);
}

void Instance::setDebugLogging(bool loggingOn, std::size_t nCategories,
                               const fmi2String categories[]) {
  if (nCategories == 0) {
    categoryOn_.assign(categories_.size(), loggingOn);
    return;
  }
  if (categories == nullptr) throw CallRefused("categories is null with nCategories > 0");
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < nCategories; ++i) {
    const std::string_view name = categories[i] != nullptr ? categories[i] : "";
    const auto it = std::find(categories_.begin(), categories_.end(), name);
    if (it == categories_.end())
      throw CallRefused("unknown log category '" + std::string(name) + "'");
    indices.push_back(static_cast<std::size_t>(it - categories_.begin()));
  }
  for (const std::size_t i : indices) categoryOn_[i] = loggingOn;
}

}  // namespace gp::fmi2
