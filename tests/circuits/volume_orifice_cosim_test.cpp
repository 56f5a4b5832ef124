// A HydraulicVolume fed by an ideal flow source (its input inflow[1].m_flow left unconnected,
// its start value Q bound as a parameter) and drained by an Orifice to a PressureSource tank,
// co-simulated by fmumaster (jacobi, gauss-seidel) through the core API, against:
//   (a) the steady pressure p_tank + (Q/(C_d A))^2 / (2 rho), rho at the upstream state;
//   (b) the same ODE integrated here (volume_orifice_reference.hpp, RK4), itself checked
//       against the closed form of the constant-property ODE as a bracket, band by band;
//   (c) the first-order convergence of the coupling error with the communication step.
// The volume is isothermal: its mass is the exact integral of the held inputs, so the
// co-simulation is the explicit Euler method in the mass, and the coupling error is all the
// error there is (the FMUs' own: a Newton iteration to 1e-14).
//
// The circuit (chosen, plausible): Q = 1.7 kg/s (~120 L/min), 0.5 L of steel-walled volume,
// a 5 mm orifice at the default C_d 0.7 and Re_cr 1000, oil at 80 degC (default VG 46 with
// 0.5 % air), a 1 bar tank: ~91 bar rise, tau ~3.5 ms. Hot oil and a large orifice keep the
// laminar regularisation small (its transition pressure p_cr ~ 6 kPa): it raises the steady
// pressure by (p_cr/dp)^2/2 ~ 2e-7 of the rise. With the Orifice's default 2 mm at 50 degC and
// 80 bar, p_cr is 2.7 bar and the shift 5.6e-4: there the turbulent closed form is not the
// steady state to 1e-6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "circuit_system.hpp"
#include "volume_orifice_reference.hpp"

namespace circuittest {
namespace {

using fmumaster::CosimAlgorithm;
using fmumaster::CosimSettings;

constexpr VolumeOrificeCircuit kCircuit{
    .sourceMassFlow = 1.7,
    .referenceVolume = 5e-4,
    .wallBulkModulus = 2.1e10,
    .orificeDiameter = 5e-3,
    .dischargeCoefficient = 0.7,
    .criticalReynolds = 1000.0,
    .tankPressure = 1e5,
    .temperature = 353.15,
};

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string circuitSsd(const VolumeOrificeCircuit& c) {
  const std::vector<CircuitComponent> components{
      {"volume",
       "HydraulicVolume",
       {{"outflow[1].m_flow", "input"}, {"p", "output"}, {"T", "output"}},
       {{"model.thermal", "false", "Boolean"},
        {"V0", number(c.referenceVolume)},
        {"wall.bulkModulus", number(c.wallBulkModulus)},
        {"p_start", number(c.tankPressure)},
        {"T_start", number(c.temperature)},
        {"inflow[1].m_flow", number(c.sourceMassFlow)}}},  // the ideal flow source
      {"orifice",
       "Orifice",
       {{"inlet.p", "input"}, {"outlet.p", "input"}, {"inlet.T", "input"}, {"outlet.T", "input"}, {"m_flow", "output"}},
       {{"diameter", number(c.orificeDiameter)},
        {"dischargeCoefficient", number(c.dischargeCoefficient)},
        {"criticalReynolds", number(c.criticalReynolds)}}},
      {"tank",
       "PressureSource",
       {{"inflow[1].m_flow", "input"}, {"p", "output"}, {"T", "output"}},
       {{"p_set", number(c.tankPressure)}, {"T_set", number(c.temperature)}}},
  };
  const std::vector<CircuitConnection> connections{
      {"volume.p", "orifice.inlet.p"},          {"tank.p", "orifice.outlet.p"},
      {"volume.T", "orifice.inlet.T"},          {"tank.T", "orifice.outlet.T"},
      {"orifice.m_flow", "volume.outflow[1].m_flow"}, {"orifice.m_flow", "tank.inflow[1].m_flow"},
  };
  return ssdText("volume_orifice", components, connections);
}

const std::vector<std::string> kPorts{"volume.p", "volume.m", "orifice.m_flow", "tank.m_net"};

class VolumeOrificeCosim : public ::testing::Test {
 protected:
  // One reference for the whole suite: the steady states, tau, and the transient on a fine
  // grid (kFine points per coarsest communication step).
  static constexpr int kCoarseSteps = 100;  // the transient over 100 h0 = 10 tau
  static constexpr int kFine = 80;

