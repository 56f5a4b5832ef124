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

// Error weights w_i of CVODES' weighted RMS norm (a step is accepted when the norm of
// w_i * local error_i is below 1). Default: 1 / (rtol |y_i| + atol_i). A model gives its own
// when a state matters relative to something else than its own size. t is the time of y
// (CVODES sets the weights at the start of every step), for references that move in time.
using ErrorWeightFunction =
    std::function<void(double t, std::span<const double> y, std::span<double> weights)>;

struct IntegratorOptions {
  double relativeTolerance = 1e-6;
  std::vector<double> absoluteTolerances;  // one per state; empty = 1e-8 for all
  double quadratureRelativeTolerance = 1e-7;
  double quadratureAbsoluteTolerance = 1e-12;
  // One per quadrature, when they differ in scale; empty: quadratureAbsoluteTolerance for all.
  std::vector<double> quadratureAbsoluteTolerances;
  double maximumStep = 0.0;       // 0 = unlimited
  // CVODES' step limit per call. advanceTo() calls CVODES again as long as each call makes
  // progress, so a long interval never fails on this limit; a call without any progress
  // fails, and this limit sets how soon that is found (20000 pump steps: about 0.5 s).
  long maximumStepsPerCall = 20000;
  int maximumOrder = 5;
  // Steps between Jacobian evaluations / linear solver setups (CVODES defaults 51 / 20).
  // With an analytic Jacobian, refreshing often is cheap and avoids Newton failures when
  // conductances change by decades within a few degrees of shaft angle.
  ErrorWeightFunction errorWeights;  // empty: relativeTolerance and absoluteTolerances
  long jacobianEvaluationInterval = 51;
  long linearSolverSetupInterval = 20;
  // 0: the Newton matrix is factorised whole. s > 0: the dependence of the first s rates
  // on the other states is left out of the Newton matrix, which is then block lower
  // triangular and factorised as two blocks (DenseLuFactorisation). For weak couplings
  // only: the Newton iteration converges more slowly the stronger the neglected block.
  std::size_t lowerTriangularSplit = 0;
  // true (default): advanceTo(t) makes t a stop time: CVODES never steps past it, and the
  // last step before every output time is cut short. false: CVODES steps past t and the
  // state and the quadratures at t are interpolated from its history (its normal output
  // mode), so frequent output times do not shorten the steps, and the next advanceTo
  // continues from the step past t; the right-hand side is then evaluated up to one step
  // beyond t and must be defined there (a model whose inputs change at t restarts there
  // anyway). Measured on the pump (1e-4 s communication step, about 7 steps each): 14-17 %
  // fewer steps, 9 % fewer instructions. advanceTo(t, exact) chooses per call.
  bool exactStops = true;
};

// y' = f(t, y) and q' = g(t, y) through one function: CVODES asks for the state rates
// (quadratureDerivative empty) inside its Newton iteration and for the quadrature rates
// (ydot empty) once per step, so a model can skip what is not asked for.
using RightHandSide = std::function<void(double t, std::span<const double> y, std::span<double> ydot,
                                         std::span<double> quadratureDerivative)>;

// Column-major view of the dense n x n Jacobian d(ydot)/dy that CVODES factorises.
struct JacobianView {
  double* data;
  std::size_t n;
  double& operator()(std::size_t row, std::size_t column) const { return data[column * n + row]; }
};

// Fills the Jacobian at (t, y), starting from zero. An approximate Jacobian is enough for
// the Newton iteration; a model that knows its conductances makes it almost free.
using JacobianFunction = std::function<void(double t, std::span<const double> y, JacobianView jacobian)>;

// Counts since construction, summed over restarts (CVODES itself counts from its last
// re-initialisation).
struct IntegratorStatistics {
  long steps = 0;
  long rhsEvaluations = 0;
  long jacobianEvaluations = 0;
  long nonlinearConvergenceFailures = 0;
  long errorTestFailures = 0;
  long restarts = 0;
};

// Thrown when CVODES cannot reach the requested time; the message is CVODES' own.
struct IntegrationFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StiffIntegrator {
 public:
  // Without a JacobianFunction CVODES forms the Jacobian by difference quotients.
  StiffIntegrator(std::size_t stateSize, std::size_t quadratureSize, RightHandSide rhs,
                  IntegratorOptions options, JacobianFunction jacobian = {});
  ~StiffIntegrator();
  StiffIntegrator(const StiffIntegrator&) = delete;
  StiffIntegrator& operator=(const StiffIntegrator&) = delete;

  // Start (or restart after a discontinuity) at t0 from y0 with the quadratures at q0.
  // Everything CVODES keeps of the past (step size, order, Nordsieck history, Jacobian) is
  // dropped: the integration from here depends on (t0, y0, q0) and the options only.
  void restart(double t0, std::span<const double> y0, std::span<const double> q0);
  // Integrate to tEnd (a stop time with options.exactStops, else stepping past it and
  // interpolating there), in as many calls of CVODES as it takes (maximumStepsPerCall
  // each); throws IntegrationFailure when CVODES fails or a call makes no progress at all
  // (e.g. steps below the resolution of t). Afterwards time() is tEnd exactly.
  void advanceTo(double tEnd) { advanceTo(tEnd, exactStopsByDefault()); }
  // The same with the stop kind chosen for this call: exactStop true makes tEnd a stop
  // time (where the quadratures are taken as means, say) unless an earlier interpolating
  // call has already stepped past it (then tEnd is interpolated), false interpolates there.
  void advanceTo(double tEnd, bool exactStop);
  // Sets the quadratures at time() to q and keeps everything else, CVODES' history of the
  // state included: the quadratures do not enter the state's rates, so shifting their
  // history by a constant is exact (CVODES' Nordsieck array of a quadrature holds its value
  // and its scaled derivatives: only the value moves). E.g. integrals over each
  // communication step from zero without a restart. Their error weights follow the new
  // values from the next CVODES step on (so the steps may change, the state stays accurate).
  void setQuadratures(std::span<const double> q);

  double time() const;
  std::span<const double> state() const;
  std::span<const double> quadratures() const;
  IntegratorStatistics statistics() const;
  // Diagnostics of the last step: its size, order, and each state's estimated local error
  // times its error weight (the component with the largest value limits the step).
  double lastStepSize() const;
  int lastOrder() const;
  std::vector<double> weightedLocalErrors() const;

 private:
  struct Impl;
  bool exactStopsByDefault() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gp::solvers
