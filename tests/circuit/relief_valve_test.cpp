// ReliefValve: the steady stroke and flow against the static force balance solved here in
// closed form, pressureGain against a finite difference of that characteristic, the
// poppet's step response (natural frequency sqrt(k/m), damping ratio c / (2 sqrt(k m))), the
// end stops, and a volume filled by a constant flow settling where the valve passes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <vector>

#include "circuit/components/hydraulic_volume.hpp"
#include "circuit/components/relief_valve.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kAtm = 101325.0;
// The defaults (relief_valve.cpp), restated: the test solves with these numbers.
constexpr double kSeatD = 6e-3, kAlpha = kPi / 4, kCrack = 100e5, kK = 1e5, kMass = 0.01, kC = 10.0;
constexpr double kCd = 0.7, kXmax = 1.5e-3, kLeak = 1e-10, kRe = 1000.0;
const double kSeatArea = kPi * kSeatD * kSeatD / 4;
const double kPerStroke = kPi * kSeatD * std::sin(kAlpha);

// Static balance above the seat: dp A_s = p_crack A_s + k x + f 2 C_d (pi d sin a) x dp cos a.
double staticStroke(double dp, double f = 1.0) {
  return (dp - kCrack) * kSeatArea / (kK + f * 2.0 * kCd * kPerStroke * std::cos(kAlpha) * dp);
}

// The orifice law through pi d x sin a + A_leak, transition at the full-stroke gap's
// hydraulic diameter 2 x_max sin a, the inlet's fluid at (p_in, T).
double staticFlow(double pin, double pout, double x, double T = 323.15) {
  const fluid::FluidState s = defaultFluid().at(pin, T);
  const double dh = 2.0 * kXmax * std::sin(kAlpha);
  const double v = kRe * s.kinematicViscosity / (kCd * dh);
  const double pcr = 0.5 * s.density * v * v;
  const double dp = pin - pout;
  return kCd * (kPerStroke * x + kLeak) * std::sqrt(2.0 * s.density) * dp / std::pow(dp * dp + pcr * pcr, 0.25);
}

Harness valveAt(double pin, double pout = kAtm) {
  Harness h(reliefValveType());
  h.real("inlet.p") = pin;
  h.real("outlet.p") = pout;
  return h;
}

TEST(ReliefValve, StartsAtTheStaticBalanceWithTheOrificeFlow) {
  for (const double over : {2e5, 10e5, 40e5}) {
    const double pin = kAtm + kCrack + over;
    Harness h = valveAt(pin);
    h.initialize();
    const double x = staticStroke(pin - kAtm);
    EXPECT_NEAR(h.get("stroke") / x, 1.0, 1e-9) << over;
    EXPECT_NEAR(h.get("m_flow") / staticFlow(pin, kAtm, x), 1.0, 1e-9) << over;
    EXPECT_EQ(h.get("velocity"), 0.0);
  }
  // Figure: 10 bar above cracking, a 0.115 mm stroke passes 0.148 kg/s (10.3 L/min).
  Harness h = valveAt(kAtm + kCrack + 10e5);
  h.initialize();
  EXPECT_NEAR(h.get("stroke"), 1.153e-4, 0.001e-4);
  EXPECT_NEAR(h.get("m_flow"), 0.1477, 0.001);
}

TEST(ReliefValve, DynamicsSettleOnTheStaticBalance) {
  // From seated (below cracking) to 30 bar above: the poppet lifts, rings and settles.
  Harness h = valveAt(kAtm + 0.9 * kCrack);
  h.initialize();
  EXPECT_LT(h.get("stroke"), 0.0);  // pressed into the seat by the rest of the preload
  const double pin = kAtm + kCrack + 30e5;
  h.real("inlet.p") = pin;
  for (int i = 0; i < 400; ++i) h.step(1e-4);  // 40 ms, 20 decay times 1 / (zeta omega)
  const double x = staticStroke(pin - kAtm);
  EXPECT_NEAR(h.get("stroke") / x, 1.0, 1e-6);
  EXPECT_NEAR(h.get("m_flow") / staticFlow(pin, kAtm, x), 1.0, 1e-6);
  EXPECT_NEAR(h.get("velocity"), 0.0, 1e-6);
}

