#include "circuit/runtime/component_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "circuit/runtime/circuit_variables.hpp"
#include "circuit/runtime/step_quadrature.hpp"
#include "model_description/xml_writer.hpp"

namespace gp::circuit {
namespace {

using fmi2::ModelError;
using fmi2::ValueStore;

// 1: time, states, quadratures, last inputs, last input rates.
constexpr std::uint32_t kModelStateVersion = 1;

// The step masses' tolerances: 1e-10 of the mass passed over the step plus 1e-15 kg (the
// seated relief valve's leakage passes 1e-9 kg in 0.1 ms). CVODES shares the relative one
// with the component's own quadratures (tightened to it, never loosened).
constexpr double kStepMassRelativeTolerance = 1e-10;
constexpr double kStepMassAbsoluteTolerance = 1e-15;  // kg

bool anyNonzero(std::span<const double> v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; });
}

// The value references of `names`, each a Real of causality `causality`; every Real of that
// causality in the table must be listed (a component reads exactly what the table declares).
std::vector<unsigned> referencesOf(const md::ModelInfo& info, const std::vector<std::string>& names,
                                   md::Causality causality, const char* what) {
  std::unordered_map<std::string, const md::Variable*> byName;
  std::size_t declared = 0;
  for (const md::Variable& v : info.variables) {
    byName.emplace(v.name, &v);
    if (v.type == md::ScalarType::Real && v.causality == causality) ++declared;
  }
  std::vector<unsigned> vrs;
  for (const std::string& name : names) {
    const auto it = byName.find(name);
    if (it == byName.end() || it->second->type != md::ScalarType::Real || it->second->causality != causality)
      throw std::logic_error(info.modelIdentifier + ": '" + name + "' is no Real " + what + " of the table");
    vrs.push_back(it->second->valueReference);
  }
  if (vrs.size() != declared)
    throw std::logic_error(info.modelIdentifier + ": the component lists " + std::to_string(vrs.size()) + " " +
                           what + "s, the table declares " + std::to_string(declared));
  return vrs;
}

}  // namespace

ComponentModel::ComponentModel(fmi2::ModelContext context, ComponentType type)
    : context_(std::move(context)), type_(std::move(type)) {
  const std::string& id = type_.info.modelIdentifier;
  inputVrs_ = referencesOf(type_.info, type_.inputs, md::Causality::input, "input");
  // The outputs, then the step means: together every output of the table.
  std::vector<std::string> outputs = type_.outputs;
  for (const std::string& name : type_.stepMeans) {
    const auto it = std::find(type_.outputs.begin(), type_.outputs.end(), name);
    if (it == type_.outputs.end()) throw std::logic_error(id + ": a step mean of '" + name + "', which is no output");
    stepOutputs_.push_back(static_cast<std::size_t>(it - type_.outputs.begin()));
    const std::string mean = stepMeanName(name);
    const md::Variable& v = type_.info.variables.at(type_.info.indexOf(mean).value_or(0));
    if (v.name != mean || v.variability != md::Variability::discrete || !v.dependsOn.empty())
      throw std::logic_error(id + ": '" + mean + "' must be a discrete output without dependencies (stepMeanOutput)");
    outputs.push_back(mean);
  }
  const std::vector<unsigned> all = referencesOf(type_.info, outputs, md::Causality::output, "output");
  outputVrs_.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(type_.outputs.size()));
  stepVrs_.assign(all.begin() + static_cast<std::ptrdiff_t>(type_.outputs.size()), all.end());
  scratchOutputs_.resize(outputVrs_.size());
  calculatedVrs_ =
      referencesOf(type_.info, type_.calculatedParameters, md::Causality::calculatedParameter, "calculated parameter");
  scratchInputs_.resize(inputVrs_.size());
}

ComponentModel::~ComponentModel() = default;

const CircuitComponent& ComponentModel::component() const {
  if (!component_) throw ModelError(type_.info.modelIdentifier + " is not initialized");
  return *component_;
}

solvers::IntegratorStatistics ComponentModel::statistics() const {
  return integrator_ ? integrator_->statistics() : solvers::IntegratorStatistics{};
}

