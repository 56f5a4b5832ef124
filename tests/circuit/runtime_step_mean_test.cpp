// The runtime's step means for any component that declares one (ComponentType::stepMeans):
// toy components with closed forms, an exponential decay through CVODES (held steps keep
// its history: the step masses set to zero without a restart) and a cubic of a ramped input
// without states (Gauss-Kronrod); a step mean that reads the quadratures is refused by
// name, a declaration without its table row is a programming error.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "circuit/runtime/circuit_variables.hpp"
#include "component_harness.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit::test {
namespace {

constexpr double kTau = 2e-4, kGain = 3.0;

// x' = -x / tau from x0 = u, y = k x (or y = q with readsQuadrature, q' = x).
class Decay final : public CircuitComponent {
 public:
  explicit Decay(bool readsQuadrature) : readsQuadrature_(readsQuadrature) {}
  std::size_t stateCount() const override { return 1; }
  std::size_t quadratureCount() const override { return 1; }
  void initialState(Values u, Out x0) const override { x0[0] = u[0]; }
  void rates(double, Values x, Values, Out xdot) const override { xdot[0] = -x[0] / kTau; }
  void quadratureRates(double, Values x, Values, Out qdot) const override { qdot[0] = x[0]; }
  void outputs(double, Values x, Values q, Values, Out y) const override {
    y[0] = readsQuadrature_ ? q[0] : kGain * x[0];
  }
  solvers::IntegratorOptions integratorOptions() const override {
    solvers::IntegratorOptions o;
    o.relativeTolerance = 1e-10;
    o.absoluteTolerances = {1e-14};
    return o;
  }

 private:
  bool readsQuadrature_;
};

// No states: y = u^3.
class Cubic final : public CircuitComponent {
 public:
  std::size_t stateCount() const override { return 0; }
  void outputs(double, Values, Values, Values u, Out y) const override { y[0] = u[0] * u[0] * u[0]; }
};

ComponentType toyType(std::function<std::unique_ptr<CircuitComponent>()> make, bool withRow = true) {
  ComponentType type;
  type.info = componentInfo("Toy", "a toy component with a step mean");
  const md::Variable y = models::realOutput("y", "kg/s", "", {"u"}, "output");
  type.info.variables = {models::realInput("u", 1.0, "1", "", {}, "input"), y};
  if (withRow) type.info.variables.push_back(stepMeanOutput(y));
  type.info.assignValueReferences();
  type.inputs = {"u"};
  type.outputs = {"y"};
  type.stepMeans = {"y"};
  type.build = [make](const ParameterReader&) { return make(); };
  return type;
}

TEST(RuntimeStepMean, DecayThroughCvodesIsTheClosedFormOverHeldSteps) {
  Harness h(toyType([] { return std::make_unique<Decay>(false); }));
  h.real("u") = 2.0;
  h.initialize();
  EXPECT_EQ(h.get("y_step"), kGain * 2.0);  // before the first step: the instantaneous value
  const double step = 1e-4;
  double worst = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double x0 = h.model().state()[0];
    h.step(step);
    const double exact = kGain * x0 * kTau * (1.0 - std::exp(-step / kTau));
    EXPECT_NEAR(h.get("y_step") * step / exact, 1.0, 1e-8) << k;
    worst = std::max(worst, std::abs(h.get("y_step") * step / exact - 1.0));
  }
  EXPECT_EQ(h.model().statistics().restarts, 1);  // at initialization only: the history was kept
  // The component's own quadrature (q' = x) is not disturbed by the resets.
  EXPECT_NEAR(h.model().quadratures()[0] / (2.0 * kTau * (1.0 - std::exp(-10 * step / kTau))), 1.0, 1e-8);
  std::printf("[ figure ] toy decay through CVODES, 10 held steps: worst step mass / closed form - 1 = %.1e\n", worst);
}

TEST(RuntimeStepMean, CubicOfARampedInputIsTheClosedForm) {
  Harness h(toyType([] { return std::make_unique<Cubic>(); }));
  h.real("u") = 0.5;
  h.initialize();
  const double step = 1e-3, rate = 1500.0;  // u from 0.5 to 2 over the step
  h.ramp("u", rate);
  h.step(step);
  const double u1 = 0.5 + rate * step;
  const double exact = (std::pow(u1, 4) - std::pow(0.5, 4)) / (4.0 * rate);
  EXPECT_NEAR(h.get("y_step") * step / exact, 1.0, 1e-14);
  EXPECT_EQ(h.get("y"), u1 * u1 * u1);
}

TEST(RuntimeStepMean, AStepMeanThatReadsTheQuadraturesIsRefusedByName) {
  Harness h(toyType([] { return std::make_unique<Decay>(true); }));
  h.initialize();
  try {
    h.step(1e-4);
    FAIL() << "not refused";
  } catch (const fmi2::StepDiscarded& e) {
    EXPECT_NE(std::string(e.what()).find("'y' is not finite"), std::string::npos) << e.what();
  }
}

TEST(RuntimeStepMean, ADeclarationWithoutItsRowIsAProgrammingError) {
  EXPECT_THROW(Harness(toyType([] { return std::make_unique<Cubic>(); }, false)), std::logic_error);
}

}  // namespace
}  // namespace gp::circuit::test
