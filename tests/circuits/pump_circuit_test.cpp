// The shipped circuits (build/circuits/) co-simulated through fmumaster's core: the pump
// against the relief valve, mass conservation across every connection, the motor's slip, and
// the TLM variant against the pressure-input one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "circuit_system.hpp"
#include "core/cosim.hpp"
#include "fluid/flow_laws.hpp"
#include "fluid/fluid_properties.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fmumaster;

// A shipped circuit run with the communication step of its annotation, and the mean of a
// recorded column over the rows with time in (from, to].
circuittest::Trajectory run(const std::string& circuit, CosimAlgorithm algorithm, double stop,
                            const std::vector<std::string>& outputs,
                            const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  CosimSettings settings;
  settings.algorithm = algorithm;
  settings.stopTime = stop;
  settings.stepSize = 1e-4;
  return circuittest::cosimulate(fs::path(GP_CIRCUIT_DIR) / (circuit + ".ssp"), settings, outputs, overrides);
}

double mean(const circuittest::Trajectory& t, const std::string& name, double from, double to) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.time.size(); ++i)
    if (t.time[i] > from && t.time[i] <= to) {
      sum += t[name][i];
      ++n;
    }
  return sum / n;
}

constexpr double kStep = 1e-4;
const std::vector<std::pair<std::string, std::string>> kIsothermal{{"pump.model.thermal", "false"}};

// The relief valve circuit at its steady state (isothermal pump: the pressures settle in
// tens of milliseconds, the temperatures would take seconds).
class ReliefValveCircuit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trace_ = new circuittest::Trajectory(run("pump_relief_valve", CosimAlgorithm::jacobi, 0.25,
                           {"hose.p", "hose.T", "hose.m", "tank.m_net", "pump.outlet.m_flow_step", "pump.inlet.m_flow_step",
                            "reliefValve.m_flow_step", "load.m_flow_step", "motor.shaft.speed", "pump.shaft.torque",
                            "reliefValve.pressureGain", "pump.performance.meanOutletMassFlow"},
                           kIsothermal));
  }
  static void TearDownTestSuite() {
    delete trace_;
    trace_ = nullptr;
  }
  static const circuittest::Trajectory& trace() { return *trace_; }
  static inline circuittest::Trajectory* trace_ = nullptr;
};

TEST_F(ReliefValveCircuit, SteadyPressureIsCrackingPressurePlusTheValveFlowOverItsGain) {
  const circuittest::Trajectory& t = trace();
  const double p = mean(t, "hose.p", 0.15, 0.25);
  const double valveFlow = mean(t, "reliefValve.m_flow_step", 0.15, 0.25);
  const double gain = t["reliefValve.pressureGain"].back();
  const double tank = 1e5, cracking = 100e5;
  ASSERT_GT(valveFlow, 0.01);  // the valve is open and carries a good share
  const double override = p - tank - cracking;
  // The linearised characteristic about cracking: the flow force and the sqrt(dp) of the
  // seat flow make the real one curve by a few per cent of the override at 7 bar.
  std::printf("steady hose pressure %.3f bar: override %.3f bar, valve flow / gain %.3f bar; valve %.4f kg/s "
              "(%.1f %% of the pump's flow)\n",
              p * 1e-5, override * 1e-5, valveFlow / gain * 1e-5, valveFlow,
              100.0 * valveFlow / mean(t, "pump.outlet.m_flow_step", 0.15, 0.25));
  EXPECT_NEAR(override, valveFlow / gain, 0.05 * override)
      << "p " << p << " Pa, valve " << valveFlow << " kg/s, gain " << gain;
  // The load orifice passes its law at the mean hose pressure: C_d A sqrt(2 rho dp), with rho
  // and nu of the fluid library at the hose's state and the laminar regularisation of
  // fluid/flow_laws.hpp (its transition pressure is some 14 bar for this 0.75 mm orifice: it
  // takes 0.4 % off the turbulent law at 107 bar). The ripple of p averages out to 1e-5.
  const double load = mean(t, "load.m_flow_step", 0.15, 0.25);
  const double area = 0.25 * std::numbers::pi * 0.75e-3 * 0.75e-3;
  const gp::fluid::FluidModel fluid{gp::fluid::FluidParameters{}};
  const gp::fluid::FluidState upstream = fluid.at(p, mean(t, "hose.T", 0.15, 0.25));
  const double transition =
      gp::fluid::orificeTransitionPressure(0.75e-3, 0.7, upstream.density, upstream.kinematicViscosity, 1000.0);
  EXPECT_GT(transition, 5e5);
  EXPECT_NEAR(load / gp::fluid::orificeMassFlow(0.7, area, upstream.density, p, tank, transition), 1.0, 2e-3);
  // What the pump delivers leaves through the valve and the orifice.
  EXPECT_NEAR(mean(t, "pump.outlet.m_flow_step", 0.15, 0.25) / (valveFlow + load), 1.0, 5e-3);
}