std::unique_ptr<CircuitComponent> ComponentModel::build(const ValueStore& values) const {
  const ParameterReader parameters(type_.info, values);
  std::unique_ptr<CircuitComponent> c = type_.build(parameters);
  const std::string& id = type_.info.modelIdentifier;
  if (c->inputIntegralCount() > c->stateCount())
    throw std::logic_error(id + ": more input integrals than states");
  const std::size_t ode = c->stateCount() - c->inputIntegralCount();
  if (ode == 0 && c->quadratureCount() > 0)
    throw std::logic_error(id + ": quadratures without ODE states (make them input integrals)");
  if (ode > 0) {
    const std::size_t tolerances = c->integratorOptions().absoluteTolerances.size();
    if (tolerances != 0 && tolerances != ode)
      throw std::logic_error(id + ": " + std::to_string(tolerances) + " absolute tolerances for " +
                             std::to_string(ode) + " ODE states");
  }
  return c;
}

// Takes `component` as the model's, with a fresh integrator of its size.
void ComponentModel::adopt(std::unique_ptr<CircuitComponent> component) {
  integrator_.reset();
  component_ = std::move(component);
  const std::size_t n = component_->stateCount();
  odeCount_ = n - component_->inputIntegralCount();
  scratchState_.assign(n, 0.0);
  scratchRates_.assign(n, 0.0);
  // Inside a step the quadratures are unknown: NaN shows a step mean that reads them.
  scratchQuadratures_.assign(component_->quadratureCount(), std::numeric_limits<double>::quiet_NaN());
  if (odeCount_ == 0) return;
  const std::size_t own = component_->quadratureCount();
  solvers::RightHandSide rhs = [this, own](double t, std::span<const double> y, std::span<double> ydot,
                                           std::span<double> qdot) {
    rampedInputs(t, scratchInputs_);
    fullState(t, y, scratchState_);
    if (!ydot.empty()) {
      component_->rates(t, scratchState_, scratchInputs_, scratchRates_);
      std::copy_n(scratchRates_.begin(), odeCount_, ydot.begin());
    }
    if (qdot.empty()) return;
    if (own > 0) component_->quadratureRates(t, scratchState_, scratchInputs_, qdot.first(own));
    if (!stepVrs_.empty()) stepMeanRates(t, scratchState_, scratchInputs_, qdot.subspan(own));
  };
  solvers::JacobianFunction jacobian;
  if (component_->hasJacobian())
    jacobian = [this](double t, std::span<const double> y, solvers::JacobianView J) {
      rampedInputs(t, scratchInputs_);
      fullState(t, y, scratchState_);
      component_->jacobian(t, scratchState_, scratchInputs_, J);
    };
  solvers::IntegratorOptions options = component_->integratorOptions();
  if (!stepVrs_.empty()) {
    options.quadratureRelativeTolerance = std::min(options.quadratureRelativeTolerance, kStepMassRelativeTolerance);
    std::vector<double> absolute = options.quadratureAbsoluteTolerances;
    if (absolute.empty()) absolute.assign(own, options.quadratureAbsoluteTolerance);
    absolute.resize(own + stepVrs_.size(), kStepMassAbsoluteTolerance);
    options.quadratureAbsoluteTolerances = std::move(absolute);
  }
  integrator_ = std::make_unique<solvers::StiffIntegrator>(odeCount_, own + stepVrs_.size(), std::move(rhs),
                                                           std::move(options), std::move(jacobian));
}

void ComponentModel::stepMeanRates(double t, std::span<const double> full, std::span<const double> u,
                                   std::span<double> out) const {
  component_->outputs(t, full, scratchQuadratures_, u, scratchOutputs_);
  for (std::size_t k = 0; k < stepOutputs_.size(); ++k) {
    const double y = scratchOutputs_[stepOutputs_[k]];
    if (!std::isfinite(y))
      throw std::runtime_error("'" + type_.outputs[stepOutputs_[k]] + "' is not finite at t = " + md::formatReal(t) +
                               " s within the step (its step mean must depend on the states and inputs only)");
    out[k] = y;
  }
}

std::vector<double> ComponentModel::integratorQuadratures() const {
  std::vector<double> q = q_;
  q.resize(q_.size() + stepVrs_.size(), 0.0);
  return q;
}

