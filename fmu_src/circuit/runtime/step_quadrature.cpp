#include "circuit/runtime/step_quadrature.hpp"

#include <algorithm>
#include <cmath>

namespace gp::circuit {
namespace {

// QUADPACK QK15: Kronrod abscissae on [-1, 1] (the odd ones, 1, 3, 5, 7, are the Gauss
// nodes), their weights, and the 7-point Gauss weights of the nodes 1, 3, 5, 7.
constexpr double kNodes[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                              0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                              0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                              0.207784955007898467600689403773245, 0.0};
constexpr double kKronrod[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                                0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                                0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                                0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kGauss[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                              0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Interval {
  double begin = 0.0, end = 0.0;
  std::vector<double> integral, magnitude, error;  // per component: K15, K15 of |f|, |K15 - G7|
};

Interval rule(const StepIntegrand& f, std::size_t n, double begin, double end, std::vector<double>& scratch) {
  Interval r{begin, end, std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  const double centre = 0.5 * (begin + end), half = 0.5 * (end - begin);
  std::vector<double> gauss(n, 0.0);
  for (int j = 0; j < 8; ++j) {
    const int points = j == 7 ? 1 : 2;
    for (int side = 0; side < points; ++side) {
      f(side == 0 ? centre - half * kNodes[j] : centre + half * kNodes[j], scratch);
      for (std::size_t i = 0; i < n; ++i) {
        r.integral[i] += kKronrod[j] * scratch[i];
        r.magnitude[i] += kKronrod[j] * std::abs(scratch[i]);
        if (j % 2 == 1) gauss[i] += kGauss[j / 2] * scratch[i];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    r.integral[i] *= half;
    r.magnitude[i] *= half;
    r.error[i] = std::abs(r.integral[i] - half * gauss[i]);
  }
  return r;
}

}  // namespace

std::vector<double> integrateOverStep(const StepIntegrand& f, std::size_t n, double h,
                                      const StepQuadratureOptions& options) {
  std::vector<double> scratch(n, 0.0);
  std::vector<Interval> intervals{rule(f, n, 0.0, h, scratch)};
  std::vector<double> total(n), magnitude(n), error(n);
  for (;;) {
    std::fill(total.begin(), total.end(), 0.0);
    std::fill(magnitude.begin(), magnitude.end(), 0.0);
    std::fill(error.begin(), error.end(), 0.0);
    for (const Interval& r : intervals)
      for (std::size_t i = 0; i < n; ++i) {
        total[i] += r.integral[i];
        magnitude[i] += r.magnitude[i];
        error[i] += r.error[i];
      }
    std::vector<double> tolerance(n);
    bool met = true;
    for (std::size_t i = 0; i < n; ++i) {
      tolerance[i] = std::max(options.relative * magnitude[i], options.absolute);
      met = met && error[i] <= tolerance[i];
    }
    if (met || intervals.size() >= options.maxIntervals) return total;
    // Bisect the interval that uses most of some component's tolerance.
    std::size_t worst = 0;
    double worstShare = -1.0;
    for (std::size_t k = 0; k < intervals.size(); ++k)
      for (std::size_t i = 0; i < n; ++i) {
        const double share = tolerance[i] > 0.0 ? intervals[k].error[i] / tolerance[i]
                                                : (intervals[k].error[i] > 0.0 ? HUGE_VAL : 0.0);
        if (share > worstShare) {
          worstShare = share;
          worst = k;
        }
      }
    const Interval split = intervals[worst];
    const double mid = 0.5 * (split.begin + split.end);
    if (!(mid > split.begin && mid < split.end)) return total;  // below the resolution of s
    intervals[worst] = rule(f, n, split.begin, mid, scratch);
    intervals.push_back(rule(f, n, mid, split.end, scratch));
  }
}

}  // namespace gp::circuit
