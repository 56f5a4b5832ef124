#include "simulation/pump_simulation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gp::simulation {

PumpSimulation::PumpSimulation(PumpModel& model, const SimulationOptions& options)
    : model_(model), options_(options) {
  const StateLayout& layout = model.stateLayout();
  solvers::IntegratorOptions o;
  o.relativeTolerance = options.relativeTolerance;
  o.absoluteTolerances = layout.absoluteTolerances();
  o.maximumStep = options.maximumStep;
  o.errorWeights = [this](double t, std::span<const double> y, std::span<double> w) { errorWeights(t, y, w); };
  o.jacobianEvaluationInterval = options.jacobianInterval;
  o.linearSolverSetupInterval = options.setupInterval;
  o.maximumOrder = options.maximumOrder;
  o.lowerTriangularSplit = layout.weaklyCoupledSplit;
  // Communication points are interpolated (CVODES steps past them: 14 % fewer steps, the
  // right-hand side is smooth there as long as the inputs hold); revolution boundaries,
  // where the means are taken from the quadratures, are stop times (integrateTo).
  o.exactStops = false;
  // Quadratures are checked relative to their own growth; a tiny absolute floor.
  o.quadratureRelativeTolerance = 0.1 * options.relativeTolerance;
  o.quadratureAbsoluteTolerance = 1e-14;
  integrator_ = std::make_unique<solvers::StiffIntegrator>(
      layout.size(), static_cast<std::size_t>(quadratureCount),
      [this](double t, std::span<const double> y, std::span<double> ydot, std::span<double> qdot) {
        // CVODES asks for the state rates (Newton iterations) and the quadrature rates
        // (once per step) separately: compute only the part asked for.
        const PumpInputs u = inputsAt(t);
        const TrajectoryPoint at{t, angleAt(t), u, step_.rates.shaftAcceleration};
        if (!ydot.empty()) model_.stateRates(at, y, ydot);
        if (!qdot.empty()) model_.quadratureRates(at, y, qdot);
      },
      o,
      [this](double t, std::span<const double> y, solvers::JacobianView jacobian) {
        const PumpInputs u = inputsAt(t);
        model_.jacobian({t, angleAt(t), u, step_.rates.shaftAcceleration}, y, jacobian);
      });
}

void PumpSimulation::errorWeights(double t, std::span<const double> y, std::span<double> w) const {
  // The references at the time of y (they ramp with the inputs; at the end of a line
  // they follow the port flow).
  const PumpInputs u = inputsAt(t);
  const PumpInputs line = u.transmissionLines() ? model_.portInputs({t, angleAt(t), u}, y) : u;
  const StateLayout& layout = model_.stateLayout();
  const std::vector<double>& atol = layout.absoluteTolerances();
  const double rtol = options_.relativeTolerance;
  for (std::size_t k = 0; k < y.size(); ++k) {
    double reference = 0.0;
    switch (layout.reference(k)) {
      case ErrorReference::zero: break;
      case ErrorReference::inletPressure: reference = line.inletPressure; break;
      case ErrorReference::outletPressure: reference = line.outletPressure; break;
      case ErrorReference::inletTemperature: reference = line.inletTemperature; break;
    }
    w[k] = 1.0 / (rtol * std::abs(y[k] - reference) + atol[k]);
  }
}

std::array<double, quadratureCount> PumpSimulation::quadratureValues() const {
  std::array<double, quadratureCount> q{};
  const auto values = integrator_->quadratures();
  std::copy(values.begin(), values.end(), q.begin());
  return q;
}

void PumpSimulation::start(double t0, const PumpInputs& inputs) {
  step_ = StepState{};
  step_.inputs = inputs;
  step_.time = step_.startTime = t0;
  const std::vector<double> y0 = model_.initialState({t0, 0.0, inputs});
  const std::array<double, quadratureCount> q0{};
  integrator_->restart(t0, y0, q0);
  step_.tracker.setDirection(inputs.shaftSpeed);
  step_.tracker.start(t0, 0.0, q0);
}

void PumpSimulation::integrateTo(double t, bool exact) {
  integrator_->advanceTo(t, exact);
  step_.shaftAngle = angleAt(t);
  step_.time = t;
}

