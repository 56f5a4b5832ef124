// The TLM line's physics (no FMI): wave speed from the fluid and the wall, arrival after
// L / a, reflection at a closed end and at a pressure node, no reflection at a matched
// end, a steady flow at equal pressures, the stored mass against linear acoustics, the
// damping's steady state, the state's bitwise round trip and the refused long step.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "circuit/line/transmission_line.hpp"
#include "fluid/fluid_properties.hpp"

namespace gp::circuit {
namespace {

constexpr double kP0 = 50e5;  // Pa, initial pressure in these tests

LineParameters parameters() {
  LineParameters p;
  p.initialPressure = kP0;
  return p;
}

// Steps of h from the line's time to tEnd; inputs(line) gives the inputs at each point.
void run(TransmissionLine& line, double tEnd, double h, const std::function<LineInputs(const TransmissionLine&)>& inputs,
         const std::function<void(const TransmissionLine&, const LineInputs&)>& observe = {}) {
  const long n = std::lround((tEnd - line.time()) / h);
  const double t0 = line.time();
  for (long i = 0; i < n; ++i) {
    const LineInputs u = inputs(line);
    if (observe) observe(line, u);
    // Communication points t0 + i h, as a master computing them from the start.
    const double from = line.time();
    line.advance(from, t0 + static_cast<double>(i + 1) * h - from, u, {});
  }
}

TEST(LineProperties, WaveSpeedFromFluidAndWall) {
  const LineParameters p = parameters();
  const LineProperties r = lineProperties(p);
  const fluid::FluidState s = fluid::FluidModel(p.fluid).at(p.referencePressure, p.referenceTemperature);
  const double keff = 1.0 / (1.0 / s.bulkModulus + 1.0 / p.wallBulkModulus);
  EXPECT_DOUBLE_EQ(r.waveSpeed, std::sqrt(keff / s.density));
  EXPECT_DOUBLE_EQ(r.area, std::numbers::pi * 1e-4);
  EXPECT_DOUBLE_EQ(r.impedance, r.waveSpeed / r.area);
  EXPECT_DOUBLE_EQ(r.delay, p.length / r.waveSpeed);
  // ISO VG 46 at 50 degC and 100 bar with 0.5 % air at 1 atm, written out: the liquid's
  // Murnaghan tangent modulus K_0(T) + K' (p - p_atm), K_0(T) = K_40 e^(-c (T - 40 degC)),
  // in series with the air's share a (p_atm/p)^(1/n) / (n p), and the density from the
  // thermal expansion and the modulus (first order): the figures the README quotes.
  const fluid::FluidParameters& f = p.fluid;
  const double pr = p.referencePressure, patm = f.referencePressure;
  const double kLiquid = f.bulkModulus40C * std::exp(-f.bulkModulusTemperatureCoefficient * 10.0) +
                         f.bulkModulusPressureSlope * (pr - patm);
  const double airShare = f.airFraction * std::pow(patm / pr, 1.0 / f.airPolytropicExponent);
  const double kMixture = 1.0 / (1.0 / kLiquid + airShare / (f.airPolytropicExponent * pr));
  EXPECT_NEAR(s.bulkModulus, kMixture, 2e-3 * kMixture);
  EXPECT_NEAR(s.bulkModulus, 1.588e9, 0.001e9);
  const double rho = f.density15C * (1.0 - f.thermalExpansion * 35.0) * (1.0 + (pr - patm) / kLiquid);
  EXPECT_NEAR(s.density, rho, 2e-3 * rho);
  EXPECT_NEAR(r.waveSpeed, 1313.7, 0.1);  // m/s
  EXPECT_NEAR(r.delay, 1.5224e-3, 0.0001e-3);  // s, for 2 m
  EXPECT_NEAR(r.impedance, 4.1816e6, 0.0001e6);  // Pa.s/kg, 20 mm bore
  // A rigid wall gives the fluid's own wave speed; a soft hose slows the waves.
  LineParameters rigid = p;
  rigid.wallBulkModulus = 1e30;
  EXPECT_NEAR(lineProperties(rigid).waveSpeed, std::sqrt(s.bulkModulus / s.density), 1e-9);
  LineParameters hose = p;
  hose.wallBulkModulus = 1e9;
  EXPECT_NEAR(lineProperties(hose).waveSpeed, std::sqrt(1.0 / (1.0 / s.bulkModulus + 1e-9) / s.density), 1e-9);
  // The initial mass: A L rho at the reference pressure, less A L dp / a^2 at 50 bar.
  const double a = r.waveSpeed;
  EXPECT_NEAR(r.initialMass, r.area * p.length * (s.density + (kP0 - p.referencePressure) / (a * a)), 1e-15);
}

TEST(LineProperties, RefusesParametersWithoutALine) {
  const auto message = [](const LineParameters& p) {
    try {
      lineProperties(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  LineParameters p;
  p.length = 0.0;
  EXPECT_NE(message(p).find("length"), std::string::npos);
  p = {};
  p.diameter = -1.0;
  EXPECT_NE(message(p).find("diameter"), std::string::npos);
  p = {};
  p.wallBulkModulus = 0.0;
  EXPECT_NE(message(p).find("wall.bulkModulus"), std::string::npos);
  p = {};
  p.damping = 1.0;
  EXPECT_NE(message(p).find("damping"), std::string::npos);
  p = {};
  p.referencePressure = 10.0;
  EXPECT_NE(message(p).find("referencePressure"), std::string::npos);
}

// A pressure step at b against a closed end a (m_a = 0): nothing reaches a before L / a;
// then the wave doubles there (rigid end: p_a = 2 p_b - p_0), comes back inverted from the
// pressure node b and restores p_0 at a after 3 L / a: the quarter-wave resonance of
// period 4 T. Communication steps that do not divide T smear each front over one step.
TEST(TransmissionLine, PressureStepArrivesAfterTheDelayAndDoublesAtAClosedEnd) {
  for (const double stepsPerDelay : {10.0, 1.0, 7.3}) {
    TransmissionLine line(parameters(), 0.0);
    const double T = line.properties().delay;
    const double h = T / stepsPerDelay;
    const bool divides = stepsPerDelay == std::round(stepsPerDelay);
    // A step dividing T keeps the fronts sharp (every point but the one on a front
    // checked); otherwise each passage widens them (checked over the first two passages,
    // two steps either side of the fronts).
    const double margin = (divides ? 0.5 : 2.001) * h;
    const double tEnd = divides ? 8.0 * T : 4.5 * T;
    const double p1 = kP0 + 10e5;
    int checked = 0;
    run(line, tEnd, h, [&](const TransmissionLine&) { return LineInputs{0.0, p1}; },
        [&](const TransmissionLine& l, const LineInputs& u) {
          const double t = l.time(), pa = l.pressureA(u.massFlowA);
          const double phase = std::fmod(t, 4.0 * T);
          bool nearFront = false;
          for (const double front : {0.0, 1.0, 3.0, 4.0}) nearFront |= std::abs(phase - front * T) < margin;
          if (t > 0.0 && !nearFront) {
            const double expected = (phase > T && phase < 3.0 * T) ? 2.0 * p1 - kP0 : kP0;
            EXPECT_NEAR(pa, expected, 1e-9 * p1) << "t/T = " << t / T << ", " << stepsPerDelay << " steps per delay";
            ++checked;
          }
          if (t < T * (1.0 - 1e-12)) {
            EXPECT_EQ(pa, kP0) << "before the arrival, t/T = " << t / T;
          }
        });
    EXPECT_GT(checked, stepsPerDelay == 1.0 ? 1 : divides ? 4 : 15);
  }
}

// Terminated with its characteristic impedance at a (a resistor Zc to a tank at p_0,
// m_a = -(p_a - p_0)/Zc, with p_a = c_a + Zc m_a: m_a = (p_0 - c_a) / (2 Zc)), the line
// sends nothing back: the flow into b stays (p_1 - p_0)/Zc from the start, and a sees the
// step p_1 after L / a, not doubled.
TEST(TransmissionLine, MatchedEndDoesNotReflect) {
  TransmissionLine line(parameters(), 0.0);
  const double T = line.properties().delay, Zc = line.properties().impedance;
  const double p1 = kP0 + 10e5;
  const auto matched = [&](const TransmissionLine& l) {
    return LineInputs{(kP0 - l.characteristics().a) / (2.0 * Zc), p1};
  };
  run(line, 10.0 * T, T / 10.0, matched, [&](const TransmissionLine& l, const LineInputs& u) {
    EXPECT_NEAR(-l.massFlowIntoLineB(u.pressureB), -(p1 - kP0) / Zc, 1e-12 * (p1 - kP0) / Zc) << l.time() / T;
    if (l.time() > T * 1.2) {
      EXPECT_NEAR(l.pressureA(u.massFlowA), p1, 1e-9 * p1) << l.time() / T;
    }
  });
}

TEST(TransmissionLine, SteadyFlowPassesAtEqualPressures) {
  LineParameters p = parameters();
  p.initialMassFlow = 0.8;  // kg/s, ~55 L/min
  TransmissionLine line(p, 0.0);
  const double T = line.properties().delay;
  run(line, 20.0 * T, T / 6.0, [&](const TransmissionLine&) { return LineInputs{0.8, kP0}; },
      [&](const TransmissionLine& l, const LineInputs& u) {
        EXPECT_NEAR(l.pressureA(u.massFlowA), kP0, 1e-9 * kP0);
        EXPECT_NEAR(-l.massFlowIntoLineB(u.pressureB), 0.8, 1e-9);
      });
  EXPECT_NEAR(line.storedMass(), line.properties().initialMass, 1e-12 * line.properties().initialMass);
}

// Mass against linear acoustics (d rho = dp / a^2 over the volume A L, so a pressure dp
// over the whole line stores A L dp / a^2 = T dp / Zc). After a step dp at b against the
// closed end a, the line holds p_0 + 2 dp everywhere at t = 2 T (the maximum) and p_0
// again at 4 T. Fed with q at a into a node at p_0: the wave p_0 + Zc q fills the line
// (q T at T), the inverted reflection empties it (0 at 2 T), p_0 - Zc q follows (-q T at
// 3 T), 0 at 4 T. The start's front is sharp; a front the history re-samples arrives up to
// half a step early (linear interpolation between the samples around it), hence one
// step's worth of its flow jump as the tolerance after the first passage.
TEST(TransmissionLine, StoredMassFollowsLinearAcoustics) {
  TransmissionLine line(parameters(), 0.0);
  const double T = line.properties().delay, Zc = line.properties().impedance;
  const double A = line.properties().area, L = 2.0, a = line.properties().waveSpeed;
  const double dp = 10e5, m0 = line.properties().initialMass;
  const double h = T / 64.0;
  const auto step = [&](const TransmissionLine&) { return LineInputs{0.0, kP0 + dp}; };
  run(line, 2.0 * T, h, step);
  EXPECT_NEAR(line.storedMass() - m0, 2.0 * A * L * dp / (a * a), 1e-9 * A * L * dp / (a * a));
  EXPECT_NEAR(line.storedMass() - m0, 2.0 * T * dp / Zc, 1e-9 * T * dp / Zc);
  run(line, 4.0 * T, h, step);
  EXPECT_NEAR(line.storedMass() - m0, 0.0, 1.001 * h * 2.0 * dp / Zc);
  TransmissionLine fed(parameters(), 0.0);
  const double q = 0.5;
  const auto feed = [&](const TransmissionLine&) { return LineInputs{q, kP0}; };
  for (const auto& [periods, expected, tolerance] :
       {std::tuple{1.0, q * T, 1e-9 * q * T}, {2.0, 0.0, 1e-9 * q * T}, {3.0, -q * T, 1.001 * 2.0 * q * h},
        {4.0, 0.0, 1.001 * 2.0 * q * h}}) {
    run(fed, periods * T, h, feed);
    EXPECT_NEAR(fed.storedMass() - m0, expected, tolerance) << "t = " << periods << " T";
  }
}

// Damping: the resonance decays, the pressure at the closed end settles at the node's,
// and the stored mass at dp (T + tau) / Zc, tau = -T / ln(alpha) the delay the low-pass
// adds. The filter is solved exactly; what remains of the communication step is the
// sampling of the history, second order in h (measured: 1.1e-3, 8.6e-4, 2.1e-4, 1.3e-5
// relative at T/h = 3.7, 8, 16, 64).
TEST(TransmissionLine, DampedLineSettlesAtTheNodePressure) {
  std::vector<double> errors;
  for (const double stepsPerDelay : {3.7, 16.0, 64.0}) {
    LineParameters p = parameters();
    p.damping = 0.3;
    TransmissionLine line(p, 0.0);
    const double T = line.properties().delay, Zc = line.properties().impedance;
    const double h = T / stepsPerDelay, dp = 10e5;
    run(line, 400.0 * T, h, [&](const TransmissionLine&) { return LineInputs{0.0, kP0 + dp}; });
    EXPECT_NEAR(line.pressureA(0.0), kP0 + dp, 1e-6 * dp);
    EXPECT_NEAR(line.massFlowIntoLineB(kP0 + dp), 0.0, 1e-6 * dp / Zc);
    const double tau = -T / std::log(0.3);
    const double expected = dp * (T + tau) / Zc;
    const double gain = line.storedMass() - line.properties().initialMass;
    EXPECT_NEAR(gain, expected, 2e-3 * expected) << stepsPerDelay;
    errors.push_back(std::abs(gain / expected - 1.0));
  }
  EXPECT_LT(errors[2], errors[1] / 10.0);  // 4x finer: at least 10x closer (second order)
}

TEST(TransmissionLine, RefusesAStepLongerThanTheDelay) {
  TransmissionLine line(parameters(), 0.0);
  const double T = line.properties().delay;
  try {
    line.advance(0.0, 1.01 * T, {0.0, kP0}, {});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the line's delay"), std::string::npos) << e.what();
  }
  EXPECT_EQ(line.time(), 0.0);  // refused before anything changed
  line.advance(0.0, T, {0.0, kP0}, {});  // exactly one delay is fine
}

TEST(TransmissionLine, StateRoundTripContinuesBitwise) {
  LineParameters p = parameters();
  p.damping = 0.2;
  TransmissionLine line(p, 0.0);
  const double T = line.properties().delay;
  const auto inputs = [&](const TransmissionLine& l) {
    return LineInputs{0.3 * std::sin(l.time() / T), kP0 + 1e5 * std::cos(0.7 * l.time() / T)};
  };
  run(line, 3.3 * T, T / 9.0, inputs);
  TransmissionLine copy(p, 0.0);
  copy.restore(line.serialize());
  run(line, 7.0 * T, T / 9.0, inputs);
  run(copy, 7.0 * T, T / 9.0, inputs);
  EXPECT_EQ(copy.serialize(), line.serialize());
  EXPECT_THROW(copy.restore(std::vector<double>{1.0, 2.0}), std::invalid_argument);
}

// The rates of the characteristics against the change over the next (short) step.
TEST(TransmissionLine, CharacteristicRatesPredictTheNextStep) {
  for (const double alpha : {0.0, 0.4}) {
    LineParameters p = parameters();
    p.damping = alpha;
    TransmissionLine line(p, 0.0);
    const double T = line.properties().delay;
    const auto inputs = [&](const TransmissionLine& l) {
      return LineInputs{0.3 * std::sin(3.0 * l.time() / T), kP0 + 1e5 * std::cos(2.0 * l.time() / T)};
    };
    run(line, 2.5 * T, T / 50.0, inputs);
    const LineInputs u = inputs(line);
    const LineCharacteristics rate = line.characteristicRates(u);
    const LineCharacteristics before = line.characteristics();
    const double h = T / 1000.0;
    TransmissionLine probe = line;
    probe.advance(probe.time(), h, u, {});
    const double scale = 1e5 * 3.0 / T;  // Pa/s, the size of the rates here
    EXPECT_NEAR((probe.characteristics().a - before.a) / h, rate.a, 0.02 * scale) << alpha;
    EXPECT_NEAR((probe.characteristics().b - before.b) / h, rate.b, 0.02 * scale) << alpha;
    EXPECT_GT(std::abs(rate.a) + std::abs(rate.b), 0.05 * scale);  // not trivially zero
  }
}

}  // namespace
}  // namespace gp::circuit
