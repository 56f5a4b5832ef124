// Mass across connections with step means: a 1 L HydraulicVolume fed with 0.2 kg/s and
// guarded by a ReliefValve that discharges into a PressureSource (tank), co-simulated here
// with the components' models in Gauss-Seidel order (valve first, its inlet pressure
// extrapolated along the volume's output derivative; volume and tank then receive the
// valve's m_flow_step of the same step). The mass the volume lost equals the mass the poppet
// passed along its own trajectory (an independent RK4 of its ODE per step), and volume plus
// tank hold the fed mass; the sampled m_flow would not conserve it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "circuit/components/hydraulic_volume.hpp"
#include "circuit/components/pressure_source.hpp"
#include "circuit/components/relief_valve.hpp"
#include "component_harness.hpp"

namespace gp::circuit::test {
namespace {

constexpr double kAtm = 101325.0;

// RK4 of the poppet (x, v) and its passed mass over [0, h], the inlet pressure ramped.
double poppetMass(const ReliefValveComponent& valve, double x0, double v0, const std::array<double, 4>& u0,
                  double inletRate, double h, int n) {
  const auto f = [&](double t, const std::array<double, 3>& y) {
    const std::array<double, 4> u{u0[0] + inletRate * t, u0[1], u0[2], u0[3]};
    const std::array<double, 2> x{y[0], y[1]};
    std::array<double, 2> xdot{};
    valve.rates(t, x, u, xdot);
    return std::array<double, 3>{xdot[0], xdot[1], valve.flow(y[0], {u[0], u[1], u[2], u[3]}).massFlow};
  };
  const auto add = [](const std::array<double, 3>& a, const std::array<double, 3>& b, double c) {
    return std::array<double, 3>{a[0] + c * b[0], a[1] + c * b[1], a[2] + c * b[2]};
  };
  std::array<double, 3> y{x0, v0, 0.0};
  const double dt = h / n;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const auto k1 = f(t, y), k2 = f(t + dt / 2, add(y, k1, dt / 2)), k3 = f(t + dt / 2, add(y, k2, dt / 2)),
               k4 = f(t + dt, add(y, k3, dt));
    for (int i = 0; i < 3; ++i) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y[2];
}

TEST(StepMeanConservation, ReliefValveVolumeAndTankConserveTheFedMass) {
  const double h = 1e-4, feed = 0.2;
  Harness volume(hydraulicVolumeType()), valve(reliefValveType()), tank(pressureSourceType());
  volume.real("V0") = 1e-3;
  volume.real("p_start") = kAtm + 99e5;  // 1 bar below cracking
  volume.real("inflow[1].m_flow") = feed;
  volume.initialize();
  tank.initialize();
  valve.real("inlet.p") = volume.get("p");
  valve.real("outlet.p") = tank.get("p");
  valve.real("inlet.T") = volume.get("T");
  valve.initialize();
  const auto& poppet = dynamic_cast<const ReliefValveComponent&>(valve.model().component());
  const double m0 = volume.get("m");
  double passed = 0.0, sampled = 0.0, worstTotal = 0.0;
  for (int k = 0; k < 100; ++k) {
    const std::array<double, 4> u0{volume.get("p"), tank.get("p"), volume.get("T"), 323.15};
    const double rate = volume.outputDerivative("p");
    valve.real("inlet.p") = u0[0];
    valve.real("inlet.T") = u0[2];
    valve.ramp("inlet.p", rate);
    const double x0 = valve.model().state()[0], v0 = valve.model().state()[1];
    valve.step(h);
    passed += poppetMass(poppet, x0, v0, u0, rate, h, 1000);
    sampled += valve.get("m_flow") * h;
    volume.real("outflow[1].m_flow") = valve.get("m_flow_step");
    tank.real("inflow[1].m_flow") = valve.get("m_flow_step");
    volume.step(h);
    tank.step(h);
    const double fed = feed * volume.time();
    worstTotal = std::max(worstTotal, std::abs(volume.get("m") + tank.get("m_net") - (m0 + fed)) / m0);
  }
  const double lost = m0 + feed * volume.time() - volume.get("m");
  EXPECT_GT(valve.get("stroke"), 1e-5);  // the valve opened: the run passes mass through it
  EXPECT_GT(passed, 0.2 * feed * volume.time());
  EXPECT_LT(worstTotal, 1e-9);
  EXPECT_NEAR(lost / passed, 1.0, 1e-7);
  std::printf("[ figure ] 100 steps of 0.1 ms: volume + tank - fed mass: worst %.1e of m0; mass lost by the volume / "
              "passed by the poppet (RK4) - 1 = %.1e; with the sampled m_flow it would be %.2e\n",
              worstTotal, lost / passed - 1.0, sampled / passed - 1.0);
}

}  // namespace
}  // namespace gp::circuit::test