std::vector<double> ComponentModel::staticStepMasses(double h) const {
  std::vector<double> u(rampStart_.size()), full(x_.size());
  const StepIntegrand flows = [&](double s, std::span<double> out) {
    const double t = rampTime_ + s;
    rampedInputs(t, u);
    fullState(t, {}, full);
    stepMeanRates(t, full, u, out);
  };
  // The estimate |K15 - G7| is far above the error of K15: these bounds hold with a margin.
  return integrateOverStep(flows, stepVrs_.size(), h,
                           StepQuadratureOptions{kStepMassRelativeTolerance, kStepMassAbsoluteTolerance, 256});
}

// The ODE states y at time t within the step under way, followed by the input integrals at t:
// their values at the step's start plus the integral of their rates over the ramp to t,
// 3-point Gauss-Legendre (Abramowitz & Stegun 25.4.29: nodes (1 -+ sqrt(3/5))/2 and 1/2 of
// the interval, weights 5/18, 8/18, 5/18), exact for rates of degree <= 5 in time.
void ComponentModel::fullState(double t, std::span<const double> y, std::span<double> full) const {
  std::copy(y.begin(), y.end(), full.begin());
  const std::size_t n = x_.size(), k = n - odeCount_;
  if (k == 0) return;
  static constexpr double kNode = 0.38729833462074170;  // sqrt(3/5) / 2
  static constexpr double kNodes[3] = {0.5 - kNode, 0.5, 0.5 + kNode};
  static constexpr double kWeights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  const double h = t - rampTime_;
  // Scratch sized once (no allocation in the right-hand side).
  std::vector<double>& u = integralInputs_;
  std::vector<double>& rate = integralRates_;
  std::vector<double>& sum = integralSums_;
  u.resize(rampStart_.size());
  rate.resize(k);
  sum.assign(k, 0.0);
  for (int j = 0; j < 3; ++j) {
    const double s = kNodes[j] * h;
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = rampStart_[i] + rampRate_[i] * s;
    component_->inputIntegralRates(u, rate);
    for (std::size_t m = 0; m < k; ++m) sum[m] += kWeights[j] * rate[m];
  }
  for (std::size_t m = 0; m < k; ++m) full[odeCount_ + m] = x_[odeCount_ + m] + h * sum[m];
}

void ComponentModel::rampedInputs(double t, std::span<double> u) const {
  const double s = t - rampTime_;
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = rampStart_[i] + rampRate_[i] * s;
}

std::vector<double> ComponentModel::readInputs(const ValueStore& values) const {
  std::vector<double> u(inputVrs_.size());
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = values.reals[inputVrs_[i]];
  return u;
}

std::vector<double> ComponentModel::readRates(const fmi2::InputDerivatives& derivatives) const {
  std::vector<double> du(inputVrs_.size());
  for (std::size_t i = 0; i < du.size(); ++i) du[i] = derivatives[inputVrs_[i]];
  return du;
}

std::vector<double> ComponentModel::writeOutputs(ValueStore& values, std::span<const double> x,
                                                 std::span<const double> q, std::span<const double> u) const {
  std::vector<double> y(outputVrs_.size());
  component_->outputs(time_, x, q, u, y);
  for (std::size_t i = 0; i < y.size(); ++i) values.reals[outputVrs_[i]] = y[i];
  return y;
}

void ComponentModel::writeStepMeans(ValueStore& values, std::span<const double> y) const {
  for (std::size_t k = 0; k < stepVrs_.size(); ++k) values.reals[stepVrs_[k]] = y[stepOutputs_[k]];
}

void ComponentModel::writeStepMeans(ValueStore& values, std::span<const double> mass, double h) const {
  for (std::size_t k = 0; k < stepVrs_.size(); ++k) values.reals[stepVrs_[k]] = mass[k] / h;
}

void ComponentModel::writeCalculatedParameters(ValueStore& values, const CircuitComponent& component) const {
  std::vector<double> c(calculatedVrs_.size());
  component.calculatedParameters(c);
  for (std::size_t i = 0; i < c.size(); ++i) values.reals[calculatedVrs_[i]] = c[i];
}

void ComponentModel::calculateParameters(ValueStore& values) {
  // Initialization mode: the calculated parameters and the outputs at the initial state,
  // from a component built for the occasion (the model's own comes at exitInitialization).
  const std::unique_ptr<CircuitComponent> c = build(values);
  writeCalculatedParameters(values, *c);
  const std::vector<double> u = readInputs(values);
  std::vector<double> x(c->stateCount()), q(c->quadratureCount(), 0.0), y(outputVrs_.size());
  c->initialState(u, x);
  c->outputs(time_, x, q, u, y);
  for (std::size_t i = 0; i < y.size(); ++i) values.reals[outputVrs_[i]] = y[i];
  writeStepMeans(values, y);  // before the first step: the instantaneous flows
}