TEST_F(ReliefValveCircuit, MotorSlipsAsKlossFormulaSaysUnderThePumpTorque) {
  // The motor of the circuit (2.2 kW, 4 poles, 60 Hz: w_s 188.5 rad/s, T_r 12.1 N.m at
  // s_r 0.033, breakdown 2.8 T_r) in steady state: 2 T_b s s_b / (s^2 + s_b^2) = T_load + b w.
  const circuittest::Trajectory& t = trace();
  const double ws = 188.49555921538757, tr = 12.1, sr = 0.033, k = 2.8, b = 0.0006;
  const double tb = k * tr, sb = sr * (k + std::sqrt(k * k - 1.0));
  const double load = mean(t, "pump.shaft.torque", 0.15, 0.25);
  double lo = 0.0, hi = sb;  // bisection of the slip on the stable branch
  for (int i = 0; i < 200; ++i) {
    const double s = 0.5 * (lo + hi);
    const double net = 2.0 * tb * s * sb / (s * s + sb * sb) - load - b * ws * (1.0 - s);
    (net > 0.0 ? hi : lo) = s;
  }
  const double expected = ws * (1.0 - 0.5 * (lo + hi));
  const double speed = mean(t, "motor.shaft.speed", 0.15, 0.25);
  std::printf("motor %.2f rpm under %.3f N.m (Kloss: %.2f rpm; synchronous 1800)\n", speed * 30 / std::numbers::pi,
              load, expected * 30 / std::numbers::pi);
  EXPECT_GT(ws - speed, 1.0);  // a real drop, some rpm
  EXPECT_NEAR(speed, expected, 0.01 * (ws - speed)) << "torque " << load << " N.m";
}

// Jacobi: in step k every receiver integrates what its source passed in step k-1 (the
// sources' step means), so the nodes outside the pump (`nodes`: their mass outputs) gain over
// a window exactly what the pump's recorded step means gave them, once the mass in transit
// between two nodes (`transit`: a node's step-mean outflow that the other node receives one
// step later) is counted.
void expectNoMassMadeOrLost(const circuittest::Trajectory& t, const std::vector<std::string>& nodes,
                            const std::vector<std::string>& transit, double from, double to, double step) {
  const auto& out = t["pump.outlet.m_flow_step"];
  const auto& in = t["pump.inlet.m_flow_step"];
  const std::size_t first = std::lround(from / step), last = std::lround(to / step);
  ASSERT_LT(last, t.time.size());
  double gained = 0;
  for (const std::string& node : nodes) gained += t[node][last] - t[node][first];
  for (const std::string& flow : transit) gained += step * (t[flow][last] - t[flow][first]);
  double given = 0, through = 0;
  for (std::size_t k = first; k < last; ++k) {
    given += step * (out[k] - in[k]);
    through += step * out[k];
  }
  std::printf("mass from %g to %g s: %.6g kg through the pump, imbalance %.2e of it\n", from, to, through,
              (gained - given) / through);
  EXPECT_NEAR(gained / through, given / through, 1e-6) << "through " << through << " kg";
}

