// The HydraulicLine's b.m_flow_step through the zipped FMU: the mass delivered at b over a
// step against an independent fine integration of (c_b - p_b) / Zc, with c_b rebuilt here
// from the waves end a sent (a.c + 2 Zc a.m_flow at each communication point, linear in
// between, delayed by T, low-pass filtered when damped: RK4 per piece); the stored mass m
// moving by the integral of a.m_flow minus h b.m_flow_step; a line feeding a volume with its
// step mean conserving line + volume mass; the FMI semantics (instantaneous before the first
// step, untouched by inputs set afterwards, derivative 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "circuit_fmu.hpp"

namespace circuittest {
namespace {

constexpr double kP0 = 50e5;

// The waves end a sent (w = c + 2 Zc m), as the line samples them at each communication point.
struct Wave {
  double t, w;
};

// w_a at time s: the initial wave before the start, linear between the samples, the last after.
double waveAt(const std::vector<Wave>& sent, double initial, double s) {
  if (s < sent.front().t) return initial;
  if (s >= sent.back().t) return sent.back().w;
  const auto next = std::upper_bound(sent.begin(), sent.end(), s, [](double x, const Wave& w) { return x < w.t; });
  const Wave& a = *(next - 1);
  const Wave& b = *next;
  return a.w + (b.w - a.w) * (s - a.t) / (b.t - a.t);
}

struct StepFlow {
  double mass = 0.0, magnitude = 0.0;
};

// Over [t, t + h]: c_b from c0 (tau = 0: c_b = w_a(. - T)), p_b = pb0 + dpb (s - t); the mass
// delivered at b, integral of (c_b - p_b) / Zc, by RK4 on each piece between the kinks of
// w_a(. - T) (sample times + T), 400 substeps each.
StepFlow deliveredMass(const std::vector<Wave>& sent, double initial, double T, double tau, double Zc, double c0,
                       double pb0, double dpb, double t, double h) {
  std::vector<double> cuts{t};
  for (const Wave& w : sent)
    if (w.t + T > t && w.t + T < t + h) cuts.push_back(w.t + T);
  cuts.push_back(t + h);
  StepFlow r;
  double c = c0;
  const auto rates = [&](double s, double cb, double& dc, double& dm, double& cNow) {
    const double arriving = waveAt(sent, initial, s - T);
    cNow = tau == 0.0 ? arriving : cb;
    dc = tau == 0.0 ? 0.0 : (arriving - cb) / tau;
    dm = (cNow - (pb0 + dpb * (s - t))) / Zc;
  };
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const int n = 400;
    const double dt = (cuts[p + 1] - cuts[p]) / n;
    for (int k = 0; k < n; ++k) {
      const double s = cuts[p] + k * dt;
      double dc1, dm1, dc2, dm2, dc3, dm3, dc4, dm4, cn;
      rates(s, c, dc1, dm1, cn);
      rates(s + dt / 2, c + dc1 * dt / 2, dc2, dm2, cn);
      rates(s + dt / 2, c + dc2 * dt / 2, dc3, dm3, cn);
      rates(s + dt, c + dc3 * dt, dc4, dm4, cn);
      c += dt / 6 * (dc1 + 2 * dc2 + 2 * dc3 + dc4);
      const double dm = dt / 6 * (dm1 + 2 * dm2 + 2 * dm3 + dm4);
      r.mass += dm;
      r.magnitude += std::abs(dm);
    }
  }
  return r;
}

// A pressure step at b (20 bar up at t = 0, held, then ramped down), a.m_flow ramped, the
// steps not dividing the delay: every step's h b.m_flow_step against deliveredMass, and
// the stored mass against its start plus the integrals at both ends.
void expectStepMeansAreTheDeliveredMass(double damping) {
  Instance line("HydraulicLine");
  line.initialize({{"initialPressure", kP0}, {"damping", damping}, {"b.p", kP0 + 20e5}});
  const double T = line.get("delay"), Zc = line.get("Zc"), h = T / 6.5;
  const double tau = damping == 0.0 ? 0.0 : -T / std::log(damping);
  std::vector<Wave> sent;
  const double m0 = line.get("m");
  double fedA = 0.0, deliveredB = 0.0, worst = 0.0, worstSample = 0.0, largest = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double t = k * h;
    const double ma = 0.3 * std::sin(2.0 * t / T), dma = 0.6 / T * std::cos(2.0 * t / T);
    const double pb = line.get("b.p"), dpb = k < 15 ? 0.0 : -3e5 / T;
    line.set("a.m_flow", ma);
    line.setInputDerivative("a.m_flow", dma);
    line.setInputDerivative("b.p", dpb);
    sent.push_back({t, line.get("a.c") + 2.0 * Zc * ma});
    const double cb = line.get("b.c");
    line.slave().doStep(t, h);
    const StepFlow fine = deliveredMass(sent, kP0, T, tau, Zc, cb, pb, dpb, t, h);
    const double mass = line.get("b.m_flow_step") * h;
    EXPECT_NEAR(mass, fine.mass, 1e-7 * fine.magnitude) << k;
    worst = std::max(worst, std::abs(mass - fine.mass) / fine.magnitude);
    worstSample = std::max(worstSample, std::abs(line.get("b.m_flow") * h - fine.mass));
    largest = std::max(largest, fine.magnitude);
    fedA += h * (ma + 0.5 * dma * h);
    deliveredB += mass;
    EXPECT_NEAR(line.get("m"), m0 + fedA - deliveredB, 1e-12 * m0) << k;
  }
  std::printf("[ figure ] line (damping %.1f, h = T/6.5): worst |h b.m_flow_step - fine| / fine = %.1e; "
              "h b.m_flow at the step's end is off by up to %.2f of the largest step mass\n",
              damping, worst, worstSample / largest);
}

