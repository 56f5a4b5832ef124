// A stiff ODE integrator: CVODES (variable-order BDF, Newton iteration, dense direct linear
// solver) behind a small RAII class. Pure quadratures (integrals of outputs such as port
// mass flows or shaft power) are integrated alongside without entering the Newton system,
// so mass and energy balances over a revolution are as accurate as the state itself.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gp::solvers {

struct IntegratorOptions {
  double relativeTolerance = 1e-6;
  std::vector<double> absoluteTolerances;  // one per state; empty = 1e-8 for all
  double quadratureRelativeTolerance = 1e-7;
  double quadratureAbsoluteTolerance = 1e-12;
  double maximumStep = 0.0;       // 0 = unlimited
  long maximumStepsPerCall = 100000;
  int maximumOrder = 5;
};

// y' = f(t, y) and q' = g(t, y); both evaluated in one call so a model computes its flows
// once. quadratureDerivative may be empty when there are no quadratures.
using RightHandSide = std::function<void(double t, std::span<const double> y, std::span<double> ydot,
                                         std::span<double> quadratureDerivative)>;

struct IntegratorStatistics {
  long steps = 0;
  long rhsEvaluations = 0;
  long jacobianEvaluations = 0;
  long nonlinearConvergenceFailures = 0;
  long errorTestFailures = 0;
};

// Thrown when CVODES cannot reach the requested time; the message is CVODES' own.
struct IntegrationFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StiffIntegrator {
 public:
  StiffIntegrator(std::size_t stateSize, std::size_t quadratureSize, RightHandSide rhs,
                  IntegratorOptions options);
  ~StiffIntegrator();
  StiffIntegrator(const StiffIntegrator&) = delete;
  StiffIntegrator& operator=(const StiffIntegrator&) = delete;

  // Start (or restart after a discontinuity) at t0 from y0 with the quadratures at q0.
  void restart(double t0, std::span<const double> y0, std::span<const double> q0);
  // Integrate exactly to tEnd (a stop time: CVODES never steps past it).
  void advanceTo(double tEnd);

  double time() const;
  std::span<const double> state() const;
  std::span<const double> quadratures() const;
  IntegratorStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gp::solvers
