// The step means m_flow_step of the two-port elements (Orifice, CheckValve, ReliefValve):
// the mass passed over a step (step mean times h) against an independent fine integration
// of the instantaneous flow along the same inputs and states (composite Gauss-Legendre of
// the component's law over a ramp; classical RK4 of the poppet's ODE with the flow as a
// quadrature), and the FMI semantics: the instantaneous flow before the first step, no
// change by inputs set after a step, output derivative 0.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "circuit/components/check_valve.hpp"
#include "circuit/components/orifice.hpp"
#include "circuit/components/relief_valve.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

constexpr double kAtm = 101325.0;

// The two-port inputs at the start of a step and their rates over it.
struct Ramp {
  std::array<double, 4> start;  // inlet.p, outlet.p, inlet.T, outlet.T
  std::array<double, 4> rate;
  std::array<double, 4> at(double s) const {
    return {start[0] + rate[0] * s, start[1] + rate[1] * s, start[2] + rate[2] * s, start[3] + rate[3] * s};
  }
};

const char* const kInputs[4] = {"inlet.p", "outlet.p", "inlet.T", "outlet.T"};

void setRamp(Harness& h, const Ramp& r) {
  for (int i = 0; i < 4; ++i) {
    h.real(kInputs[i]) = r.start[i];
    h.ramp(kInputs[i], r.rate[i]);
  }
}

// Composite 3-point Gauss-Legendre over n pieces of [0, h]: the integral of f and of |f|.
struct Integral {
  double value = 0.0, magnitude = 0.0;
};
Integral fineIntegral(const std::function<double(double)>& f, double h, int n) {
  const double node = std::sqrt(0.6) / 2.0, d = h / n;
  const double nodes[3] = {0.5 - node, 0.5, 0.5 + node}, weights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  Integral r;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < 3; ++j) {
      const double y = f((k + nodes[j]) * d);
      r.value += weights[j] * d * y;
      r.magnitude += weights[j] * d * std::abs(y);
    }
  return r;
}

// The instantaneous m_flow of a static component at the inputs u.
double staticFlow(const CircuitComponent& c, const std::array<double, 4>& u) {
  std::vector<double> y(3);
  c.outputs(0.0, {}, {}, u, y);
  return y[0];
}

// One ramped step of a static two-port: the step mass against the fine integral.
void expectStaticStepMass(ComponentType type, const Ramp& ramp, double h, const char* what) {
  Harness s(type);
  for (int i = 0; i < 4; ++i) s.real(kInputs[i]) = ramp.start[i];
  s.initialize();
  setRamp(s, ramp);
  s.step(h);
  const CircuitComponent& c = s.model().component();
  const Integral fine = fineIntegral([&](double t) { return staticFlow(c, ramp.at(t)); }, h, 2000);
  const double mass = s.get("m_flow_step") * h;
  EXPECT_NEAR(mass, fine.value, 1e-7 * fine.magnitude) << what;
  std::printf("[ figure ] %s: step mass %.12e kg, fine %.12e kg, relative %.1e; end flow x h %.6e kg\n", what, mass,
              fine.value, std::abs(mass - fine.value) / fine.magnitude, s.get("m_flow") * h);
  // The step mean is no sample: the end value differs by far more than the tolerance.
  EXPECT_GT(std::abs(s.get("m_flow") * h - fine.value), 1e-3 * fine.magnitude) << what;
}

TEST(StepMean, OrificeUnderAPressureRampIsTheIntegralOfItsLaw) {
  const double h = 1e-4;
  // 50 -> 150 bar across the orifice in one step, the temperatures ramping too.
  expectStaticStepMass(orificeType(), {{50e5, 2e5, 320.0, 330.0}, {100e5 / h, 0.0, 20.0 / h, -20.0 / h}}, h,
                       "Orifice 50 -> 150 bar");
  // Through dp = 0 (reverse flow, the laminar branch, the blend of the two sides' fluids).
  expectStaticStepMass(orificeType(), {{1.4e5, 1e5, 300.0, 360.0}, {-0.8e5 / h, 0.0, 0.0, 0.0}}, h,
                       "Orifice through reversal");
}

TEST(StepMean, CheckValveOpeningWithinTheStepIsTheIntegralOfItsLaw) {
  const double h = 1e-4;
  // dp from 0.3 bar (closed) to 3 bar (fully open at 2 bar) within the step.
  expectStaticStepMass(checkValveType(), {{kAtm + 0.3e5, kAtm, 323.15, 323.15}, {2.7e5 / h, 0.0, 0.0, 0.0}}, h,
                       "CheckValve opening");
}

// RK4 of (x, v, passed mass) of the poppet over [0, h] from (x0, v0), the inputs on the ramp.
double poppetStepMass(const ReliefValveComponent& valve, double x0, double v0, const Ramp& ramp, double h, int n) {
  const auto f = [&](double t, const std::array<double, 3>& y) {
    const std::array<double, 4> u = ramp.at(t);
    const std::array<double, 2> x{y[0], y[1]};
    std::array<double, 2> xdot{};
    valve.rates(t, x, u, xdot);
    const TwoPortInputs in{u[0], u[1], u[2], u[3]};
    return std::array<double, 3>{xdot[0], xdot[1], valve.flow(y[0], in).massFlow};
  };
  std::array<double, 3> y{x0, v0, 0.0};
  const double dt = h / n;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double c) {
      return std::array<double, 3>{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]};
    };
    const auto k1 = f(t, y);
    const auto k2 = f(t + dt / 2, add(y, k1, dt / 2));
    const auto k3 = f(t + dt / 2, add(y, k2, dt / 2));
    const auto k4 = f(t + dt, add(y, k3, dt));
    for (int i = 0; i < 3; ++i) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y[2];
}

