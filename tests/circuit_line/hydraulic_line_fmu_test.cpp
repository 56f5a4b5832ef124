// The HydraulicLine FMU through the master's library: the contract's ports and signs, a
// pressure step arriving at the closed end after the delay, the refused long step, the
// output derivatives from the history, refusals by name, the FMU state with its history.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "circuit/line/line_properties.hpp"
#include "circuit_fmu.hpp"

namespace circuittest {
namespace {

using gp::circuit::LineParameters;
using gp::circuit::lineProperties;

constexpr double kP0 = 101325.0;

TEST(HydraulicLineFmu, CalculatedParametersAreTheLinesConstants) {
  Instance line("HydraulicLine");
  line.initialize({{"length", 5.0}, {"diameter", 0.016}});
  LineParameters p;
  p.length = 5.0;
  p.diameter = 0.016;
  const auto r = lineProperties(p);
  EXPECT_EQ(line.get("waveSpeed"), r.waveSpeed);
  EXPECT_EQ(line.get("Zc"), r.impedance);
  EXPECT_EQ(line.get("a.Zc"), r.impedance);
  EXPECT_EQ(line.get("delay"), r.delay);
  EXPECT_NEAR(line.get("m"), r.area * 5.0 * (r.density + (kP0 - 100e5) / (r.waveSpeed * r.waveSpeed)), 1e-15);
  EXPECT_EQ(line.get("a.c"), kP0);
  EXPECT_EQ(line.get("b.m_flow"), 0.0);
}

// End a closed (a.m_flow = 0), the node at b steps to p1 at t = 0: a.p stays p0 for one
// delay and then doubles the step (rigid end); b.m_flow, the flow out of the line into the
// node, is -(p1 - p0)/Zc (the node fills the line) until the reflection returns at 2 T.
TEST(HydraulicLineFmu, PressureStepArrivesAfterTheDelay) {
  Instance line("HydraulicLine");
  const double p1 = 20e5;
  line.initialize({{"b.p", p1}});
  const double T = line.get("delay"), Zc = line.get("Zc");
  const double h = T / 10.0;
  EXPECT_NEAR(line.get("b.m_flow"), -(p1 - kP0) / Zc, 1e-12);
  for (int k = 1; k <= 25; ++k) {
    line.advance(k * h, h);
    const double t = line.time(), pa = line.get("a.p");
    if (t < T * (1.0 - 1e-9)) {
      EXPECT_EQ(pa, kP0) << k;
    } else if (t > T * (1.0 + 1e-9) && t < 3.0 * T * (1.0 - 1e-9)) {
      EXPECT_NEAR(pa, 2.0 * p1 - kP0, 1e-9 * p1) << k;
    }
    if (t < 2.0 * T * (1.0 - 1e-9)) {
      EXPECT_NEAR(line.get("b.m_flow"), -(p1 - kP0) / Zc, 1e-12) << k;
    }
  }
}

TEST(HydraulicLineFmu, RefusesAStepLongerThanTheDelay) {
  Instance line("HydraulicLine");
  line.initialize();
  const double T = line.get("delay");
  const std::string m = refusal(line, [&] { line.slave().doStep(0.0, 1.5 * T); });
  EXPECT_NE(m.find("exceeds the line's delay"), std::string::npos) << m;
  EXPECT_EQ(line.get("a.p"), kP0);  // refused before anything changed
}

TEST(HydraulicLineFmu, RefusesBadParametersAndInputsByName) {
  {
    Instance line("HydraulicLine");
    line.slave().setupExperiment(std::nullopt, 0.0, std::nullopt);
    line.slave().enterInitializationMode();
    const std::string m = refusal(line, [&] { line.set("damping", 1.0); });
    EXPECT_NE(m.find("variable 'damping'"), std::string::npos) << m;
  }
  {
    Instance line("HydraulicLine");
    line.slave().setupExperiment(std::nullopt, 0.0, std::nullopt);
    line.slave().enterInitializationMode();
    line.set("fluid.minimumPressure", 5e4);
    line.set("referencePressure", 2e4);  // in the table's range, below the cavitation floor
    const std::string m = refusal(line, [&] { line.slave().exitInitializationMode(); });
    EXPECT_NE(m.find("variable 'referencePressure' = 20000: below fluid.minimumPressure = 50000 Pa"), std::string::npos) << m;
  }
  {
    Instance line("HydraulicLine");
    line.initialize();
    const std::string m = refusal(line, [&] { line.set("b.p", std::numeric_limits<double>::quiet_NaN()); });
    EXPECT_NE(m.find("variable 'b.p': value nan is not finite"), std::string::npos) << m;
  }
}

// Output derivatives: a.c and b.c from the history, a.p and b.m_flow with the inputs'
// ramps; checked against the change over one short step that follows those ramps.
TEST(HydraulicLineFmu, OutputDerivativesPredictTheNextStep) {
  Instance line("HydraulicLine");
  line.initialize({{"damping", 0.2}});
  const double T = line.get("delay"), h = T / 20.0;
  for (int k = 0; k < 45; ++k) {
    line.set("a.m_flow", 0.4 * std::sin(2.0 * k * h / T));
    line.set("b.p", kP0 + 5e5 * std::sin(3.0 * k * h / T));
    line.slave().doStep(k * h, h);
  }
  const double t = 45 * h;
  line.setInputDerivative("a.m_flow", 100.0);  // kg/s2
  line.setInputDerivative("b.p", 2e8);         // Pa/s
  const char* names[] = {"a.c", "a.p", "b.c", "b.m_flow", "m"};
  double before[5], rates[5];
  for (int i = 0; i < 5; ++i) {
    before[i] = line.get(names[i]);
    rates[i] = line.outputDerivative(names[i]);
  }
  const double dt = T / 2000.0;
  line.slave().doStep(t, dt);
  const double scale[] = {5e5 / T, 5e5 / T, 5e5 / T, 5e5 / T / line.get("Zc"), 0.4};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR((line.get(names[i]) - before[i]) / dt, rates[i], 0.01 * std::abs(rates[i]) + 1e-3 * scale[i])
        << names[i];
}

TEST(HydraulicLineFmu, ContinuesBitwiseAfterARestoredState) {
  Instance line("HydraulicLine");
  line.initialize({{"damping", 0.1}});
  const double T = line.get("delay"), h = T / 7.3;
  const auto drive = [&](int k) {
    line.set("a.m_flow", 0.3 * std::cos(k * h / T));
    line.set("b.p", kP0 + 2e5 * std::sin(0.5 * k * h / T));
  };
  for (int k = 0; k < 20; ++k) {
    drive(k);
    line.slave().doStep(k * h, h);
  }
  const fmi2FMUstate state = line.getState();
  const auto run = [&] {
    std::vector<double> seen;
    for (int k = 20; k < 60; ++k) {
      drive(k);
      line.slave().doStep(k * h, h);
      for (const char* name : {"a.c", "a.p", "b.c", "b.m_flow", "b.m_flow_step", "m"}) seen.push_back(line.get(name));
    }
    return seen;
  };
  const std::vector<double> first = run();
  line.setState(state);
  const std::vector<double> second = run();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i], second[i]) << i;
}

}  // namespace
}  // namespace circuittest
