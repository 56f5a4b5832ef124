// Closed-form references for the geometry tests (PHYSICS.md), and the kinematic delivery
// computed from the tables the way the fluid network connects the TSVs.
//
// The tables model the single-flank mesh with backlash (gear_pair.hpp): the fluid between
// the gears forms chambers separated by the drive-flank contacts, and with ideal grooves
// the outlet/inlet separation is the drive contact whose distance s from the pitch point
// sweeps [-p_b/2, p_b/2] once per mesh period. PHYSICS.md (equal gears):
//   Q(s) = b omega (r_a^2 - r_w^2 - s^2), D = 2 pi b (r_a^2 - a^2/4 - p_b^2/12),
//   (Q_max - Q_min) / Q_mean = (p_b^2/4) / (r_a^2 - r_w^2 - p_b^2/12).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "pump/geometry/angle_table.hpp"
#include "pump/geometry/tooth_space_tables.hpp"

namespace gp::pump::test {

inline double closedFormDisplacement(const PumpGeometry& g) {  // PHYSICS.md
  const auto& d = g.derived;
  const double ra = d.tipRadius[0], a = d.centreDistance, pb = d.basePitch;
  return 2.0 * std::numbers::pi * g.parameters.faceWidth * (ra * ra - a * a / 4.0 - pb * pb / 12.0);
}
inline double closedFormNonUniformity(const PumpGeometry& g) {  // PHYSICS.md
  const auto& d = g.derived;
  const double ra = d.tipRadius[0], rw = d.workingPitchRadius[0], pb = d.basePitch;
  return (pb * pb / 4.0) / (ra * ra - rw * rw - pb * pb / 12.0);
}
// Q(s) / omega of PHYSICS.md.
inline double closedFormFlow(const PumpGeometry& g, double s) {
  const auto& d = g.derived;
  const double ra = d.tipRadius[0], rw = d.workingPitchRadius[0];
  return g.parameters.faceWidth * (ra * ra - rw * rw - s * s);
}

// Delivered flow per unit drive shaft speed (m3/rad) at shaft angle theta:
// Q / omega = - sum over both gears and all TSVs of (dpsi/dtheta) w_out dV/dpsi, with
// w_out = A_out / (A_out + A_in) the share of the TSV's connections that go to the outlet
// (direct and through the groove); TSVs connected to neither do not change volume.
// idealSwitch: instead of the table connections, a TSV in the mesh zone counts as outlet
// side exactly while psi < psiOfMinimumVolume (the ideal groove of PHYSICS.md); used for
// helical gears, whose slices open to both sides at once.
class KinematicFlow {
 public:
  explicit KinematicFlow(const PumpGeometry& g, bool idealSwitch = false) : g_(g), ideal_(idealSwitch) {
    for (const ToothSpaceTable& t : g.toothSpace) {
      std::vector<double> out(t.samples()), in(t.samples());
      for (int k = 0; k < t.samples(); ++k) {
        out[k] = t.outletOpeningArea[k] + t.outletGrooveArea[k];
        in[k] = t.inletOpeningArea[k] + t.inletGrooveArea[k];
      }
      dV_.emplace_back(t.dVolume_dPsi, PeriodicTable::Kind::spline);
      out_.emplace_back(out, PeriodicTable::Kind::monotone);
      in_.emplace_back(in, PeriodicTable::Kind::monotone);
    }
  }
  double perShaftSpeed(double theta) const {
    const int z[2] = {g_.parameters.teeth1, g_.parameters.teeth2};
    const double ratio[2] = {1.0, static_cast<double>(z[0]) / z[1]};
    double q = 0;
    for (int gear = 0; gear < 2; ++gear)
      for (int i = 0; i < z[gear]; ++i) {
        const double psi = g_.phaseAtZeroShaftAngle[gear] + ratio[gear] * theta + 2.0 * std::numbers::pi * i / z[gear];
        const double o = std::max(0.0, out_[gear].value(psi)), n = std::max(0.0, in_[gear].value(psi));
        double w = o + n > 0 ? o / (o + n) : 0.0;
        if (ideal_) w = std::remainder(psi - g_.toothSpace[gear].psiOfMinimumVolume, 2.0 * std::numbers::pi) < 0 ? 1.0 : 0.0;
        q -= ratio[gear] * w * dV_[gear].value(psi);
      }
    return q;
  }

 private:
  const PumpGeometry& g_;
  bool ideal_ = false;
  std::vector<PeriodicTable> dV_, out_, in_;
};

}  // namespace gp::pump::test
