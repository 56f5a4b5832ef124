// A three-phase induction motor as a torque source on the pump shaft: the steady-state
// torque-speed curve of Kloss' formula and the rotor's equation of motion
//   J dw/dt = T_motor(w) - T_load - b w.
// Kloss' formula (the textbook form with the stator resistance neglected, e.g. R. Fischer,
// Elektrische Maschinen, Hanser, the chapter on the asynchronous machine):
//   T(s) = 2 T_b / (s/s_b + s_b/s) = 2 T_b s s_b / (s^2 + s_b^2),   s = (w_s - w) / w_s,
// odd in s (generator above synchronous speed) and written in the second form, which is
// regular at s = 0. The breakdown slip follows from the rated point (T_r at s_r) and the
// breakdown torque T_b = k T_r: T(s_r) = T_r gives s_b^2 - 2 k s_r s_b + s_r^2 = 0, whose
// larger root s_b = s_r (k + sqrt(k^2 - 1)) puts the rated point on the stable branch.
// The curve is quasi-static: the electromagnetic transients (stator and rotor flux, time
// constants of tens to a hundred milliseconds at this size) are not modelled.
#pragma once

#include <numbers>

namespace gp::circuit {

struct InductionMotorParameters {
  // rad/s: 4 poles at 60 Hz, 2 pi 60 / 2 (1800 rpm).
  double synchronousSpeed = 2.0 * std::numbers::pi * 60.0 / 2.0;
  // A 15 kW 4-pole 60 Hz motor at 1755 rpm (catalogue-typical, not one datasheet):
  // 15 kW / (1755 rpm) = 81.6 N.m.
  double ratedTorque = 81.6;              // N.m
  double ratedSlip = 0.025;               // 1, (1800 - 1755) / 1800
  double breakdownTorqueRatio = 2.8;      // 1, T_b / T_r (catalogues: 2.5-3)
  double inertia = 0.08;                  // kg.m2, rotor (~0.07) plus coupling
  // N.m.s/rad: friction and windage ~0.8 % of the rating (120 W) at rated speed.
  double viscousFriction = 0.0035;
  double initialSpeed = 2.0 * std::numbers::pi * 60.0 / 2.0;  // rad/s, synchronous (no load)
};

class InductionMotor {
 public:
  // Throws std::invalid_argument naming the parameter for values without a motor
  // (non-positive speed, torque, slip or inertia, k <= 1, ...).
  explicit InductionMotor(const InductionMotorParameters& parameters);

  const InductionMotorParameters& parameters() const { return p_; }
  double breakdownSlip() const { return breakdownSlip_; }
  double breakdownTorque() const { return breakdownTorque_; }

  double slip(double speed) const { return (p_.synchronousSpeed - speed) / p_.synchronousSpeed; }
  // N.m, electromagnetic torque at the rotor speed (rad/s).
  double torque(double speed) const;
  // dT/dw at the rotor speed (N.m.s/rad): -(1/w_s) dT/ds, for the linearised response.
  double torqueSlope(double speed) const;
  // rad/s2: the rotor's angular acceleration under the load torque (N.m).
  double acceleration(double speed, double loadTorque) const {
    return (torque(speed) - loadTorque - p_.viscousFriction * speed) / p_.inertia;
  }

 private:
  InductionMotorParameters p_;
  double breakdownSlip_ = 0.0;
  double breakdownTorque_ = 0.0;
};

}  // namespace gp::circuit
