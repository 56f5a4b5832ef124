// ComponentModel: a CircuitComponent as a gp::fmi2::Model, every co-simulation capability
// the pump FMU has (fmu_src/fmi2/README.md):
// - doStep integrates x' = f(t, x, u(t)) with CVODES (solvers::StiffIntegrator), the inputs
//   ramped over the step with their derivatives, u(t) = u(t_c) + du (t - t_c); CVODES is
//   restarted at a step whose inputs jumped or ramp (their kinks and jumps are
//   discontinuities of f) and keeps its history otherwise. The quadratures of a static
//   component (0 states) are integrated by 3-point Gauss-Legendre over the step: exact for
//   integrands polynomial of degree 5 in time, so for any rate linear in the ramped inputs.
// - outputDerivatives: a central difference of the outputs along the trajectory, the state
//   and the quadratures extrapolated along their rates and the inputs along their ramps,
//   over +-eps with eps so small that no state or input moves by more than 1e-7 of itself
//   (documented in fmu_src/circuit/README.md).
// - saveState / loadState: time, states, quadratures and the last step's inputs and input
//   rates; taking a state restarts CVODES there, so that this instance and one restored from
//   the state continue bitwise identically (as ExternalGearPump.cpp).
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
  void writeOutputs(fmi2::ValueStore& values, std::span<const double> x, std::span<const double> q,
                    std::span<const double> u) const;
  void writeCalculatedParameters(fmi2::ValueStore& values, const CircuitComponent& component) const;
  void integrateStaticQuadratures(std::span<const double> u, std::span<const double> du, double t, double h);
  void rampedInputs(double t, std::span<double> u) const;

  fmi2::ModelContext context_;
  ComponentType type_;
  std::vector<unsigned> inputVrs_, outputVrs_, calculatedVrs_;
  std::unique_ptr<CircuitComponent> component_;
  std::unique_ptr<solvers::StiffIntegrator> integrator_;
  double time_ = 0.0;
  std::vector<double> x_, q_;
  // The inputs and their rates of the last step (or at initialization): a change restarts CVODES.
  std::vector<double> lastInputs_, lastRates_;
  // The ramp of the step under way, read by the right-hand side.
  std::vector<double> rampStart_, rampRate_;
  double rampTime_ = 0.0;
  mutable std::vector<double> scratchInputs_;
};

}  // namespace gp::circuit