TEST(ReliefValve, PressureGainIsTheSlopeOfTheStaticCharacteristicAtCracking) {
  Harness h = valveAt(kAtm + kCrack);
  h.initialize();
  const double gain = h.get("pressureGain");
  // The characteristic just above cracking, by the component's own static balance (stops
  // included), differenced over 1 and 2 kPa of overpressure (the stroke then 0.15-0.3 um).
  const auto flowAt = [](double over) {
    Harness v = valveAt(kAtm + kCrack + over);
    v.initialize();
    return v.get("m_flow");
  };
  const double slope = (flowAt(2e3) - flowAt(1e3)) / 1e3;
  std::printf("figure: pressureGain %.6g kg/(s Pa), / finite difference %.6f\n", gain, gain / slope);
  EXPECT_NEAR(gain / slope, 1.0, 2e-3);
  // Against the closed form dm/dp = C_d pi d sin a sqrt(2 rho p_c) A_s / (k + K_jet) (+ leakage).
  const double rho = defaultFluid().at(kAtm + kCrack, 323.15).density;
  const double closed = kCd * kPerStroke * std::sqrt(2 * rho * kCrack) * staticStroke(kCrack + 1.0) / 1.0 +
                        kCd * kLeak * rho / std::sqrt(2 * rho * kCrack);
  EXPECT_NEAR(gain / closed, 1.0, 1e-6);
  EXPECT_NEAR(h.get("naturalFrequency"), std::sqrt(kK / kMass) / (2 * kPi), 1e-9);
  // Figure (printed above): 1.488e-7 kg/(s Pa), 0.15 kg/s (10 L/min) per 10 bar of override.
}

// Extrema of the sampled signal e (parabola through each local extremum and its neighbours).
struct Extremum {
  double t, value;
};
std::vector<Extremum> extrema(const std::vector<double>& e, double dt) {
  std::vector<Extremum> out;
  for (std::size_t i = 1; i + 1 < e.size(); ++i) {
    const bool peak = e[i] > e[i - 1] && e[i] >= e[i + 1], trough = e[i] < e[i - 1] && e[i] <= e[i + 1];
    if (!peak && !trough) continue;
    const double a = 0.5 * (e[i + 1] - 2 * e[i] + e[i - 1]), b = 0.5 * (e[i + 1] - e[i - 1]);
    const double s = -b / (2 * a);
    out.push_back({(static_cast<double>(i) + s) * dt, e[i] + b * s + a * s * s});
  }
  return out;
}

