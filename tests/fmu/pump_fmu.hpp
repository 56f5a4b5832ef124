// Drives the zipped ExternalGearPump.fmu through the bundled master's library, as any FMI
// tool would: extraction, description, dlopen, the FMI calls. Values are set and read by
// variable name.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/fmu.hpp"
#include "core/slave.hpp"

namespace pumptest {

inline const fmumaster::Fmu& pumpFmu() {
  // One extraction per test process; tests only read it.
  static const fmumaster::Fmu fmu{std::filesystem::path(GP_FMU_DIR) / "ExternalGearPump.fmu"};
  return fmu;
}

// The pump with transmission-line ports (inputs inlet.c, inlet.Zc, outlet.c, outlet.Zc).
inline const fmumaster::Fmu& tlmPumpFmu() {
  static const fmumaster::Fmu fmu{std::filesystem::path(GP_FMU_DIR) / "ExternalGearPumpTLM.fmu"};
  return fmu;
}

class PumpInstance {
 public:
  explicit PumpInstance(const std::string& name = "pump", const fmumaster::Fmu& fmu = pumpFmu()) : fmu_(&fmu) {
    fmumaster::SlaveOptions options;
    options.instanceName = name;
    options.logSink = [this](const fmumaster::LogMessage& m) { log += m.message + "\n"; };
    slave_ = std::make_unique<fmumaster::Slave>(fmu, options);
  }

  fmumaster::Slave& slave() { return *slave_; }
  std::string log;

  const fmumaster::ScalarVariable& variable(const std::string& name) const {
    const auto* v = fmu_->description().findVariable(name);
    if (!v) throw std::runtime_error("no variable " + name);
    return *v;
  }
  void set(const std::string& name, double value) {
    const auto& v = variable(name);
    const fmi2ValueReference vr = v.valueReference;
    if (v.type == fmumaster::VariableType::Integer || v.type == fmumaster::VariableType::Enumeration) {
      const fmi2Integer i = static_cast<fmi2Integer>(std::lround(value));
      slave_->setInteger({&vr, 1}, {&i, 1});
    } else if (v.type == fmumaster::VariableType::Boolean) {
      const fmi2Boolean b = value != 0.0 ? fmi2True : fmi2False;
      slave_->setBoolean({&vr, 1}, {&b, 1});
    } else {
      slave_->setReal({&vr, 1}, {&value, 1});
    }
  }
  void setString(const std::string& name, const std::string& value) {
    const fmi2ValueReference vr = variable(name).valueReference;
    slave_->setString({&vr, 1}, std::vector<std::string>{value});
  }
  double get(const std::string& name) {
    const auto& v = variable(name);
    const fmi2ValueReference vr = v.valueReference;
    if (v.type == fmumaster::VariableType::Boolean) {
      fmi2Boolean b = fmi2False;
      slave_->getBoolean({&vr, 1}, {&b, 1});
      return b ? 1.0 : 0.0;
    }
    if (v.type == fmumaster::VariableType::Integer || v.type == fmumaster::VariableType::Enumeration) {
      fmi2Integer i = 0;
      slave_->getInteger({&vr, 1}, {&i, 1});
      return i;
    }
    double x = 0;
    slave_->getReal({&vr, 1}, {&x, 1});
    return x;
  }

  // setupExperiment, initialization with these start values, exit initialization.
  void initialize(const std::map<std::string, double>& startValues = {}) {
    slave_->setupExperiment(std::nullopt, 0.0, std::nullopt);
    for (const auto& [name, value] : startValues) set(name, value);
    slave_->enterInitializationMode();
    slave_->exitInitializationMode();
  }
  // Communication steps of kStep up to tEnd. Communication points are always i * kStep,
  // so runs that reach the same time by different calls see bitwise the same points.
  static constexpr double kStep = 1e-4;
  void advance(double tEnd) {
    if (coarseTime_ != 0.0) throw std::logic_error("advance after advanceCoarse");
    const long last = std::lround(tEnd / kStep);
    for (; steps_ < last; ++steps_) slave_->doStep(static_cast<double>(steps_) * kStep, kStep);
  }
  double time() const { return static_cast<double>(steps_) * kStep + coarseTime_; }
  // Communication steps of `step` (for long runs to a thermal steady state, where the
  // sampling of outputs does not matter), continuing from time().
  void advanceCoarse(double tEnd, double step) {
    double t = time();
    const long n = std::lround((tEnd - t) / step);
    for (long i = 0; i < n; ++i) {
      slave_->doStep(t, step);
      t += step;
    }
    coarseTime_ = t - static_cast<double>(steps_) * kStep;
  }

 private:
  const fmumaster::Fmu* fmu_;
  std::unique_ptr<fmumaster::Slave> slave_;
  long steps_ = 0;
  double coarseTime_ = 0;  // time advanced by advanceCoarse
};

}  // namespace pumptest