void ComponentModel::exitInitialization(ValueStore& values, double startTime) {
  adopt(build(values));
  time_ = startTime;
  lastInputs_ = readInputs(values);
  lastRates_.assign(lastInputs_.size(), 0.0);
  rampStart_ = lastInputs_;
  rampRate_ = lastRates_;
  rampTime_ = startTime;
  x_.assign(component_->stateCount(), 0.0);
  q_.assign(component_->quadratureCount(), 0.0);
  component_->initialState(lastInputs_, x_);
  for (std::size_t k = 0; k < x_.size(); ++k)
    if (!std::isfinite(x_[k]))
      throw ModelError(type_.info.modelIdentifier + ": the initial state " + std::to_string(k) +
                       " is not finite for these parameters and inputs");
  if (integrator_) integrator_->restart(time_, odeState(), integratorQuadratures());
  writeCalculatedParameters(values, *component_);
  writeStepMeans(values, writeOutputs(values, x_, q_, lastInputs_));
}

void ComponentModel::updateOutputs(ValueStore& values) {
  if (!component_) return;
  writeOutputs(values, x_, q_, readInputs(values));  // the step means stay: they are the last step's
}

void ComponentModel::doStep(ValueStore& values, const fmi2::InputDerivatives& derivatives, double currentTime,
                            double stepSize) {
  if (!component_) throw ModelError(type_.info.modelIdentifier + " is not initialized");
  const std::vector<double> u = readInputs(values);
  const std::vector<double> du = readRates(derivatives);
  const double end = currentTime + stepSize;
  rampStart_ = u;
  rampRate_ = du;
  rampTime_ = currentTime;
  std::vector<double> stepMasses;
  if (integrator_) {
    // Held inputs that changed jump, ramped ones have a kink at every step boundary: both
    // are discontinuities of the right-hand side, where CVODES' history is no use.
    const bool restart = u != lastInputs_ || anyNonzero(du) || anyNonzero(lastRates_);
    const std::vector<double> q0 = integratorQuadratures();  // the step masses from 0
    if (restart) {
      integrator_->restart(currentTime, odeState(), q0);
    } else if (!stepVrs_.empty()) {
      integrator_->setQuadratures(q0);
    }
    try {
      integrator_->advanceTo(end);
    } catch (const solvers::IntegrationFailure& e) {
      integrator_->restart(time_, odeState(), q0);  // back to the state before the step
      throw fmi2::StepDiscarded("the integrator could not complete the step from t = " +
                                md::formatReal(currentTime) + " s by " + md::formatReal(stepSize) +
                                " s (state before the step kept): " + e.what());
    }
    const std::span<const double> q = integrator_->quadratures();
    const auto own = static_cast<std::ptrdiff_t>(q_.size());
    q_.assign(q.begin(), q.begin() + own);
    stepMasses.assign(q.begin() + own, q.end());
  } else if (!stepVrs_.empty()) {
    try {
      stepMasses = staticStepMasses(stepSize);  // before x_ moves: the ramp starts from it
    } catch (const std::runtime_error& e) {
      throw fmi2::StepDiscarded("the step from t = " + md::formatReal(currentTime) + " s by " +
                                md::formatReal(stepSize) + " s (state before the step kept): " + e.what());
    }
  }
  // The input integrals at the end (from x_ at the start), then the ODE states.
  std::vector<double> next(x_.size());
  fullState(end, integrator_ ? integrator_->state() : std::span<const double>(), next);
  x_ = std::move(next);
  time_ = end;
  lastInputs_ = u;
  lastRates_ = du;
  std::vector<double> uEnd(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) uEnd[i] = u[i] + du[i] * stepSize;  // as the layer's endRamps
  writeOutputs(values, x_, q_, uEnd);
  writeStepMeans(values, stepMasses, stepSize);
}