TEST(ReliefValve, StepResponseRingsAtTheNaturalFrequencyWithTheDampingRatio) {
  // Without flow force and with held pressures the poppet is a linear oscillator off its
  // stops: m x'' + c x' + k x = dp A_s - F_0.
  Harness h = valveAt(kAtm + kCrack + 10e5);
  h.real("flowForceFactor") = 0.0;
  h.initialize();
  const double pin = kAtm + kCrack + 20e5;
  h.real("inlet.p") = pin;
  const double x2 = staticStroke(pin - kAtm, 0.0);
  const double dt = 2e-5;
  std::vector<double> e;
  double lowest = 1.0, highest = 0.0;
  for (int i = 0; i < 1000; ++i) {  // 20 ms, 10 periods
    h.step(dt);
    e.push_back(h.get("stroke") - x2);
    lowest = std::min(lowest, h.get("stroke"));
    highest = std::max(highest, h.get("stroke"));
  }
  ASSERT_GT(lowest, 1e-6);       // never near the seat
  ASSERT_LT(highest, kXmax / 2);  // nor the upper stop
  const std::vector<Extremum> x = extrema(e, dt);
  ASSERT_GE(x.size(), 8u);
  // Half periods and the decrement between successive extrema (opposite signs).
  const int n = 6;
  const double halfPeriod = (x[n].t - x[0].t) / n;
  const double decrement = std::log(std::abs(x[0].value / x[n].value)) / n;  // per half period
  const double zeta = decrement / std::sqrt(kPi * kPi + decrement * decrement);
  const double omegaD = kPi / halfPeriod;
  const double omegaN = omegaD / std::sqrt(1.0 - zeta * zeta);
  std::printf("figure: omega_n / sqrt(k/m) = %.6f, zeta / (c / 2 sqrt(k m)) = %.6f\n", omegaN / std::sqrt(kK / kMass),
              zeta / (kC / (2.0 * std::sqrt(kK * kMass))));
  EXPECT_NEAR(omegaN / std::sqrt(kK / kMass), 1.0, 0.01);
  EXPECT_NEAR(zeta / (kC / (2.0 * std::sqrt(kK * kMass))), 1.0, 0.02);
  // The first overshoot of a step, exp(-zeta pi / sqrt(1 - zeta^2)) of the step (0.6 here).
  const double zeta0 = kC / (2.0 * std::sqrt(kK * kMass));
  EXPECT_NEAR(x[0].value / (x2 - staticStroke(kAtm + kCrack + 10e5 - kAtm, 0.0)),
              std::exp(-zeta0 * kPi / std::sqrt(1 - zeta0 * zeta0)), 0.01);
}

TEST(ReliefValve, EndStopsHoldThePoppet) {
  // 400 bar over cracking would push the spring past full stroke: the stop holds it there.
  Harness h = valveAt(kAtm + kCrack);
  h.real("flowForceFactor") = 0.0;  // (the jet force alone would hold it short of the stop)
  h.initialize();
  h.real("inlet.p") = kAtm + kCrack + 400e5;
  double highest = 0.0;
  for (int i = 0; i < 300; ++i) {
    h.step(1e-4);
    highest = std::max(highest, h.get("stroke"));
  }
  ASSERT_GT(staticStroke(kCrack + 400e5, 0.0), 5 * kXmax);  // the spring alone would not stop it
  // Resting on the stop: penetration = excess force / stop stiffness (~10 um).
  const double excess = 400e5 * kSeatArea - kK * kXmax;
  EXPECT_NEAR(h.get("stroke"), kXmax + excess / 1e8, 1e-7);
  // The impact: the poppet arrives with at most the work of the net force over the stroke,
  // v^2 <= 2 F x_max / m, and a stop of stiffness k_s, pushed by the excess force, cannot be
  // penetrated deeper than F/k_s + sqrt((F/k_s)^2 + m v^2/k_s) (undamped; observed ~1/6 of it).
  const double v2 = 2.0 * 400e5 * kSeatArea * kXmax / kMass;
  EXPECT_LT(highest - kXmax, excess / 1e8 + std::sqrt(excess * excess / 1e16 + kMass * v2 / 1e8));
  EXPECT_GT(highest - kXmax, excess / 1e8);  // it did hit the stop
  // Back to the tank pressure: the poppet returns to the seat and rests on it, pressed in by
  // the preload (F_0 / k_stop = 2.8 um).
  h.real("inlet.p") = kAtm;
  double lowest = 0.0;
  for (int i = 0; i < 300; ++i) {
    h.step(1e-4);
    lowest = std::min(lowest, h.get("stroke"));
  }
  const double preload = kCrack * kSeatArea;
  EXPECT_NEAR(h.get("stroke"), -preload / 1e8, 1e-8);
  const double back2 = 2.0 * (preload * kXmax + 0.5 * kK * kXmax * kXmax) / kMass;  // spring's work
  EXPECT_GT(lowest, -(preload / 1e8 + std::sqrt(preload * preload / 1e16 + kMass * back2 / 1e8)));
  EXPECT_NEAR(h.get("m_flow"), 0.0, 1e-12);
}