  static void SetUpTestSuite() {
    reference_ = std::make_unique<VolumeOrificeReference>(kCircuit);
    tau_ = reference_->timeConstant();
    h0_ = tau_ / 10.0;
    fine_ = reference_->transient(h0_ / kFine, kCoarseSteps * kFine, 1);
    folder_ = std::make_unique<CircuitFolder>(std::vector<std::string>{"HydraulicVolume", "Orifice", "PressureSource"});
    ssd_ = folder_->write("volume_orifice.ssd", circuitSsd(kCircuit));
  }
  static void TearDownTestSuite() {
    folder_.reset();
    reference_.reset();
  }

  static Trajectory run(CosimAlgorithm algorithm, double h, int steps) {
    CosimSettings s;
    s.algorithm = algorithm;
    s.startTime = 0.0;
    s.stopTime = steps * h;
    s.stepSize = h;
    Trajectory t = cosimulate(ssd_, s, kPorts);
    EXPECT_EQ(t.stats.steps, steps);
    return t;
  }
  // Max over the communication points of |p - p_reference| for a run with h = h0 / divisor.
  static double maxError(const Trajectory& t, int divisor) {
    const int stride = kFine / divisor;
    double worst = 0.0;
    const std::vector<double>& p = t["volume.p"];
    for (std::size_t k = 0; k < p.size(); ++k) worst = std::max(worst, std::abs(p[k] - fine_[k * stride]));
    return worst;
  }
  static double rise() { return reference_->regularisedSteadyPressure() - kCircuit.tankPressure; }

