// CVODES wrapper: a stiff linear problem with a closed-form solution and a quadrature.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/stiff_integrator.hpp"

using gp::solvers::IntegratorOptions;
using gp::solvers::StiffIntegrator;

namespace {
// y' = -lambda (y - cos t) - sin t has the solution y = cos t + (y0 - 1) exp(-lambda t);
// with lambda = 1e6 it is as stiff as a tooth-space pressure. q' = y integrates to
// sin t + (y0 - 1)(1 - exp(-lambda t)) / lambda.
constexpr double kLambda = 1e6;
double exact(double t, double y0) { return std::cos(t) + (y0 - 1.0) * std::exp(-kLambda * t); }
double exactIntegral(double t, double y0) {
  return std::sin(t) + (y0 - 1.0) * (1.0 - std::exp(-kLambda * t)) / kLambda;
}
}  // namespace

TEST(StiffIntegrator, StiffLinearProblemMatchesClosedForm) {
  IntegratorOptions o;
  o.relativeTolerance = 1e-8;
  o.absoluteTolerances = {1e-10};
  o.quadratureRelativeTolerance = 1e-9;
  o.quadratureAbsoluteTolerance = 1e-12;
  StiffIntegrator integrator(1, 1, [](double t, auto y, auto ydot, auto q) {
    if (!ydot.empty()) ydot[0] = -kLambda * (y[0] - std::cos(t)) - std::sin(t);  // state rates asked
    if (!q.empty()) q[0] = y[0];                                                  // quadrature rates asked
  }, o);
  const double y0 = 3.0;
  const std::vector<double> yInit{y0}, qInit{0.0};
  integrator.restart(0.0, yInit, qInit);
  for (double t : {1e-7, 1e-5, 1e-3, 0.1, 1.0, 2.0}) {
    integrator.advanceTo(t);
    EXPECT_DOUBLE_EQ(integrator.time(), t);
    EXPECT_NEAR(integrator.state()[0], exact(t, y0), 1e-6 * std::abs(exact(t, y0)) + 1e-8) << "t = " << t;
    EXPECT_NEAR(integrator.quadratures()[0], exactIntegral(t, y0), 1e-6) << "t = " << t;
  }
  // Stiffness handled by BDF: an explicit method would need ~lambda * 2 s = 2e6 steps.
  EXPECT_LT(integrator.statistics().steps, 2000);
}

TEST(StiffIntegrator, RightHandSideFailureIsReportedNotFatal) {
  StiffIntegrator integrator(1, 0, [](double t, auto, auto ydot, auto) {
    if (t > 0.5) throw std::runtime_error("model refused the state");
    ydot[0] = 1.0;
  }, IntegratorOptions{});
  const std::vector<double> y0{0.0};
  integrator.restart(0.0, y0, {});
  EXPECT_THROW(integrator.advanceTo(1.0), gp::solvers::IntegrationFailure);
  // Usable again after a restart.
  integrator.restart(0.0, y0, {});
  integrator.advanceTo(0.25);
  EXPECT_NEAR(integrator.state()[0], 0.25, 1e-6);
}

// setQuadratures: integrals over [1, 2] and [2, 3] from zero without a restart, beside one
// that runs on (shifted by nothing), with exact stops and past them (CVODES' own time beyond
// the output time: the branch that shifts the history's value). y' = -y, q' = (y, y).
TEST(StiffIntegrator, QuadraturesSetToZeroMidwayIntegrateFromThere) {
  for (const bool exact : {true, false}) {
    IntegratorOptions o;
    o.relativeTolerance = 1e-10;
    o.absoluteTolerances = {1e-14};
    o.quadratureRelativeTolerance = 1e-10;
    o.quadratureAbsoluteTolerances = {1e-14, 1e-14};
    o.exactStops = exact;
    StiffIntegrator integrator(1, 2, [](double, auto y, auto ydot, auto q) {
      if (!ydot.empty()) ydot[0] = -y[0];
      if (!q.empty()) q[0] = q[1] = y[0];
    }, o);
    const std::vector<double> y0{1.0}, q0{0.0, 0.0};
    integrator.restart(0.0, y0, q0);
    long restarts = integrator.statistics().restarts;
    for (const double t : {1.0, 2.0, 3.0}) {
      integrator.advanceTo(t);
      EXPECT_NEAR(integrator.state()[0] / std::exp(-t), 1.0, 1e-8) << t << " exact " << exact;
      EXPECT_NEAR(integrator.quadratures()[1] / (1.0 - std::exp(-t)), 1.0, 1e-8) << t;
      if (t > 1.0) {
        EXPECT_NEAR(integrator.quadratures()[0] / (std::exp(1.0 - t) - std::exp(-t)), 1.0, 1e-8) << t;
      }
      const std::vector<double> q{0.0, integrator.quadratures()[1]};
      integrator.setQuadratures(q);
      EXPECT_EQ(integrator.quadratures()[0], 0.0);
    }
    EXPECT_EQ(integrator.statistics().restarts, restarts);  // the history was kept
  }
}

TEST(StiffIntegrator, RefusesQuadratureTolerancesOfTheWrongCount) {
  IntegratorOptions o;
  o.quadratureAbsoluteTolerances = {1e-12};
  EXPECT_THROW(StiffIntegrator(1, 2, [](double, auto, auto, auto) {}, o), std::invalid_argument);
}