TEST(StepMean, ReliefValveOpeningWithinARampedStepIsTheIntegralAlongThePoppet) {
  // Seated at 99 bar over the outlet, the inlet ramped to 116 bar over one step of 2 ms
  // (about one period of the poppet): it cracks, lifts and swings within the step.
  const double h = 2e-3;
  const Ramp ramp{{kAtm + 99e5, kAtm, 323.15, 323.15}, {17e5 / h, 0.0, 0.0, 0.0}};
  Harness s(reliefValveType());
  s.real("inlet.p") = ramp.start[0];
  s.initialize();
  EXPECT_LT(s.get("stroke"), 0.0);  // seated
  const auto& valve = dynamic_cast<const ReliefValveComponent&>(s.model().component());
  const double x0 = s.model().state()[0], v0 = s.model().state()[1];
  setRamp(s, ramp);
  s.step(h);
  EXPECT_GT(s.get("stroke"), 1e-5);  // open at the end
  const double fine = poppetStepMass(valve, x0, v0, ramp, h, 40000);
  const double mass = s.get("m_flow_step") * h;
  EXPECT_NEAR(mass / fine, 1.0, 1e-7);
  std::printf("[ figure ] ReliefValve ramped 2 ms step: step mass %.12e kg, RK4 %.12e kg, relative %.1e\n", mass,
              fine, std::abs(mass / fine - 1.0));
}

TEST(StepMean, ReliefValveRingingOverHeldStepsIsTheIntegralAlongThePoppet) {
  // The inlet jumps from 99 to 116 bar and is held: the poppet lifts and rings over the
  // steps of 0.1 ms, CVODES keeping its history from the second step on (step masses set
  // to zero at each step's start without a restart).
  const double h = 1e-4;
  Harness s(reliefValveType());
  s.real("inlet.p") = kAtm + 99e5;
  s.initialize();
  s.real("inlet.p") = kAtm + 116e5;
  const Ramp held{{kAtm + 116e5, kAtm, 323.15, 323.15}, {0.0, 0.0, 0.0, 0.0}};
  const auto& valve = dynamic_cast<const ReliefValveComponent&>(s.model().component());
  double worst = 0.0, sampled = 0.0, passed = 0.0;
  for (int k = 0; k < 30; ++k) {
    const double x0 = s.model().state()[0], v0 = s.model().state()[1];
    s.step(h);
    const double fine = poppetStepMass(valve, x0, v0, held, h, 20000);
    const double mass = s.get("m_flow_step") * h;
    EXPECT_NEAR(mass / fine, 1.0, 1e-7) << k;
    worst = std::max(worst, std::abs(mass / fine - 1.0));
    sampled += s.get("m_flow") * h;
    passed += fine;
  }
  EXPECT_GT(s.model().statistics().steps, 30);
  EXPECT_LT(s.model().statistics().restarts, 4);  // initialization, the jump (the history is kept)
  std::printf("[ figure ] ReliefValve ringing, 30 held steps: worst step mass / RK4 - 1 = %.1e; the sampled end "
              "flows pass %.4f of the mass\n",
              worst, sampled / passed);
}

TEST(StepMean, IsTheInstantaneousFlowBeforeTheFirstStepAndMovesOnlyWithSteps) {
  for (ComponentType (*type)() : {orificeType, checkValveType, reliefValveType}) {
    Harness s(type());
    s.real("inlet.p") = kAtm + 101e5;
    s.model().calculateParameters(s.values());  // Initialization Mode
    EXPECT_EQ(s.get("m_flow_step"), s.get("m_flow"));
    EXPECT_GT(s.get("m_flow"), 0.0);
    s.initialize();
    EXPECT_EQ(s.get("m_flow_step"), s.get("m_flow"));
    s.ramp("inlet.p", 1e9);
    s.step(1e-5);
    const double mean = s.get("m_flow_step");
    EXPECT_NE(mean, s.get("m_flow"));
    // An input set after the step (the layer's lazy updateOutputs) moves m_flow only.
    const double before = s.get("m_flow");
    s.real("inlet.p") = kAtm + 150e5;
    s.model().updateOutputs(s.values());
    EXPECT_NE(s.get("m_flow"), before);
    EXPECT_EQ(s.get("m_flow_step"), mean);
    s.ramp("inlet.p", 1e9);
    EXPECT_EQ(s.outputDerivative("m_flow_step"), 0.0);
    EXPECT_NE(s.outputDerivative("m_flow"), 0.0);
  }
}

TEST(StepMean, TableRowsAreDiscreteOutputsWithoutFeedthrough) {
  for (ComponentType (*type)() : {orificeType, checkValveType, reliefValveType}) {
    const ComponentType t = type();
    const md::Variable& v = t.info.variables.at(t.info.indexOf("m_flow_step").value());
    EXPECT_EQ(v.causality, md::Causality::output);
    EXPECT_EQ(v.variability, md::Variability::discrete);
    EXPECT_EQ(v.initial, md::Initial::calculated);
    EXPECT_EQ(v.unit, "kg/s");
    EXPECT_TRUE(v.dependsOn.empty());
    EXPECT_EQ(t.stepMeans, std::vector<std::string>{"m_flow"});
  }
}

}  // namespace
}  // namespace gp::circuit::test