TEST_F(ReliefValveCircuit, NoMassIsMadeOrLostAtAnyConnectionOverWholeRevolutions) {
  const circuittest::Trajectory& t = trace();
  const double revolution = 2.0 * std::numbers::pi / mean(t, "motor.shaft.speed", 0.1, 0.25);
  const std::size_t first = std::lround(0.1 / kStep), last = first + std::lround(4.0 * revolution / kStep);
  expectNoMassMadeOrLost(t, {"hose.m", "tank.m_net"}, {}, 0.1, static_cast<double>(last) * kStep, kStep);
  // And the pump's own delivery over those revolutions is its revolution mean (the window
  // is whole revolutions to a step).
  double through = 0;
  for (std::size_t k = first; k < last; ++k) through += kStep * t["pump.outlet.m_flow_step"][k];
  EXPECT_NEAR(through / (4.0 * revolution) / t["pump.performance.meanOutletMassFlow"].back(), 1.0, 2e-3);
}

TEST(TlmCircuit, AgreesWithThePressureInputCircuitInMeanPressureAndFlow) {
  // Gauss-Seidel for both: with Jacobi at 1e-4 s the line's far end and the valve block,
  // exchanging step means one step late, ring up (35 to 145 bar); at 2.5e-5 s, or with
  // Gauss-Seidel, they hold the pressure-input circuit's steady state.
  const circuittest::Trajectory pressure = run("pump_relief_valve", CosimAlgorithm::gaussSeidel, 0.2,
                                               {"hose.p", "pump.outlet.m_flow_step"}, kIsothermal);
  const circuittest::Trajectory tlm = run("pump_tlm_line", CosimAlgorithm::gaussSeidel, 0.2,
                                          {"valveBlock.p", "pump.outlet.m_flow_step", "pump.outlet.p"}, kIsothermal);
  const double p1 = mean(pressure, "hose.p", 0.1, 0.2), p2 = mean(tlm, "valveBlock.p", 0.1, 0.2);
  const double q1 = mean(pressure, "pump.outlet.m_flow_step", 0.1, 0.2);
  const double q2 = mean(tlm, "pump.outlet.m_flow_step", 0.1, 0.2);
  std::printf("pressure-input circuit %.3f bar, %.5f kg/s; TLM circuit %.3f bar, %.5f kg/s\n", p1 * 1e-5, q1,
              p2 * 1e-5, q2);
  EXPECT_NEAR(p2 / p1, 1.0, 0.01) << p1 << " against " << p2 << " Pa";
  EXPECT_NEAR(q2 / q1, 1.0, 0.01) << q1 << " against " << q2 << " kg/s";
  // The line carries the pump's flow with its waves: the pump's port pressure differs from
  // the far end's by the ripple's reflections, not on the mean (lossless line).
  EXPECT_NEAR(mean(tlm, "pump.outlet.p", 0.1, 0.2) / p2, 1.0, 0.01);
}

TEST(TlmCircuit, TheLineAndTheNodesMakeOrLoseNoMass) {
  // Jacobi (every connection one step late) at a step it is stable with, through the
  // start-up: the line stores mass as it is compressed, and passes the rest to the block.
  constexpr double step = 2.5e-5;
  CosimSettings settings;
  settings.algorithm = CosimAlgorithm::jacobi;
  settings.stopTime = 0.04;
  settings.stepSize = step;
  const circuittest::Trajectory t = circuittest::cosimulate(
      fs::path(GP_CIRCUIT_DIR) / "pump_tlm_line.ssp", settings,
      {"pump.outlet.m_flow_step", "pump.inlet.m_flow_step", "valveBlock.m", "line.m", "tank.m_net",
       "line.b.m_flow_step"},
      kIsothermal);
  expectNoMassMadeOrLost(t, {"valveBlock.m", "line.m", "tank.m_net"}, {"line.b.m_flow_step"}, 0.005, 0.04, step);
}

}  // namespace
