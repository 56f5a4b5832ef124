#include "pump/tooth_space_kinematics.hpp"

#include <cmath>
#include <numbers>

namespace gp::pump {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::vector<double> sum(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> s(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) s[k] = a[k] + b[k];
  return s;
}
}  // namespace

ToothSpaceKinematics::ToothSpaceKinematics(const PumpGeometry& geometry) {
  teeth_ = {geometry.parameters.teeth1, geometry.parameters.teeth2};
  ratio_ = static_cast<double>(teeth_[0]) / static_cast<double>(teeth_[1]);
  phase_ = geometry.phaseAtZeroShaftAngle;
  for (const ToothSpaceTable& t : geometry.toothSpace) {
    // Areas are interpolated monotonically (never below zero); loads and the volume with a
    // smooth periodic spline, whose derivative integrates to zero over a revolution, so a
    // TSV returns to the same volume and its mass balance closes.
    tables_.push_back(GearTables{
        PeriodicTable(t.volume, PeriodicTable::Kind::spline),
        PeriodicTable(sum(t.inletOpeningArea, t.inletGrooveArea), PeriodicTable::Kind::monotone),
        PeriodicTable(sum(t.outletOpeningArea, t.outletGrooveArea), PeriodicTable::Kind::monotone),
        PeriodicTable(t.leadingTipSealFraction, PeriodicTable::Kind::monotone),
        PeriodicTable(t.momentOnOwnGear, PeriodicTable::Kind::spline),
        PeriodicTable(t.momentOnOtherGear, PeriodicTable::Kind::spline),
        PeriodicTable(t.forceOnOwnGearX, PeriodicTable::Kind::spline),
        PeriodicTable(t.forceOnOwnGearY, PeriodicTable::Kind::spline),
        PeriodicTable(t.forceOnOtherGearX, PeriodicTable::Kind::spline),
        PeriodicTable(t.forceOnOtherGearY, PeriodicTable::Kind::spline),
    });
  }
}

double ToothSpaceKinematics::positionAngle(int gear, int toothSpace, double shaftAngle) const {
  const double psi = phase_[gear] + angleRatio(gear) * shaftAngle + kTwoPi * toothSpace / teeth_[gear];
  const double wrapped = std::fmod(psi, kTwoPi);
  return wrapped < 0 ? wrapped + kTwoPi : wrapped;
}

ToothSpaceSample ToothSpaceKinematics::sample(int gear, double psi) const {
  const GearTables& t = tables_[gear];
  ToothSpaceSample s;
  s.psi = psi;
  s.volume = t.volume.value(psi);
  s.dVolume_dPsi = t.volume.derivative(psi);
  s.inletArea = std::max(0.0, t.inletArea.value(psi));
  s.outletArea = std::max(0.0, t.outletArea.value(psi));
  s.leadingTipSealFraction = std::clamp(t.tipSeal.value(psi), 0.0, 1.0);
  s.momentOnOwnGear = t.momentOwn.value(psi);
  s.momentOnOtherGear = t.momentOther.value(psi);
  s.forceOnOwnGear = {t.forceOwnX.value(psi), t.forceOwnY.value(psi)};
  s.forceOnOtherGear = {t.forceOtherX.value(psi), t.forceOtherY.value(psi)};
  return s;
}

}  // namespace gp::pump
