// ComponentModel: a CircuitComponent as a gp::fmi2::Model, every co-simulation capability
// the pump FMU has (fmu_src/fmi2/README.md):
// - doStep integrates x' = f(t, x, u(t)) with CVODES (solvers::StiffIntegrator), the inputs
//   ramped over the step with their derivatives, u(t) = u(t_c) + du (t - t_c); CVODES is
//   restarted at a step whose inputs jumped or ramp (their kinks and jumps are
//   discontinuities of f) and keeps its history otherwise. Input integrals (states whose
//   rates depend on the inputs only, circuit_component.hpp) are integrated exactly by 3-point
//   Gauss-Legendre over the ramp, inside the right-hand side too; a component of input
//   integrals only (or none, a static one) runs without CVODES.
// - outputDerivatives: a central difference of the outputs along the trajectory, the state
//   and the quadratures extrapolated along their rates and the inputs along their ramps,
//   over +-eps with eps so small that no state or input moves by more than 1e-7 of itself
//   (documented in fmu_src/circuit/README.md).
// - step means (ComponentType::stepMeans): the mass each named output passed over the step,
//   divided by the step, written only by doStep (never by updateOutputs: they depend on no
//   input set after the step), the instantaneous value before the first step, output
//   derivative 0. With CVODES as quadratures beside the component's own, set to zero at each
//   step's start without a restart (StiffIntegrator::setQuadratures); without ODE states by
//   adaptive Gauss-Kronrod over the ramp (step_quadrature.hpp).
// - saveState / loadState: time, states, quadratures and the last step's inputs and input
//   rates; taking a state restarts CVODES there, so that this instance and one restored from
//   the state continue bitwise identically (as ExternalGearPump.cpp). The step means are
//   values of the store, which the layer saves; no step needs them.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "circuit/runtime/circuit_component.hpp"
#include "fmi2/model.hpp"

namespace gp::circuit {

class ComponentModel final : public fmi2::Model {
 public:
  ComponentModel(fmi2::ModelContext context, ComponentType type);
  ~ComponentModel() override;
  // The integrator's right-hand side refers to this object.
  ComponentModel(const ComponentModel&) = delete;
  ComponentModel& operator=(const ComponentModel&) = delete;

  void calculateParameters(fmi2::ValueStore& values) override;
  void exitInitialization(fmi2::ValueStore& values, double startTime) override;
  void updateOutputs(fmi2::ValueStore& values) override;
  void doStep(fmi2::ValueStore& values, const fmi2::InputDerivatives& derivatives, double currentTime,
              double stepSize) override;
  void outputDerivatives(const fmi2::ValueStore& values, const fmi2::InputDerivatives& derivatives,
                         std::vector<double>& out) override;
  void saveState(fmi2::StateWriter& out) override;
  void loadState(fmi2::StateReader& in, const fmi2::ValueStore& values, double startTime) override;

  // For tests and diagnostics; valid after exitInitialization (or a loadState).
  const CircuitComponent& component() const;
  std::span<const double> state() const { return x_; }
  std::span<const double> quadratures() const { return q_; }
  double time() const { return time_; }
  solvers::IntegratorStatistics statistics() const;

 private:
  std::unique_ptr<CircuitComponent> build(const fmi2::ValueStore& values) const;
  void adopt(std::unique_ptr<CircuitComponent> component);
  std::vector<double> readInputs(const fmi2::ValueStore& values) const;
  std::vector<double> readRates(const fmi2::InputDerivatives& derivatives) const;
  // Writes the outputs at (x, q, u) and returns them; the step means are left alone.
  std::vector<double> writeOutputs(fmi2::ValueStore& values, std::span<const double> x, std::span<const double> q,
                                   std::span<const double> u) const;
  // The step means: the instantaneous values of y (before the first step), or mass / h.
  void writeStepMeans(fmi2::ValueStore& values, std::span<const double> y) const;
  void writeStepMeans(fmi2::ValueStore& values, std::span<const double> mass, double h) const;
  // The integrator's quadratures at a step's start: the component's, then the step masses (0).
  std::vector<double> integratorQuadratures() const;
  // The step masses of a component without ODE states over the ramp from rampTime_ by h.
  std::vector<double> staticStepMasses(double h) const;
  // The step-mean outputs at time t within the step: y of (state, NaN quadratures, inputs).
  void stepMeanRates(double t, std::span<const double> full, std::span<const double> u, std::span<double> out) const;
  void writeCalculatedParameters(fmi2::ValueStore& values, const CircuitComponent& component) const;
  void rampedInputs(double t, std::span<double> u) const;
  void fullState(double t, std::span<const double> y, std::span<double> full) const;
  std::span<const double> odeState() const { return std::span<const double>(x_).first(odeCount_); }

  fmi2::ModelContext context_;
  ComponentType type_;
  std::vector<unsigned> inputVrs_, outputVrs_, calculatedVrs_;
  std::vector<unsigned> stepVrs_;            // "<name>_step" of each ComponentType::stepMeans
  std::vector<std::size_t> stepOutputs_;     // the index in y of each
  std::unique_ptr<CircuitComponent> component_;
  std::unique_ptr<solvers::StiffIntegrator> integrator_;
  double time_ = 0.0;
  std::vector<double> x_, q_;
  // The inputs and their rates of the last step (or at initialization): a change restarts CVODES.
  std::vector<double> lastInputs_, lastRates_;
  // The ramp of the step under way, read by the right-hand side.
  std::vector<double> rampStart_, rampRate_;
  double rampTime_ = 0.0;
  std::size_t odeCount_ = 0;  // states integrated by CVODES: the first odeCount_ of x_
  mutable std::vector<double> scratchInputs_, scratchState_, scratchRates_, scratchOutputs_, scratchQuadratures_;
  mutable std::vector<double> integralInputs_, integralRates_, integralSums_;  // fullState's scratch
};

}  // namespace gp::circuit
