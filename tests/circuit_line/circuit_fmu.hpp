// Drives a zipped circuit FMU (build/fmus/<id>.fmu) through the master's library, as any
// FMI tool would; Reals set and read by name, FMU states and derivatives through the raw
// FMI functions.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/fmu.hpp"
#include "core/slave.hpp"

namespace circuittest {

// One extraction per FMU and test process; tests only read it.
inline const fmumaster::Fmu& circuitFmu(const std::string& id) {
  static std::map<std::string, std::unique_ptr<fmumaster::Fmu>> loaded;
  auto& slot = loaded[id];
  if (!slot) slot = std::make_unique<fmumaster::Fmu>(std::filesystem::path(GP_FMU_DIR) / (id + ".fmu"));
  return *slot;
}

class Instance {
 public:
  explicit Instance(const std::string& id) : fmu_(circuitFmu(id)) {
    fmumaster::SlaveOptions options;
    options.instanceName = id;
    options.logSink = [this](const fmumaster::LogMessage& m) { log += m.message + "\n"; };
    slave_ = std::make_unique<fmumaster::Slave>(fmu_, options);
  }

  fmumaster::Slave& slave() { return *slave_; }
  std::string log;

  fmi2ValueReference vr(const std::string& name) const {
    const auto* v = fmu_.description().findVariable(name);
    if (!v) throw std::runtime_error("no variable " + name);
    return v->valueReference;
  }
  void set(const std::string& name, double value) {
    const fmi2ValueReference r = vr(name);
    slave_->setReal({&r, 1}, {&value, 1});
  }
  double get(const std::string& name) {
    const fmi2ValueReference r = vr(name);
    double x = 0;
    slave_->getReal({&r, 1}, {&x, 1});
    return x;
  }
  // setupExperiment at t = 0, these parameters and inputs, initialization.
  void initialize(const std::map<std::string, double>& startValues = {}) {
    slave_->setupExperiment(std::nullopt, 0.0, std::nullopt);
    slave_->enterInitializationMode();
    for (const auto& [name, value] : startValues) set(name, value);
    slave_->exitInitializationMode();
  }
  // Steps of h from time() to tEnd, the points counted from 0 (i h).
  void advance(double tEnd, double h) {
    const long last = std::lround(tEnd / h);
    for (long i = std::lround(time_ / h); i < last; ++i) slave_->doStep(static_cast<double>(i) * h, h);
    time_ = static_cast<double>(last) * h;
  }
  double time() const { return time_; }
  void setTime(double t) { time_ = t; }

  fmi2FMUstate getState() {
    fmi2FMUstate s = nullptr;
    expectOk(slave_->library().api().getFMUstate(slave_->component(), &s), "fmi2GetFMUstate");
    return s;
  }
  void setState(fmi2FMUstate s) { expectOk(slave_->library().api().setFMUstate(slave_->component(), s), "fmi2SetFMUstate"); }
  void setInputDerivative(const std::string& name, double rate) {
    const fmi2ValueReference r = vr(name);
    const fmi2Integer order = 1;
    expectOk(slave_->library().api().setRealInputDerivatives(slave_->component(), &r, 1, &order, &rate),
             "fmi2SetRealInputDerivatives");
  }
  double outputDerivative(const std::string& name) {
    const fmi2ValueReference r = vr(name);
    const fmi2Integer order = 1;
    double d = 0.0;
    expectOk(slave_->library().api().getRealOutputDerivatives(slave_->component(), &r, 1, &order, &d),
             "fmi2GetRealOutputDerivatives");
    return d;
  }

 private:
  void expectOk(fmi2Status status, const char* function) const {
    if (status != fmi2OK) throw std::runtime_error(std::string(function) + " failed: " + log);
  }
  const fmumaster::Fmu& fmu_;
  std::unique_ptr<fmumaster::Slave> slave_;
  double time_ = 0.0;
};

// The message of the FmuError `call` throws ("" when it succeeds).
template <typename Call>
std::string refusal(Instance& instance, Call&& call) {
  try {
    call();
  } catch (const fmumaster::FmuError& e) {
    return e.lastLogMessage();
  }
  (void)instance;
  return "";
}

}  // namespace circuittest