void ComponentModel::outputDerivatives(const ValueStore& values, const fmi2::InputDerivatives& derivatives,
                                       std::vector<double>& out) {
  if (!component_) throw ModelError(type_.info.modelIdentifier + " is not initialized");
  const std::vector<double> u = readInputs(values);
  const std::vector<double> du = readRates(derivatives);
  std::vector<double> xdot(x_.size()), qdot(q_.size());
  if (!x_.empty()) component_->rates(time_, x_, u, xdot);
  if (!q_.empty()) component_->quadratureRates(time_, x_, u, qdot);
  // No state, quadrature or input moves by more than 1e-7 of its size (plus 1 in its SI
  // unit, or the absolute tolerance of a state) over eps: the slope of the outputs, not the
  // curvature of orifice laws or end stops; within [1e-12, 1e-6] s.
  const solvers::IntegratorOptions options = x_.empty() ? solvers::IntegratorOptions{} : component_->integratorOptions();
  double eps = 1e-6;
  const auto limit = [&eps](double value, double rate, double floor) {
    if (rate != 0.0) eps = std::min(eps, 1e-7 * (std::abs(value) + floor) / std::abs(rate));
  };
  for (std::size_t k = 0; k < x_.size(); ++k)
    limit(x_[k], xdot[k], k < options.absoluteTolerances.size() ? options.absoluteTolerances[k] : 1e-8);
  for (std::size_t i = 0; i < u.size(); ++i) limit(u[i], du[i], 1.0);
  eps = std::max(eps, 1e-12);
  std::vector<double> yPlus(outputVrs_.size()), yMinus(outputVrs_.size());
  std::vector<double> xs(x_.size()), qs(q_.size()), us(u.size());
  for (const double sign : {1.0, -1.0}) {
    const double dt = sign * eps;
    for (std::size_t k = 0; k < xs.size(); ++k) xs[k] = x_[k] + dt * xdot[k];
    for (std::size_t k = 0; k < qs.size(); ++k) qs[k] = q_[k] + dt * qdot[k];
    for (std::size_t i = 0; i < us.size(); ++i) us[i] = u[i] + dt * du[i];
    component_->outputs(time_ + dt, xs, qs, us, sign > 0 ? yPlus : yMinus);
  }
  for (std::size_t i = 0; i < outputVrs_.size(); ++i) out[outputVrs_[i]] = (yPlus[i] - yMinus[i]) / (2.0 * eps);
  for (const unsigned vr : stepVrs_) out[vr] = 0.0;  // piecewise constant: they move at steps only
}

void ComponentModel::saveState(fmi2::StateWriter& out) {
  if (!component_) throw ModelError(type_.info.modelIdentifier + " is not initialized: no state to save");
  out.u32(kModelStateVersion);
  out.f64(time_);
  out.f64s(x_);
  out.f64s(q_);
  out.f64s(lastInputs_);
  out.f64s(lastRates_);
  // CVODES' history cannot be written: drop it here, so that this instance continues exactly
  // as one restored from the state will.
  if (integrator_) integrator_->restart(time_, odeState(), integratorQuadratures());
}

void ComponentModel::loadState(fmi2::StateReader& in, const ValueStore& values, double) {
  const std::uint32_t version = in.u32();
  if (version != kModelStateVersion)
    in.fail("model state version " + std::to_string(version) + ", this FMU reads " +
            std::to_string(kModelStateVersion));
  // A fresh model builds its component from the state's parameters first; nothing is kept
  // until everything has been read and accepted.
  std::unique_ptr<CircuitComponent> built = component_ ? nullptr : build(values);
  const CircuitComponent& target = built ? *built : *component_;
  const double time = in.f64();
  std::vector<double> x = in.f64s(target.stateCount(), "the states");
  std::vector<double> q = in.f64s(target.quadratureCount(), "the quadratures");
  std::vector<double> lastInputs = in.f64s(inputVrs_.size(), "the last step's inputs");
  std::vector<double> lastRates = in.f64s(inputVrs_.size(), "the last step's input rates");
  in.expectEnd();
  const auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
  };
  if (!std::isfinite(time) || !finite(x) || !finite(q) || !finite(lastInputs) || !finite(lastRates))
    in.fail("a time, state or input that is not finite");
  if (built) adopt(std::move(built));
  time_ = time;
  x_ = std::move(x);
  q_ = std::move(q);
  lastInputs_ = std::move(lastInputs);
  lastRates_ = std::move(lastRates);
  if (integrator_) integrator_->restart(time_, odeState(), integratorQuadratures());
}

}  // namespace gp::circuit
