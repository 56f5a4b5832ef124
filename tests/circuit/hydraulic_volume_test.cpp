// HydraulicVolume: the pressure rate against K_eff / (rho V) * net inflow, the compliance
// (K_eff = 1/(1/K + 1/K_wall)) through the closed-form pressure of a constant inflow, mass
// conservation with ramped inflows, hot inflow and heat loss, and the energy balance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "circuit/components/hydraulic_volume.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

TEST(HydraulicVolume, PressureRateIsEffectiveModulusOverRhoVTimesNetInflow) {
  for (const bool thermal : {false, true}) {
    Harness h(hydraulicVolumeType());
    h.boolean("model.thermal") = thermal;
    h.real("p_start") = 50e5;
    h.real("wall.bulkModulus") = 3e9;
    h.real("inflow[1].m_flow") = 0.08;
    h.real("inflow[1].T") = h.get("T_start");  // no enthalpy difference: no heat term
    h.real("inflow[3].m_flow") = 0.03;
    h.real("outflow[2].m_flow") = 0.06;
    h.initialize();
    const fluid::FluidState s = defaultFluid().at(50e5, 323.15);
    const double Keff = 1.0 / (1.0 / s.bulkModulus + 1.0 / 3e9);
    const double V = 1e-4 * std::exp((50e5 - 101325.0) / 3e9);
    EXPECT_NEAR(h.get("V") / V, 1.0, 1e-14);
    EXPECT_NEAR(h.get("effectiveBulkModulus") / Keff, 1.0, 1e-14);
    const double expected = Keff / (s.density * V) * (0.08 + 0.03 - 0.06);
    // Thermal: the compression heats (dT/dt = e dp/dt) and the heated fluid expands, so the
    // coupled rate is c A, c = 1 / (1 - K_eff alpha e): the adiabatic modulus (volume_balance.hpp).
    const double c = thermal ? 1.0 / (1.0 - Keff * s.thermalExpansion * s.compressionHeatFactor /
                                               (s.density * s.specificHeat))
                             : 1.0;
    EXPECT_NEAR(h.outputDerivative("p") / (c * expected), 1.0, 1e-7) << "thermal " << thermal;
    if (thermal) {
      EXPECT_GT(c, 1.05);  // the thermal term is not negligible: the test tells the two apart
    }
    // Figure: about 5.5e8 Pa/s (5.5 bar/ms) for 0.05 kg/s into 0.1 L at 50 bar.
    EXPECT_NEAR(expected, 5.5e8, 1e8);
  }
}

// Without air and with K' = 0 the liquid's modulus K is constant at a fixed temperature and
// rho = rho_0 exp(p/K), and V = V0 exp(p/K_wall): m = m_0 exp((p - p_0)/K_eff), so a constant
// net inflow gives p(t) = p_0 + K_eff ln(1 + m_dot t / m_0) exactly.
TEST(HydraulicVolume, ConstantInflowFollowsTheClosedFormWithTheWallsCompliance) {
  Harness h(hydraulicVolumeType());
  h.boolean("model.thermal") = false;
  h.real("fluid.airFraction") = 0.0;
  h.real("fluid.bulkModulusPressureSlope") = 0.0;
  h.real("wall.bulkModulus") = 2e9;  // a stiff hose: K_eff about half the oil's
  h.real("p_start") = 20e5;
  const double mdot = 0.02;
  h.real("inflow[2].m_flow") = mdot;
  h.initialize();
  fluid::FluidParameters f;
  f.airFraction = 0.0;
  f.bulkModulusPressureSlope = 0.0;
  const double K = fluid::FluidModel(f).at(20e5, 323.15).bulkModulus;
  // The fluid's modulus is the Murnaghan K_0(T) = K_40 exp(-c (T - 40 C)) (to the table's interpolation).
  EXPECT_NEAR(K / (1.6e9 * std::exp(-5.2e-3 * 10.0)), 1.0, 1e-3);
  const double Keff = 1.0 / (1.0 / K + 1.0 / 2e9);
  const double m0 = h.get("m");
  double worst = 0.0;
  for (int i = 1; i <= 50; ++i) {
    h.step(1e-3);
    const double t = h.time();
    const double p = 20e5 + Keff * std::log1p(mdot * t / m0);
    worst = std::max(worst, std::abs(h.get("p") - p) / (p - 20e5));
    EXPECT_NEAR(h.get("m"), m0 + mdot * t, 1e-9 * m0);
  }
  std::printf("figure: p(t) against the closed form, worst relative error of the rise %.3g\n", worst);
  EXPECT_LT(worst, 1e-7);
  // The rise with the rigid-wall modulus would be 2.3x as large: the compliance is seen.
  const double rigid = K * std::log1p(mdot * 0.05 / m0);
  EXPECT_GT(rigid / (h.get("p") - 20e5), 1.5);
  EXPECT_NEAR(h.get("p"), 20e5 + Keff * std::log1p(mdot * 0.05 / m0), 1.0);
}

