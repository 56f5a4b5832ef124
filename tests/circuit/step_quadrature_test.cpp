// The runtime's adaptive Gauss-Kronrod quadrature (step_quadrature.hpp): exact for
// polynomials up to degree 22 on one interval (its error estimate vanishing up to degree 13,
// where the embedded Gauss rule is exact too), adaptive to 1e-10 on integrands with a kink
// and a near-singular derivative, several components at once.
#include <gtest/gtest.h>

#include <cmath>

#include "circuit/runtime/step_quadrature.hpp"

namespace gp::circuit {
namespace {

TEST(StepQuadrature, IntegratesPolynomialsOfDegree22OnOneInterval) {
  const double h = 1e-4;
  int evaluations = 0;
  const StepIntegrand f = [&](double s, std::span<double> out) {
    ++evaluations;
    const double x = s / h;
    out[0] = std::pow(x, 13);  // G7 exact as well: the estimate is 0, one interval
    out[1] = std::pow(x, 22);
  };
  const std::vector<double> r = integrateOverStep(f, 2, h, {1e-10, 0.0, 1});
  EXPECT_NEAR(r[0] / (h / 14.0), 1.0, 1e-14);
  EXPECT_NEAR(r[1] / (h / 23.0), 1.0, 1e-14);
  EXPECT_EQ(evaluations, 15);
}

TEST(StepQuadrature, AdaptsToAKinkAndASquareRoot) {
  // |s - 0.3 h| and sqrt(s / h): both have closed forms, neither is smooth on [0, h].
  const double h = 2.0;
  const StepIntegrand f = [&](double s, std::span<double> out) {
    out[0] = std::abs(s - 0.3 * h);
    out[1] = std::sqrt(s / h);
  };
  const std::vector<double> r = integrateOverStep(f, 2, h, {1e-10, 0.0, 500});
  const double kink = 0.5 * (0.3 * h) * (0.3 * h) + 0.5 * (0.7 * h) * (0.7 * h);
  EXPECT_NEAR(r[0] / kink, 1.0, 1e-10);
  EXPECT_NEAR(r[1] / (2.0 * h / 3.0), 1.0, 1e-10);
}

TEST(StepQuadrature, AnIdenticallyZeroComponentNeedsNoRefinement) {
  int evaluations = 0;
  const StepIntegrand f = [&](double, std::span<double> out) {
    ++evaluations;
    out[0] = 0.0;
  };
  EXPECT_EQ(integrateOverStep(f, 1, 1.0)[0], 0.0);
  EXPECT_EQ(evaluations, 15);
}

}  // namespace
}  // namespace gp::circuit
