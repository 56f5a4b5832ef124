// One FMU of a co-simulated system: its name in the system, the opened FMU, its slave once
// instantiated, and the wall time spent in its FMI calls. Every call goes through call(),
// which times it and turns an FmuError into a ComponentError naming the component.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "core/fmu.hpp"
#include "core/slave.hpp"

namespace fmumaster {

struct ComponentTiming {
  double doStepSeconds = 0.0;  // inside fmi2DoStep
  double totalSeconds = 0.0;   // inside every FMI call, fmi2Instantiate included
  std::int64_t doStepCalls = 0;
};

class Component {
 public:
  Component(std::string name, const std::filesystem::path& fmuFile) : name_(std::move(name)), fmu_(fmuFile) {}
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const noexcept { return name_; }
  const Fmu& fmu() const noexcept { return fmu_; }
  const ModelDescription& description() const noexcept { return fmu_.description(); }
  const CoSimulationInfo& capabilities() const noexcept { return fmu_.description().coSimulation; }
  bool instantiated() const noexcept { return slave_ != nullptr; }
  Slave& slave() { return *slave_; }
  const ComponentTiming& timing() const noexcept { return timing_; }

  // The simulation time that failure messages name.
  void setTime(const double time) noexcept { time_ = time; }

  template <typename F>
  decltype(auto) call(F&& f) {
    const Stopwatch watch(timing_.totalSeconds);
    try {
      return f();
    } catch (const FmuError& e) {
      throw ComponentError(name_, fmu_.file().filename().string(), e, time_);
    }
  }
  void instantiate(SlaveOptions options) {
    call([&] { slave_ = std::make_unique<Slave>(fmu_, std::move(options)); });
  }
  StepResult doStep(const double time, const double step) {
    const Stopwatch watch(timing_.doStepSeconds);
    ++timing_.doStepCalls;
    return call([&] { return slave_->doStep(time, step); });
  }

 private:
  // Adds the time of its life to `sum`.
  class Stopwatch {
   public:
    explicit Stopwatch(double& sum) : sum_(sum), start_(std::chrono::steady_clock::now()) {}
    ~Stopwatch() { sum_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
    Stopwatch(const Stopwatch&) = delete;
    Stopwatch& operator=(const Stopwatch&) = delete;

   private:
    double& sum_;
    std::chrono::steady_clock::time_point start_;
  };

  std::string name_;
  Fmu fmu_;
  std::unique_ptr<Slave> slave_;  // declared after fmu_: freed before the FMU's folder goes
  ComponentTiming timing_;
  double time_ = 0.0;
};

}  // namespace fmumaster
