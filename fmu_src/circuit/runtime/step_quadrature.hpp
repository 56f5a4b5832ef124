// Adaptive Gauss-Kronrod quadrature of a vector-valued function over one communication
// step, for the step means of a component that CVODES does not integrate (static
// components, input integrals only): with ramped inputs their flows vary within the step
// along laws that are no polynomials in time (orifice laws), so a fixed rule is not exact.
//
// The 15-point Kronrod rule and its embedded 7-point Gauss rule (Piessens, de Doncker-
// Kapenga, Ueberhuber, Kahaner, QUADPACK, Springer 1983, routine QK15), |K15 - G7| per
// interval as the error estimate (pessimistic: K15 is far more accurate than G7 for smooth
// integrands); the interval with the largest estimate relative to its tolerance is bisected
// until every component meets its tolerance or maxIntervals is reached. Deterministic.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace gp::circuit {

struct StepQuadratureOptions {
  // Per component: |error| <= max(relative * integral of |f|, absolute).
  double relative = 1e-10;
  double absolute = 0.0;
  std::size_t maxIntervals = 256;
};

// f(s, out) writes the n integrands at s in [0, h] (the time since the step's start).
using StepIntegrand = std::function<void(double s, std::span<double> out)>;

// The integrals over [0, h] of the n components of f.
std::vector<double> integrateOverStep(const StepIntegrand& f, std::size_t n, double h,
                                      const StepQuadratureOptions& options = {});

}  // namespace gp::circuit
