// The fluid network stage alone, on the default pump geometry: conservation of mass in
// every evaluation, the torque by moments against the torque by virtual work, and the
// mesh chamber pairing.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "pump/fluid_network.hpp"

using namespace gp::pump;

namespace {
GearPairParameters gearOf(const ExternalGearPumpParameters& p) {
  GearPairParameters g = p.gear;
  g.tipClearance = p.clearance.tip;
  return g;
}
ExternalGearPumpParameters withTipClearance(double c) {
  ExternalGearPumpParameters p;
  p.clearance.tip = c;
  return p;
}
struct Fixture {
  explicit Fixture(const ExternalGearPumpParameters& p = {})
      : parameters(p), geometry(computePumpGeometry(gearOf(p))), kinematics(geometry),
        network(parameters, geometry, kinematics) {}
  ExternalGearPumpParameters parameters;
  PumpGeometry geometry;
  ToothSpaceKinematics kinematics;
  FluidNetwork network;
};
}  // namespace

TEST(FluidNetwork, InternalFlowsCancelInTheMassBalance) {
  // sum_k (rho V / K) dp/dt + rho dV/dt = net port inflow: every internal connection leaves
  // one volume and enters another, whatever the pressures.
  const Fixture f;
  const FluidModel fluid{f.parameters.fluid};
  PumpInputs u;
  const NetworkLayout& L = f.network.layout();
  for (double theta : {0.0, 0.1, 0.2345, 1.0, 2.5}) {
    std::vector<double> p = f.network.initialPressures(theta, u);
    for (std::size_t k = 0; k < p.size(); ++k) p[k] *= 1.0 + 0.03 * std::sin(3.0 * static_cast<double>(k) + theta);  // disturb
    std::vector<double> rates(p.size());
    NetworkFlows flows;
    f.network.evaluate(theta, u, p, rates, flows);
    double storedMassRate = 0.0, scale = 0.0;
    for (int k = 0; k < L.size(); ++k) {
      const FluidState s = fluid.at(p[k], u.inletTemperature);
      double volume = k == L.inletChamber() ? f.parameters.casing.inletVolume
                      : k == L.outletChamber() ? f.parameters.casing.outletVolume
                                               : 0.0;
      double volumeRate = 0.0;
      if (volume == 0.0) {
        const int g = k < L.teeth1 ? 0 : 1;
        const int i = g == 0 ? k : k - L.teeth1;
        const ToothSpaceSample t = f.kinematics.sample(g, f.kinematics.positionAngle(g, i, theta));
        volume = t.volume;
        volumeRate = t.dVolume_dPsi * u.shaftSpeed * f.kinematics.angleRatio(g);
      }
      const double term = s.density * volume / s.bulkModulus * rates[k] + s.density * volumeRate;
      storedMassRate += term;
      scale += std::abs(term);
    }
    EXPECT_NEAR(storedMassRate, flows.inletMassFlow - flows.outletMassFlow, 1e-10 * scale) << theta;
  }
}

TEST(FluidNetwork, PressureTorqueByMomentsEqualsVirtualWorkWithoutTipGap) {
  // With the tips touching the bore every TSV is a closed chamber of the rigid gears, and the
  // drive torque from the pressures is -sum p dV/dtheta (virtual work, frictionless mesh).
  const Fixture f{withTipClearance(0.0)};
  PumpInputs u;
  for (double theta : {0.0, 0.05, 0.17, 0.31, 0.9}) {
    const std::vector<double> p = f.network.initialPressures(theta, u);
    std::vector<double> rates(p.size());
    NetworkFlows flows;
    f.network.evaluate(theta, u, p, rates, flows);
    EXPECT_NEAR(flows.pressureTorque, flows.virtualWorkPressureTorque, 1e-3 * std::abs(flows.virtualWorkPressureTorque))
        << theta;
  }
}

TEST(FluidNetwork, EqualGearsPairDriveAndDrivenToothSpacesByIndex) {
  const Fixture f;
  ToothSpaceKinematics searching{f.geometry};
  searching.setSearchPartners(true);
  for (int step = 0; step < 200; ++step) {
    const double theta = 2.0 * std::numbers::pi * step / 200.0;
    for (int i = 0; i < f.kinematics.teeth(0); ++i) {
      const double psi = f.kinematics.positionAngle(0, i, theta);
      if (f.kinematics.sample(0, psi).meshPartnerArea <= 0.0) continue;  // only chambers in the mesh
      EXPECT_EQ(searching.meshPartner(i, theta), f.kinematics.meshPartner(i, theta)) << theta << " " << i;
    }
  }
}
