#include "circuit/runtime/component_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "model_description/xml_writer.hpp"

namespace gp::circuit {
namespace {

using fmi2::ModelError;
using fmi2::ValueStore;

// 1: time, states, quadratures, last inputs, last input rates.
constexpr std::uint32_t kModelStateVersion = 1;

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
  inputVrs_ = referencesOf(type_.info, type_.inputs, md::Causality::input, "input");
  outputVrs_ = referencesOf(type_.info, type_.outputs, md::Causality::output, "output");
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
  if (c->stateCount() > 0 && c->integratorOptions().absoluteTolerances.size() > c->stateCount())
    throw std::logic_error(type_.info.modelIdentifier + ": more absolute tolerances than states");
  return c;
}

// Takes `component` as the model's, with a fresh integrator of its size.
void ComponentModel::adopt(std::unique_ptr<CircuitComponent> component) {
  integrator_.reset();
  component_ = std::move(component);
  const std::size_t n = component_->stateCount();
  if (n == 0) return;
  solvers::RightHandSide rhs = [this](double t, std::span<const double> x, std::span<double> xdot,
                                      std::span<double> qdot) {
    rampedInputs(t, scratchInputs_);
    if (!xdot.empty()) component_->rates(t, x, scratchInputs_, xdot);
    if (!qdot.empty()) component_->quadratureRates(t, x, scratchInputs_, qdot);
  };
  solvers::JacobianFunction jacobian;
  if (component_->hasJacobian())
    jacobian = [this](double t, std::span<const double> x, solvers::JacobianView J) {
      rampedInputs(t, scratchInputs_);
      component_->jacobian(t, x, scratchInputs_, J);
    };
  integrator_ = std::make_unique<solvers::StiffIntegrator>(n, component_->quadratureCount(), std::move(rhs),
                                                           component_->integratorOptions(), std::move(jacobian));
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

void ComponentModel::writeOutputs(ValueStore& values, std::span<const double> x, std::span<const double> q,
                                  std::span<const double> u) const {
  std::vector<double> y(outputVrs_.size());
  component_->outputs(time_, x, q, u, y);
  for (std::size_t i = 0; i < y.size(); ++i) values.reals[outputVrs_[i]] = y[i];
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
  if (integrator_) integrator_->restart(time_, x_, q_);
  writeCalculatedParameters(values, *component_);
  writeOutputs(values, x_, q_, lastInputs_);
}

void ComponentModel::updateOutputs(ValueStore& values) {
  if (!component_) return;
  writeOutputs(values, x_, q_, readInputs(values));
}

// The quadratures of a static component: 3-point Gauss-Legendre on [t, t + h] (Abramowitz &
// Stegun 25.4.29), nodes at h (1 -+ sqrt(3/5)) / 2 and h / 2, weights 5/18, 8/18, 5/18.
void ComponentModel::integrateStaticQuadratures(std::span<const double> u, std::span<const double> du, double t,
                                                double h) {
  const std::size_t nq = q_.size();
  if (nq == 0) return;
  static constexpr double kNode = 0.38729833462074170;  // sqrt(3/5) / 2
  const double nodes[3] = {0.5 - kNode, 0.5, 0.5 + kNode};
  const double weights[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  std::vector<double> ui(u.size()), rate(nq), sum(nq, 0.0);
  for (int k = 0; k < 3; ++k) {
    const double s = nodes[k] * h;
    for (std::size_t i = 0; i < u.size(); ++i) ui[i] = u[i] + du[i] * s;
    component_->quadratureRates(t + s, {}, ui, rate);
    for (std::size_t j = 0; j < nq; ++j) sum[j] += weights[k] * rate[j];
  }
  for (std::size_t j = 0; j < nq; ++j) q_[j] += h * sum[j];
}

void ComponentModel::doStep(ValueStore& values, const fmi2::InputDerivatives& derivatives, double currentTime,
                            double stepSize) {
  if (!component_) throw ModelError(type_.info.modelIdentifier + " is not initialized");
  const std::vector<double> u = readInputs(values);
  const std::vector<double> du = readRates(derivatives);
  const double end = currentTime + stepSize;
  if (integrator_) {
    // Held inputs that changed jump, ramped ones have a kink at every step boundary: both
    // are discontinuities of the right-hand side, where CVODES' history is no use.
    const bool restart = u != lastInputs_ || anyNonzero(du) || anyNonzero(lastRates_);
    rampStart_ = u;
    rampRate_ = du;
    rampTime_ = currentTime;
    if (restart) integrator_->restart(currentTime, x_, q_);
    try {
      integrator_->advanceTo(end);
    } catch (const solvers::IntegrationFailure& e) {
      integrator_->restart(time_, x_, q_);  // back to the state before the step
      throw fmi2::StepDiscarded("the integrator could not complete the step from t = " +
                                md::formatReal(currentTime) + " s by " + md::formatReal(stepSize) +
                                " s (state before the step kept): " + e.what());
    }
    const std::span<const double> x = integrator_->state(), q = integrator_->quadratures();
    x_.assign(x.begin(), x.end());
    q_.assign(q.begin(), q.end());
  } else {
    integrateStaticQuadratures(u, du, currentTime, stepSize);
  }
  time_ = end;
  lastInputs_ = u;
  lastRates_ = du;
  std::vector<double> uEnd(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) uEnd[i] = u[i] + du[i] * stepSize;  // as the layer's endRamps
  writeOutputs(values, x_, q_, uEnd);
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
  if (integrator_) integrator_->restart(time_, x_, q_);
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
  if (integrator_) integrator_->restart(time_, x_, q_);
}

}  // namespace gp::circuit