  static inline std::unique_ptr<VolumeOrificeReference> reference_;
  static inline double tau_ = 0.0, h0_ = 0.0;
  static inline std::vector<double> fine_;
  static inline std::unique_ptr<CircuitFolder> folder_;
  static inline fs::path ssd_;
};

TEST_F(VolumeOrificeCosim, SteadyPressureIsTheTurbulentClosedFormWithTheUpstreamDensity) {
  const VolumeOrificeReference& ref = *reference_;
  const double turbulent = ref.turbulentSteadyPressure(), regularised = ref.regularisedSteadyPressure();
  const double rho = ref.fluid().at(turbulent, kCircuit.temperature).density;
  const double q = kCircuit.sourceMassFlow / (kCircuit.dischargeCoefficient * ref.area());
  ASSERT_NEAR(turbulent, kCircuit.tankPressure + q * q / (2.0 * rho), 1e-9);  // the fixed point of rho(p)
  // The laminar regularisation's shift of the steady state, and its first-order estimate
  // (p_cr/dp)^2/2 (the rho change over the shift is dp/K ~ 0.6 % of it).
  const double dp = turbulent - kCircuit.tankPressure;
  const double pcr = ref.transitionPressure(regularised);
  const double shift = (regularised - turbulent) / dp;
  EXPECT_NEAR(shift / (0.5 * (pcr / dp) * (pcr / dp)), 1.0, 0.01);
  EXPECT_GT(shift, 0.0);
  EXPECT_LT(shift, 3e-7) << "the regularisation is not negligible against the 1e-6 of the closed form";

  // 40 tau at h = tau/10: the Euler map's transient decays by 0.9 per step, to ~1e-18.
  const Trajectory t = run(CosimAlgorithm::jacobi, h0_, 400);
  const double p = t["volume.p"].back();
  const double closedFormError = (p - turbulent) / dp, exactError = (p - regularised) / dp;
  std::printf("steady: Q %.3g kg/s, rise %.6g Pa, rho %.6f kg/m3, p_cr %.4g Pa, regularisation shift %.3g of the rise;\n"
              "  FMU - closed form %.3g, FMU - regularised root %.3g of the rise; tau %.4g ms\n",
              kCircuit.sourceMassFlow, dp, rho, pcr, shift, closedFormError, exactError, tau_ * 1e3);
  EXPECT_LE(std::abs(closedFormError), 1e-6);
  EXPECT_LE(std::abs(exactError), 1e-10);  // the discrete map's fixed point is the exact steady state
  EXPECT_NEAR(t["orifice.m_flow"].back(), kCircuit.sourceMassFlow, 1e-12 * kCircuit.sourceMassFlow);
  EXPECT_NEAR(t["volume.m"].back(), ref.mass(p), 1e-13 * ref.mass(p));
}

// The reference itself: RK4 converged (against half the step), and between the closed forms
// of the constant-property ODE with each band's extreme properties. With a(p) = 1/C(p) =
// K_eff/(rho V) and b(p) = m_orifice(p)/sqrt(p - p_tank) both rising with p (asserted on the
// samples), the rate a(p) (Q - b(p) u) lies between a_lo (Q - b_hi u) and a_hi (Q - b_lo u) in
// a band, so the time the reference takes to cross it lies between those closed forms' times.
TEST_F(VolumeOrificeCosim, ReferenceIsConvergedAndWithinTheConstantPropertyClosedForms) {
  const VolumeOrificeReference& ref = *reference_;
  const std::vector<double> half = ref.transient(h0_ / kFine, kCoarseSteps * kFine, 2);
  double selfError = 0.0;
  for (std::size_t k = 0; k < fine_.size(); ++k) selfError = std::max(selfError, std::abs(half[k] - fine_[k]));
  std::printf("reference: RK4 dt = tau/%d against tau/%d: %.3g of the rise\n", 10 * kFine, 20 * kFine,
              selfError / rise());
  EXPECT_LT(selfError, 1e-9 * rise());

  const double pt = kCircuit.tankPressure, q = kCircuit.sourceMassFlow, dt = h0_ / kFine;
  const auto crossing = [&](double p) {  // first time the reference reaches p, interpolated
    for (std::size_t k = 1; k < fine_.size(); ++k)
      if (fine_[k] >= p) return dt * (static_cast<double>(k - 1) + (p - fine_[k - 1]) / (fine_[k] - fine_[k - 1]));
    ADD_FAILURE() << "the reference never reaches " << p;
    return 0.0;
  };
  const int bands = 16, samples = 64;
  const double s0 = 0.1, s1 = 0.99;  // u / u_steady, from 1 % to 98 % of the rise
  for (int i = 0; i < bands; ++i) {
    const double ua = std::sqrt(rise()) * (s0 + (s1 - s0) * i / bands);
    const double ub = std::sqrt(rise()) * (s0 + (s1 - s0) * (i + 1) / bands);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double aLo = kInf, aHi = 0.0, bLo = kInf, bHi = 0.0, aPrev = 0.0, bPrev = 0.0;
    for (int j = 0; j <= samples; ++j) {
      const double u = ua + (ub - ua) * j / samples, p = pt + u * u;
      const double a = 1.0 / ref.capacitance(p), b = ref.orificeFlow(p) / u;
      EXPECT_GT(a, aPrev) << "a(p) not rising at " << p;
      EXPECT_GT(b, bPrev) << "b(p) not rising at " << p;
      aPrev = a, bPrev = b;
      aLo = std::min(aLo, a), aHi = std::max(aHi, a), bLo = std::min(bLo, b), bHi = std::max(bHi, b);
    }
    const double fast = constantPropertyTime(aHi, bLo, q, ub) - constantPropertyTime(aHi, bLo, q, ua);
    const double slow = constantPropertyTime(aLo, bHi, q, ub) - constantPropertyTime(aLo, bHi, q, ua);
    const double taken = crossing(pt + ub * ub) - crossing(pt + ua * ua);
    EXPECT_GE(taken, fast) << "band " << i;
    EXPECT_LE(taken, slow) << "band " << i;
    if (i == 0 || i == bands - 1)
      std::printf("band %d (%.3g..%.3g bar over the tank): crossed in %.4g ms, closed forms %.4g..%.4g ms\n", i,
                  ua * ua / 1e5, ub * ub / 1e5, taken * 1e3, fast * 1e3, slow * 1e3);
  }
}

// The coupling error against the reference, max over the transient (10 tau), for h0 = tau/10,
// h0/2, h0/4: first order in h for both fixed-step masters. With a static orifice both
// compute the explicit Euler step of the mass: Gauss-Seidel breaks the cycles at volume.p
// and tank.p (outputs without direct feedthrough) and steps the orifice first, from the
// pressures at t_k, so the volume and the tank receive its flow at p(t_k) as with Jacobi:
// the same numbers bitwise. Mass: the volume's gain plus the tank's is Q t to rounding.
TEST_F(VolumeOrificeCosim, CouplingErrorIsFirstOrderInTheCommunicationStep) {
  std::vector<double> jacobiPressure;
  for (const CosimAlgorithm algorithm : {CosimAlgorithm::jacobi, CosimAlgorithm::gaussSeidel}) {
    std::vector<double> errors;
    for (const int divisor : {1, 2, 4}) {
      const double h = h0_ / divisor;
      const Trajectory t = run(algorithm, h, kCoarseSteps * divisor);
      errors.push_back(maxError(t, divisor));
      const double m0 = t["volume.m"].front();
      double worstBalance = 0.0;
      for (std::size_t k = 0; k < t.time.size(); ++k) {
        const double gained = t["volume.m"][k] - m0 + t["tank.m_net"][k];
        worstBalance = std::max(worstBalance, std::abs(gained - kCircuit.sourceMassFlow * t.time[k]));
      }
      EXPECT_LT(worstBalance, 1e-14 * m0 * static_cast<double>(t.time.size())) << toString(algorithm) << " h0/" << divisor;
      if (divisor == 4) {
        if (algorithm == CosimAlgorithm::jacobi) {
          jacobiPressure = t["volume.p"];
        } else {
          EXPECT_EQ(t["volume.p"], jacobiPressure) << "gauss-seidel differs from jacobi in the volume";
        }
        std::printf("%s h0/4: mass balance to %.3g kg\n", toString(algorithm), worstBalance);
      }
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
      const double order = std::log2(errors[i] / errors[i + 1]);
      std::printf("%s: max |p - p_ref| %.4g Pa (%.4g of the rise) at h = tau/%d -> %.4g Pa at tau/%d, order %.3f\n",
                  toString(algorithm), errors[i], errors[i] / rise(), 10 << i, errors[i + 1], 10 << (i + 1), order);
      EXPECT_GE(order, 0.8) << toString(algorithm);
      EXPECT_LE(order, 1.25) << toString(algorithm);
    }
  }
}

// The limit h -> 0 of the co-simulation is the reference: the Richardson extrapolation
// 2 p(h0/4) - p(h0/2) of the first-order error removes its leading term, and what is left
// (second order) is a small fraction of the error at h0/4.
TEST_F(VolumeOrificeCosim, TransientConvergesToTheIndependentReference) {
  const Trajectory half = run(CosimAlgorithm::jacobi, h0_ / 2, kCoarseSteps * 2);
  const Trajectory quarter = run(CosimAlgorithm::jacobi, h0_ / 4, kCoarseSteps * 4);
  double extrapolated = 0.0;
  for (std::size_t k = 0; k < half.time.size(); ++k) {
    const double p = 2.0 * quarter["volume.p"][2 * k] - half["volume.p"][k];
    extrapolated = std::max(extrapolated, std::abs(p - fine_[k * kFine / 2]));
  }
  const double error = maxError(quarter, 4);
  std::printf("transient: max |p - p_ref| at tau/40 %.4g Pa (%.3g of the rise), Richardson-extrapolated %.4g Pa (%.3g)\n",
              error, error / rise(), extrapolated, extrapolated / rise());
  EXPECT_LT(extrapolated, 0.1 * error);
}

}  // namespace
}  // namespace circuittest
