#include "circuit/prime_mover/induction_motor.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "circuit/require_positive.hpp"

namespace gp::circuit {

InductionMotor::InductionMotor(const InductionMotorParameters& parameters) : p_(parameters) {
  requirePositive(p_.synchronousSpeed, "synchronousSpeed");
  requirePositive(p_.ratedTorque, "ratedTorque");
  requirePositive(p_.inertia, "inertia");
  if (!(p_.ratedSlip > 0.0 && p_.ratedSlip < 1.0))
    throw std::invalid_argument("ratedSlip = " + std::to_string(p_.ratedSlip) +
                                " must lie in (0, 1): the rated point is a motoring point below synchronous speed");
  // k = 1 would put the rated point at breakdown, k < 1 has no real s_b.
  if (!(p_.breakdownTorqueRatio > 1.0) || !std::isfinite(p_.breakdownTorqueRatio))
    throw std::invalid_argument("breakdownTorqueRatio = " + std::to_string(p_.breakdownTorqueRatio) +
                                " must exceed 1: the breakdown torque lies above the rated torque");
  if (!(p_.viscousFriction >= 0.0) || !std::isfinite(p_.viscousFriction))
    throw std::invalid_argument("viscousFriction = " + std::to_string(p_.viscousFriction) +
                                " must be non-negative and finite");
  if (!std::isfinite(p_.initialSpeed))
    throw std::invalid_argument("initialSpeed = " + std::to_string(p_.initialSpeed) + " must be finite");
  const double k = p_.breakdownTorqueRatio;
  breakdownSlip_ = p_.ratedSlip * (k + std::sqrt(k * k - 1.0));
  breakdownTorque_ = k * p_.ratedTorque;
}

double InductionMotor::torque(double speed) const {
  const double s = slip(speed);
  const double sb = breakdownSlip_;
  return 2.0 * breakdownTorque_ * s * sb / (s * s + sb * sb);
}

double InductionMotor::torqueSlope(double speed) const {
  // dT/ds = 2 T_b s_b (s_b^2 - s^2) / (s^2 + s_b^2)^2, ds/dw = -1/w_s.
  const double s = slip(speed);
  const double sb = breakdownSlip_;
  const double d = s * s + sb * sb;
  return -2.0 * breakdownTorque_ * sb * (sb * sb - s * s) / (d * d) / p_.synchronousSpeed;
}

}  // namespace gp::circuit
