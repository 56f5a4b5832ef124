// Pressure loads against virtual work.
//
// For a pressure p in one TSV, the gears' pressure torques do the work the fluid does on
// its expanding boundary: M_own dpsi_own + M_other dpsi_other = p dV, and dpsi_other =
// (z_own / z_other) dpsi_own, so per unit pressure M_own + (z_own/z_other) M_other = dV/dpsi.
// Exact when the TSV has no moving boundary other than the gear surfaces: the bore and the
// radical line are fixed, and the sector lines (tooth centre lines) cross fluid only in
// the tip clearance, so the test uses tipClearance = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pump/geometry/tooth_space_tables.hpp"

namespace gp::pump {
namespace {

void expectVirtualWork(const GearPairParameters& p) {
  const PumpGeometry g = computePumpGeometry(p);
  const int z[2] = {p.teeth1, p.teeth2};
  for (int gear = 0; gear < 2; ++gear) {
    const ToothSpaceTable& t = g.toothSpace[gear];
    const double ratio = static_cast<double>(z[gear]) / z[1 - gear];
    double scale = 0, worst = 0;
    for (double v : t.dVolume_dPsi) scale = std::max(scale, std::abs(v));
    for (int k = 0; k < t.samples(); ++k)
      worst = std::max(worst, std::abs(t.momentOnOwnGear[k] + ratio * t.momentOnOtherGear[k] - t.dVolume_dPsi[k]));
    std::printf("gear %d: max |M_own + ratio M_other - dV/dpsi| = %.2e of max |dV/dpsi|\n", gear, worst / scale);
    EXPECT_LT(worst, 0.01 * scale) << "gear " << gear;
  }
}

TEST(PressureLoads, MomentsMatchVirtualWorkEqualGears) { expectVirtualWork(GearPairParameters{}); }

TEST(PressureLoads, MomentsMatchVirtualWorkUnequalGears) {
  GearPairParameters p;
  p.teeth2 = 14;
  p.profileShift2 = 0.2;
  p.addendumCoefficient = 1.0;
  expectVirtualWork(p);
}

TEST(PressureLoads, SealedTsvLoadsOnlyItsOwnGearRadially) {
  const PumpGeometry g = computePumpGeometry(GearPairParameters{});
  const ToothSpaceTable& t = g.toothSpace[0];
  const int k = t.samples() / 2;  // psi = pi, far side of the casing
  EXPECT_NEAR(t.momentOnOwnGear[k], 0.0, 1e-12);
  EXPECT_EQ(t.momentOnOtherGear[k], 0.0);
  // The projected area of the space between two tip corners (chord times b), pointing
  // away from the bore, i.e. towards +x at psi = pi (pressure pushes the gear away).
  const auto& d = g.derived;
  const double chord = 2.0 * d.tipRadius[0] * std::sin(std::numbers::pi / g.parameters.teeth1);
  EXPECT_NEAR(t.forceOnOwnGearX[k] / (chord * g.parameters.faceWidth), 1.0, 1e-3);
  EXPECT_NEAR(t.forceOnOwnGearY[k], 0.0, 1e-12);
  // Driven gear mirrored: its TSV at psi = pi lies at x > a, pushed towards -x.
  EXPECT_NEAR(g.toothSpace[1].forceOnOwnGearX[k], -t.forceOnOwnGearX[k], 1e-15);
}

}  // namespace
}  // namespace gp::pump