TEST(HydraulicLineStepMean, IsTheMassDeliveredAtBLossless) { expectStepMeansAreTheDeliveredMass(0.0); }
TEST(HydraulicLineStepMean, IsTheMassDeliveredAtBDamped) { expectStepMeansAreTheDeliveredMass(0.5); }

TEST(HydraulicLineStepMean, IsInstantaneousBeforeTheFirstStepAndMovesOnlyWithSteps) {
  Instance line("HydraulicLine");
  line.slave().setupExperiment(std::nullopt, 0.0, std::nullopt);
  line.slave().enterInitializationMode();
  line.set("b.p", 20e5);
  EXPECT_EQ(line.get("b.m_flow_step"), line.get("b.m_flow"));  // Initialization Mode
  EXPECT_LT(line.get("b.m_flow"), 0.0);
  line.slave().exitInitializationMode();
  EXPECT_EQ(line.get("b.m_flow_step"), line.get("b.m_flow"));
  const double T = line.get("delay");
  line.setInputDerivative("b.p", 1e8);
  line.slave().doStep(0.0, T / 4);
  const double mean = line.get("b.m_flow_step");
  EXPECT_NE(mean, line.get("b.m_flow"));
  line.set("b.p", 30e5);
  const double after = line.get("b.m_flow");  // the lazy update after an input
  EXPECT_NE(after, mean);
  EXPECT_EQ(line.get("b.m_flow_step"), mean);
  line.setInputDerivative("b.p", 1e8);
  EXPECT_EQ(line.outputDerivative("b.m_flow_step"), 0.0);
}

// A line fed at a (a.m_flow ramped) delivering its step mean into a 0.1 L HydraulicVolume
// whose pressure drives b.p (extrapolated along its output derivative), line first: the
// mass in line and volume grows by the mass fed at a, to rounding. The sampled b.m_flow in
// the same place loses mass (measured: the second run).
TEST(HydraulicLineStepMean, LineAndVolumeConserveTheFedMass) {
  for (const bool stepMean : {true, false}) {
    Instance line("HydraulicLine"), volume("HydraulicVolume");
    line.initialize({{"initialPressure", kP0}, {"damping", 0.3}, {"b.p", kP0}});
    volume.initialize({{"p_start", kP0}});
    const double T = line.get("delay"), h = T / 6.5;
    const double m0 = line.get("m") + volume.get("m");
    double fed = 0.0, worst = 0.0;
    for (int k = 0; k < 100; ++k) {
      const double t = k * h;
      const double ma = 0.5 * (1.0 - std::cos(3.0 * t / T)), dma = 1.5 / T * std::sin(3.0 * t / T);
      line.set("a.m_flow", ma);
      line.setInputDerivative("a.m_flow", dma);
      line.set("b.p", volume.get("p"));
      line.setInputDerivative("b.p", volume.outputDerivative("p"));
      line.slave().doStep(t, h);
      volume.set("inflow[1].m_flow", line.get(stepMean ? "b.m_flow_step" : "b.m_flow"));
      volume.slave().doStep(t, h);
      fed += h * (ma + 0.5 * dma * h);
      worst = std::max(worst, std::abs(line.get("m") + volume.get("m") - (m0 + fed)) / m0);
    }
    if (stepMean) {
      EXPECT_LT(worst, 1e-9);
    } else {
      EXPECT_GT(worst, 1e-6);  // the sampled flow does not conserve it
    }
    std::printf("[ figure ] line + volume, 100 steps, %s: worst |m_line + m_volume - m0 - fed| / m0 = %.1e\n",
                stepMean ? "b.m_flow_step" : "b.m_flow (sampled)", worst);
  }
}

}  // namespace
}  // namespace circuittest
