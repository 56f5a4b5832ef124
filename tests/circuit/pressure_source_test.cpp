// PressureSource: p, T, c follow the set values, Zc = 0, and m_net is the exact integral
// of the net inflow over ramped inputs.
#include <gtest/gtest.h>

#include "circuit/components/pressure_source.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

TEST(PressureSource, IsAnIdealNodeAndCountsTheMassItTakes) {
  Harness h(pressureSourceType());
  EXPECT_EQ(h.get("p_set"), 1e5);  // the contract's start values
  EXPECT_EQ(h.get("T_set"), 323.15);
  h.real("inflow[2].m_flow") = 0.3;
  h.real("outflow[1].m_flow") = 0.1;
  h.initialize();
  EXPECT_EQ(h.get("p"), 1e5);
  EXPECT_EQ(h.get("c"), 1e5);
  EXPECT_EQ(h.get("Zc"), 0.0);
  EXPECT_EQ(h.get("m_net"), 0.0);
  h.step(0.01);
  EXPECT_NEAR(h.get("m_net"), 0.002, 1e-17);
  // Ramps: inflow[2] 0.3 -> 0.5, outflow[4] 0 -> 0.2 over 0.02 s, the set pressure rising.
  h.ramp("inflow[2].m_flow", 10.0);
  h.ramp("outflow[4].m_flow", 10.0);
  h.ramp("p_set", 1e7);
  EXPECT_NEAR(h.outputDerivative("m_net"), 0.2, 1e-9);
  EXPECT_NEAR(h.outputDerivative("p"), 1e7, 1e-2);  // a central difference: 1e-9 of it
  h.step(0.02);
  EXPECT_NEAR(h.get("m_net"), 0.002 + 0.02 * 0.2, 1e-17);  // the net stays 0.2 kg/s
  EXPECT_DOUBLE_EQ(h.get("p"), 1e5 + 2e5);
  EXPECT_DOUBLE_EQ(h.get("c"), h.get("p"));
  h.ramp("inflow[1].m_flow", 3.0);  // 0 -> 0.03 kg/s over 0.01 s: 0.15 g more
  h.step(0.01);
  EXPECT_NEAR(h.get("m_net"), 0.006 + 0.01 * 0.2 + 0.5 * 3.0 * 1e-4, 1e-17);
}

}  // namespace
}  // namespace gp::circuit::test