void PumpSimulation::advance(double tEnd, const PumpInputs& inputs, const PumpInputRates& rates) {
  if (!(tEnd > step_.time)) return;
  const std::vector<double> savedState(integrator_->state().begin(), integrator_->state().end());
  const std::array<double, quadratureCount> savedQ = quadratureValues();
  const StepState saved = step_;
  const double previousSpeed = inputsAt(step_.time).shaftSpeed;  // where the last step ended
  try {
    step_.inputs = inputs;
    step_.rates = rates;
    step_.startTime = step_.time;
    step_.startAngle = step_.shaftAngle;
    // Held inputs that change jump: a discontinuity of the right-hand side, so restart the
    // multistep history there rather than let the error test discover it. Ramped inputs
    // have a kink (or a jump) at every step boundary: restart as well.
    if (!(inputs == saved.inputs) || rates.any() || saved.rates.any()) {
      std::vector<double> y = savedState;
      if (inputs.shaftSpeed != previousSpeed) model_.onShaftSpeedStep(previousSpeed, inputs.shaftSpeed, y);
      integrator_->restart(step_.time, y, savedQ);
    }
    // The direction of rotation at the step's start (the acceleration's when at rest).
    const double omega = inputs.shaftSpeed;
    const double alpha = rates.shaftAcceleration;
    RevolutionTracker& tracker = step_.tracker;
    tracker.setDirection(omega != 0.0 ? omega : alpha);
    // Stop exactly where a revolution completes, so its means are exact. A boundary within
    // a millionth of the step of either end is taken at that end: a stop a few ulps before
    // tEnd would make CVODES take a tiny step and rebuild its step size over thousands of
    // steps (revolutions often end on communication points).
    const double snap = 1e-6 * (tEnd - step_.time);
    const double displacement = model_.displacement();
    bool completesAtEnd = false;
    for (;;) {
      const double tTurn = timeToTurn(tracker.nextBoundary() - step_.startAngle, omega, alpha);
      if (tTurn < 0.0) break;  // standing still, or turning back before the boundary
      const double tBoundary = step_.startTime + tTurn;
      if (tBoundary >= tEnd - snap) {
        completesAtEnd = tBoundary <= tEnd + snap;
        break;
      }
      if (tBoundary > step_.time + snap) integrateTo(tBoundary, true);
      tracker.complete(step_.time, quadratureValues(), displacement);
    }
    integrateTo(tEnd, completesAtEnd);
    if (completesAtEnd) tracker.complete(tEnd, quadratureValues(), displacement);
  } catch (...) {
    step_ = saved;
    integrator_->restart(saved.time, savedState, savedQ);
    throw;
  }
}

PumpSimulation::Snapshot PumpSimulation::snapshot() {
  Snapshot s;
  s.state.assign(integrator_->state().begin(), integrator_->state().end());
  const std::array<double, quadratureCount> q = quadratureValues();
  s.quadratures.assign(q.begin(), q.end());
  // See Snapshot: a restored simulation starts with a fresh integrator history, so this
  // one must too, from exactly the same numbers, and with the model's caches forgotten.
  model_.onRestart();
  integrator_->restart(step_.time, s.state, s.quadratures);
  s.step = step_;
  return s;
}

void PumpSimulation::restore(const Snapshot& s) {
  // Everything checked before anything changes: the simulation stays as it was when refused.
  if (s.state.size() != integrator_->state().size())
    throw std::invalid_argument("state vector of " + std::to_string(s.state.size()) + " values, this pump has " +
                                std::to_string(integrator_->state().size()) +
                                " (saved from a pump with other gears or thermal model)");
  if (s.quadratures.size() != static_cast<std::size_t>(quadratureCount))
    throw std::invalid_argument("quadrature vector of " + std::to_string(s.quadratures.size()) + " values, expected " +
                                std::to_string(quadratureCount));
  const StepState& st = s.step;
  bool finite = std::isfinite(st.time) && std::isfinite(st.shaftAngle) && std::isfinite(st.startTime) &&
                std::isfinite(st.startAngle);
  for (const double x : s.state) finite = finite && std::isfinite(x);
  for (const double x : s.quadratures) finite = finite && std::isfinite(x);
  if (!finite) throw std::invalid_argument("a state, quadrature or time value is not finite");
  // The tracker in the snapshot is valid: it can only be filled through
  // RevolutionTracker::setState, which checks its values.
  model_.onRestart();
  integrator_->restart(st.time, s.state, s.quadratures);
  step_ = st;
}

}  // namespace gp::simulation
