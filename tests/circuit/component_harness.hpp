// Drives a circuit component's ComponentModel directly (no FMU loading): set parameters and
// inputs by name, initialize, step with or without input ramps, read outputs by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "circuit/runtime/component_model.hpp"
#include "fluid/fluid_properties.hpp"

namespace gp::circuit::test {

class Harness {
 public:
  explicit Harness(ComponentType type)
      : type_(type), values_(fmi2::ValueStore::fromStartValues(type_.info)),
        model_(std::make_unique<ComponentModel>(fmi2::ModelContext{"test", "", {}, {}}, type_)) {
    derivatives_.first.assign(values_.reals.size(), 0.0);
  }

  unsigned vr(const std::string& name) const {
    return type_.info.variables.at(type_.info.indexOf(name).value()).valueReference;
  }
  double& real(const std::string& name) { return values_.reals.at(vr(name)); }
  int& boolean(const std::string& name) { return values_.booleans.at(vr(name)); }
  double get(const std::string& name) const { return values_.reals.at(vr(name)); }
  // The layer's fmi2SetRealInputDerivatives for the next step.
  void ramp(const std::string& name, double rate) { derivatives_.first.at(vr(name)) = rate; }

  void initialize(double startTime = 0.0) {
    time_ = startTime;
    model_->calculateParameters(values_);
    model_->exitInitialization(values_, startTime);
  }
  // One step as the layer does it: the model's step, then the ramps' end values.
  void step(double h) {
    model_->doStep(values_, derivatives_, time_, h);
    bool ramped = false;
    for (std::size_t k = 0; k < derivatives_.first.size(); ++k)
      if (derivatives_.first[k] != 0.0) {
        values_.reals[k] += derivatives_.first[k] * h;
        derivatives_.first[k] = 0.0;
        ramped = true;
      }
    if (ramped) model_->updateOutputs(values_);
    time_ += h;
  }
  // d/dt of every Real output at the current time (the layer's fmi2GetRealOutputDerivatives).
  double outputDerivative(const std::string& name) {
    std::vector<double> out(values_.reals.size(), 0.0);
    model_->outputDerivatives(values_, derivatives_, out);
    return out.at(vr(name));
  }

  ComponentModel& model() { return *model_; }
  fmi2::ValueStore& values() { return values_; }
  double time() const { return time_; }

 private:
  ComponentType type_;
  fmi2::ValueStore values_;
  fmi2::InputDerivatives derivatives_;
  std::unique_ptr<ComponentModel> model_;
  double time_ = 0.0;
};

// The fluid of the default fluid.* parameters, built independently of any component.
inline fluid::FluidModel defaultFluid() { return fluid::FluidModel(fluid::FluidParameters{}); }

}  // namespace gp::circuit::test