TEST(ReliefValve, RefusesAStrokeBelowItsMinimumNamingIt) {
  Harness h = valveAt(kAtm);
  h.real("stroke.max") = 1e-6;  // below the declared minimum (100 smoothing widths of the stops)
  try {
    h.initialize();
    FAIL() << "accepted stroke.max = 1 um";
  } catch (const fmi2::ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'stroke.max' = 1e-06"), std::string::npos) << e.what();
  }
}

// A constant flow into a volume guarded by the valve, coupled in-process (the valve sees the
// volume's pressure, the volume the valve's flow, every h).
struct GuardedVolume {
  double pressure, stroke, peak, swing;  // at the end; peak; max - min of p over the last 10 ms
};
GuardedVolume guard(double damping, double h, double duration) {
  Harness volume(hydraulicVolumeType());
  volume.boolean("model.thermal") = false;
  volume.real("p_start") = 95e5;
  volume.real("wall.bulkModulus") = 1e9;
  Harness valve = valveAt(95e5);
  valve.real("poppet.damping") = damping;
  volume.real("inflow[1].m_flow") = 0.2;  // kg/s, 14 L/min
  volume.initialize();
  valve.initialize();
  GuardedVolume g{0, 0, 0, 0};
  double lo = 1e9, hi = 0;
  const int steps = static_cast<int>(std::lround(duration / h));
  for (int i = 0; i < steps; ++i) {
    valve.real("inlet.p") = volume.get("p");
    valve.model().updateOutputs(valve.values());
    volume.real("outflow[1].m_flow") = valve.get("m_flow");
    volume.step(h);
    valve.step(h);
    g.peak = std::max(g.peak, volume.get("p"));
    if (volume.time() > duration - 10e-3) {
      lo = std::min(lo, volume.get("p"));
      hi = std::max(hi, volume.get("p"));
    }
  }
  g.pressure = volume.get("p");
  g.stroke = valve.get("stroke");
  g.swing = hi - lo;
  return g;
}

TEST(ReliefValve, GuardsAVolumeAtItsCharacteristicPressure) {
  // Damped (c = 20 N.s/m, zeta 0.32): settles within 40 ms where the static characteristic
  // passes the inflow, after an overshoot (poppet inertia against the volume's compliance).
  const GuardedVolume g = guard(20.0, 1e-5, 40e-3);
  const double inflow = 0.2;
  EXPECT_NEAR(staticFlow(g.pressure, kAtm, staticStroke(g.pressure - kAtm)) / inflow, 1.0, 1e-5);
  EXPECT_NEAR(g.stroke / staticStroke(g.pressure - kAtm), 1.0, 1e-5);
  EXPECT_LT(g.swing, 1.0);
  EXPECT_GT(g.peak - g.pressure, 1e3);
  // Figure: 114.6 bar for 14 L/min, 14.6 bar of override.
  EXPECT_NEAR(g.pressure, 114.60e5, 0.01e5);
  // The coupling step does not matter for the result.
  EXPECT_NEAR(guard(20.0, 2.5e-6, 40e-3).pressure, g.pressure, 1.0);
}

TEST(ReliefValve, LightlyDampedPoppetKeepsRinging) {
  // The default damping (zeta 0.16) leaves the valve-volume loop barely stable: after 60 ms
  // the pressure still swings by ~0.5 bar, the same for coupling steps of 4 and 2 us (the
  // physics, not the coupling), while c = 20 N.s/m has long settled.
  const GuardedVolume coarse = guard(10.0, 4e-6, 60e-3), fine = guard(10.0, 2e-6, 60e-3);
  EXPECT_GT(fine.swing, 2e4);
  EXPECT_NEAR(coarse.swing / fine.swing, 1.0, 0.15);
  EXPECT_LT(guard(20.0, 4e-6, 60e-3).swing, 1.0);
}

}  // namespace
}  // namespace gp::circuit::test
