#include "pump/geometry/section_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "pump/geometry/tooth_space_openings.hpp"
#include "pump/geometry/tooth_space_section.hpp"

namespace gp::pump::geometry {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDerivativeStep = 1e-5;  // rad; the area is C1 in psi (polygon clipping)

// Contact ratio from the sampled gap between the trailing tooth's front flank and the other
// gear: conjugate flanks touch and separate tangentially, so the gap grows like the square
// of the angle past each end of contact; sqrt(gap) is extrapolated linearly to zero from
// the first two samples clear of the polygon discretisation floor.
double meshContactRatio(const std::vector<double>& gaps, double expectedStart, double expectedSpan,
                        const ToothProfile& own) {
  const int n = static_cast<int>(gaps.size());
  const double dpsi = 2.0 * kPi / n;
  const double floor = 5e-3 * own.normalModule, ceiling = 4e-2 * own.normalModule;
  auto edge = [&](double expected, int direction) {
    // Walk outwards from the expected end of contact (direction -1: towards smaller psi).
    const int k0 = static_cast<int>(std::lround(expected / dpsi));
    double psi1 = 0, g1 = -1;
    for (int j = -30; j < 60; ++j) {
      const int k = k0 + direction * j;
      const double g = gaps[((k % n) + n) % n];
      if (!(g < ceiling) || g < floor) continue;
      if (g1 < 0) {
        psi1 = k * dpsi;
        g1 = g;
      } else {
        const double psi2 = k * dpsi;
        const double s1 = std::sqrt(g1), s2 = std::sqrt(g);
        if (s2 <= s1) return std::numeric_limits<double>::quiet_NaN();
        return psi1 - s1 * (psi2 - psi1) / (s2 - s1);
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  };
  const double start = edge(expectedStart, -1), end = edge(expectedStart + expectedSpan, +1);
  if (!(end > start)) return 0.0;
  return (end - start) * own.teeth / (2.0 * kPi);
}
}  // namespace

SectionTable sampleSection(const GearPairParameters& p, const GearPairGeometry& pair, int gear) {
  const ToothProfile& own = pair.gear[gear];
  const ToothProfile& other = pair.gear[1 - gear];
  std::array<Vec2, kDividingPoints> dividing = pair.dividingLine;
  if (gear == 1)  // the driven gear's section frame is the global frame mirrored x -> a - x
    for (Vec2& v : dividing) v.x = pair.centreDistance - v.x;
  const ToothSpaceSection section(own, other, pair.centreDistance, pair.boreRadius[gear], pair.boreRadius[1 - gear],
                                  pair.otherPhase[gear], dividing);
  const int n = p.tableSamples;
  SectionTable t;
  for (auto* v : {&t.area, &t.dArea_dPsi, &t.outletOpening, &t.inletOpening, &t.casingOutlet, &t.casingInlet, &t.tipSeal,
                  &t.momentOwn, &t.momentOther, &t.forceOwnX, &t.forceOwnY, &t.forceOtherX, &t.forceOtherY})
    v->assign(n, 0.0);
  t.trailingGap.assign(n, kFarGap);
  t.leadingGap.assign(n, kFarGap);
  t.meshHalfWidth = section.meshHalfWidth();
  // The flank gaps matter a pitch beyond the mesh zone (the other tooth approaching).
  const double gapZone = section.meshHalfWidth() + 2.0 * own.halfPitchAngle();
  for (int k = 0; k < n; ++k) {
    const double psi = std::remainder(2.0 * kPi * k / n, 2.0 * kPi);
    const bool inMesh = std::abs(psi) < section.meshHalfWidth();
    t.area[k] = section.area(psi);
    t.dArea_dPsi[k] = inMesh ? (section.area(psi + kDerivativeStep) - section.area(psi - kDerivativeStep)) /
                                   (2.0 * kDerivativeStep)
                             : 0.0;
    const SectionLoads loads = section.loads(psi);
    t.momentOwn[k] = loads.momentOnOwn;
    t.momentOther[k] = loads.momentOnOther;
    t.forceOwnX[k] = loads.forceOnOwn.x;
    t.forceOwnY[k] = loads.forceOnOwn.y;
    t.forceOtherX[k] = loads.forceOnOther.x;
    t.forceOtherY[k] = loads.forceOnOther.y;
    t.tipSeal[k] = leadingTipSealFraction(own, psi, p.casingSealStart, p.casingSealEnd);
    t.casingOutlet[k] = casingOutletWidth(own, psi, p.casingSealEnd);
    t.casingInlet[k] = casingInletWidth(own, psi, p.casingSealStart);
    if (std::abs(psi) <= gapZone) {
      t.trailingGap[k] = std::min(kFarGap, section.trailingGap(psi));
      t.leadingGap[k] = std::min(kFarGap, section.leadingGap(psi));
      if (inMesh && k % 4 == 0 && section.penetration(psi) > 1e-4 * own.normalModule)
        throw std::invalid_argument(std::string(gear == 0 ? "profileShift1" : "profileShift2") +
                                    ": interference, the other gear's outline cuts into this gear's teeth");
    }
  }
  // Drive contact of the drive gear: on the trailing tooth's front flank.
  if (gear == 0)
    t.meshContactRatio = meshContactRatio(t.trailingGap, pair.trailingContactStart[0], pair.contactSpan[0], own);
  return t;
}

SectionTable reflectedTwin(const SectionTable& d, const GearPairParameters& p, const GearPairGeometry& pair) {
  const int n = static_cast<int>(d.area.size());
  const ToothProfile& own = pair.gear[1];
  SectionTable t = d;
  for (int k = 0; k < n; ++k) {
    const int j = (n - k) % n;  // sample of -psi
    t.area[k] = d.area[j];
    t.dArea_dPsi[k] = -d.dArea_dPsi[j];
    t.momentOwn[k] = -d.momentOwn[j];
    t.momentOther[k] = -d.momentOther[j];
    t.forceOwnX[k] = d.forceOwnX[j];
    t.forceOwnY[k] = -d.forceOwnY[j];
    t.forceOtherX[k] = d.forceOtherX[j];
    t.forceOtherY[k] = -d.forceOtherY[j];
    t.trailingGap[k] = d.leadingGap[j];
    t.leadingGap[k] = d.trailingGap[j];
    const double psi = std::remainder(2.0 * kPi * k / n, 2.0 * kPi);
    t.tipSeal[k] = leadingTipSealFraction(own, psi, p.casingSealStart, p.casingSealEnd);
    t.casingOutlet[k] = casingOutletWidth(own, psi, p.casingSealEnd);
    t.casingInlet[k] = casingInletWidth(own, psi, p.casingSealStart);
  }
  t.meshContactRatio = 0;
  return t;
}

}  // namespace gp::pump::geometry