// m = rho(p, T) V(p) equals m_0 + integral of the net inflow whatever the flows do: ramped
// inputs, a hot inflow, a reversed inflow, heat loss to the ambient, entrained air.
TEST(HydraulicVolume, ConservesMassWithRampsHeatAndAir) {
  Harness h(hydraulicVolumeType());
  h.real("wall.bulkModulus") = 5e8;
  h.real("p_start") = 5e5;
  h.real("heatTransfer.conductance") = 20.0;
  h.real("inflow[1].T") = 360.0;
  h.initialize();
  const double m0 = h.get("m");
  double inflowIntegral = 0.0, pMax = 0.0, pMin = 1e9, TMax = 0.0;
  // Piecewise-linear flows: the trapezoid of the step's ends is their exact integral.
  const double rates[4][3] = {{20.0, 0.0, 5.0}, {-40.0, 8.0, 0.0}, {10.0, -12.0, 3.0}, {0.0, 2.0, -9.0}};
  for (int phase = 0; phase < 4; ++phase)
    for (int i = 0; i < 25; ++i) {
      const double before = h.get("inflow[1].m_flow") + h.get("inflow[2].m_flow") - h.get("outflow[1].m_flow");
      h.ramp("inflow[1].m_flow", rates[phase][0]);
      h.ramp("inflow[2].m_flow", rates[phase][1]);
      h.ramp("outflow[1].m_flow", rates[phase][2]);
      h.step(1e-3);
      const double after = h.get("inflow[1].m_flow") + h.get("inflow[2].m_flow") - h.get("outflow[1].m_flow");
      inflowIntegral += 0.5 * (before + after) * 1e-3;
      // The mass is an input integral, exact over the ramps: rounding only. And m is the mass
      // of the fluid at the output p, T in the output V.
      ASSERT_NEAR(h.get("m"), m0 + inflowIntegral, 1e-15) << "phase " << phase << " step " << i;
      ASSERT_NEAR(defaultFluid().at(h.get("p"), h.get("T")).density * h.get("V") / h.get("m"), 1.0, 1e-13);
      pMax = std::max(pMax, h.get("p"));
      pMin = std::min(pMin, h.get("p"));
      TMax = std::max(TMax, h.get("T"));
    }
  // Through compression to ~300 bar and expansion to near vacuum, the hot inflow heating.
  EXPECT_GT(pMax, 250e5);
  EXPECT_LT(pMin, 1e3);
  EXPECT_GT(TMax, 328.0);
  EXPECT_NEAR(h.get("inflow[2].m_flow"), 25e-3 * (8.0 - 12.0 + 2.0), 1e-12);  // reversed at the end
}

// U = m (h - p/rho) of a closed rigid volume changes by the heat from the ambient, the
// integral of G (T_amb - T) dt (the trapezoid over 0.1 ms steps, relative error ~1e-7).
TEST(HydraulicVolume, ClosedVolumeGainsTheHeatItReceives) {
  Harness h(hydraulicVolumeType());
  h.real("wall.bulkModulus") = 1e14;
  h.real("T_start") = 293.15;
  h.real("ambient.T") = 303.15;
  h.real("p_start") = 20e5;
  h.real("heatTransfer.conductance") = 500.0;
  h.initialize();
  const fluid::FluidModel fluid = defaultFluid();
  const auto energy = [&] {
    const fluid::FluidState s = fluid.at(h.get("p"), h.get("T"));
    return h.get("m") * (s.specificEnthalpy - h.get("p") / s.density);
  };
  const double U0 = energy(), m0 = h.get("m");
  double heat = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const double q0 = 500.0 * (303.15 - h.get("T"));
    h.step(1e-4);
    heat += 0.5 * (q0 + 500.0 * (303.15 - h.get("T"))) * 1e-4;
  }
  std::printf("figure: internal energy gained / heat received = %.8f\n", (energy() - U0) / heat);
  EXPECT_NEAR((energy() - U0) / heat, 1.0, 1e-5);
  EXPECT_NEAR(h.get("m"), m0, 1e-10 * m0);
  // Heated at constant volume (tau = m c_v / G ~ 0.3 s, so 63 % of the way after 0.3 s): the
  // pressure rises by about K alpha dT.
  EXPECT_GT(h.get("T"), 299.0);
  EXPECT_GT(h.get("p"), 40e5);
}

TEST(HydraulicVolume, HotInflowMixesToItsTemperature) {
  Harness h(hydraulicVolumeType());
  h.real("V0") = 1e-5;
  h.real("inflow[1].m_flow") = 0.1;
  h.real("inflow[1].T") = 353.15;
  h.real("outflow[1].m_flow") = 0.1;
  h.initialize();
  for (int i = 0; i < 100; ++i) h.step(1e-2);
  EXPECT_NEAR(h.get("T"), 353.15, 1e-4);
}

TEST(HydraulicVolume, IsothermalKeepsTStart) {
  Harness h(hydraulicVolumeType());
  h.boolean("model.thermal") = false;
  h.real("T_start") = 310.0;
  h.real("inflow[1].m_flow") = 0.01;
  h.real("inflow[1].T") = 400.0;
  h.initialize();
  h.step(1e-2);
  EXPECT_EQ(h.get("T"), 310.0);
  EXPECT_EQ(h.model().state().size(), 1u);
  EXPECT_GT(h.get("p"), 101325.0 + 1e4);
}

}  // namespace
}  // namespace gp::circuit::test
