// The induction motor's physics against closed forms: Kloss' curve through the rated point
// and its peak, the steady speed under a load (bisection, independent of the model's
// code path) and the linearised load-step response (an RK4 integration of the model's
// equation of motion against the closed-form exponential).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "circuit/prime_mover/induction_motor.hpp"

namespace gp::circuit {
namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;

// RK4 of J dw/dt = T(w) - T_L - b w, fixed step: an integration independent of CVODES.
double integrateSpeed(const InductionMotor& motor, double speed, double load, double duration, double step) {
  const auto f = [&](double w) { return motor.acceleration(w, load); };
  const long n = std::lround(duration / step);
  for (long i = 0; i < n; ++i) {
    const double k1 = f(speed), k2 = f(speed + 0.5 * step * k1), k3 = f(speed + 0.5 * step * k2),
                 k4 = f(speed + step * k3);
    speed += step / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return speed;
}

// The stable operating speed under `load`: T(w) = T_L + b w on the branch between the
// breakdown speed and synchronous speed, by bisection on Kloss' formula written out here.
double bisectSteadySpeed(const InductionMotorParameters& p, double load) {
  const double k = p.breakdownTorqueRatio;
  const double sb = p.ratedSlip * (k + std::sqrt(k * k - 1.0));
  const double tb = k * p.ratedTorque;
  const auto residual = [&](double w) {
    const double s = (p.synchronousSpeed - w) / p.synchronousSpeed;
    return 2.0 * tb / (s / sb + sb / s) - load - p.viscousFriction * w;
  };
  double lo = p.synchronousSpeed * (1.0 - sb), hi = p.synchronousSpeed * (1.0 - 1e-12);
  EXPECT_GT(residual(lo), 0.0);
  EXPECT_LT(residual(hi), 0.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(InductionMotor, DefaultsAreA15kW4PoleMotor) {
  const InductionMotor motor{InductionMotorParameters{}};
  const InductionMotorParameters& p = motor.parameters();
  EXPECT_NEAR(p.synchronousSpeed / kRpm, 1800.0, 1e-9);
  const double ratedSpeed = p.synchronousSpeed * (1.0 - p.ratedSlip);
  EXPECT_NEAR(ratedSpeed / kRpm, 1755.0, 1e-9);
  EXPECT_NEAR(p.ratedTorque * ratedSpeed, 15e3, 15.0);  // 15 kW within 0.1 %
  // s_b = 0.025 (2.8 + sqrt(6.84)) = 0.13538: breakdown at 1556 rpm.
  EXPECT_NEAR(motor.breakdownSlip(), 0.025 * (2.8 + std::sqrt(6.84)), 1e-15);
  EXPECT_NEAR(motor.breakdownSlip(), 0.135383, 1e-6);
}

TEST(InductionMotor, CurvePassesThroughTheRatedPointAndPeaksAtBreakdown) {
  for (const double k : {1.5, 2.8, 3.2}) {
    for (const double sr : {0.01, 0.025, 0.06}) {
      InductionMotorParameters p;
      p.breakdownTorqueRatio = k;
      p.ratedSlip = sr;
      const InductionMotor motor{p};
      const double ws = p.synchronousSpeed;
      EXPECT_NEAR(motor.torque(ws * (1.0 - sr)), p.ratedTorque, 1e-12 * p.ratedTorque) << k << " " << sr;
      const double sb = motor.breakdownSlip();
      EXPECT_NEAR(sb, sr * (k + std::sqrt(k * k - 1.0)), 1e-15);
      EXPECT_GT(sb, sr);  // the rated point lies on the stable branch
      EXPECT_NEAR(motor.torque(ws * (1.0 - sb)), k * p.ratedTorque, 1e-12 * p.ratedTorque);
      // A maximum: the slope vanishes there and the torque is lower on both sides.
      EXPECT_NEAR(motor.torqueSlope(ws * (1.0 - sb)), 0.0, 1e-12 * p.ratedTorque / ws);
      for (const double f : {0.9, 0.99, 1.01, 1.1})
        EXPECT_LT(motor.torque(ws * (1.0 - f * sb)), k * p.ratedTorque);
    }
  }
}

TEST(InductionMotor, NoTorqueAtSynchronousSpeedAndGeneratorAbove) {
  const InductionMotor motor{InductionMotorParameters{}};
  const double ws = motor.parameters().synchronousSpeed;
  EXPECT_EQ(motor.torque(ws), 0.0);
  for (const double s : {0.01, 0.1, 0.5}) EXPECT_NEAR(motor.torque(ws * (1.0 + s)), -motor.torque(ws * (1.0 - s)), 1e-12);
  // Standstill: 2 T_b s_b / (1 + s_b^2) = 2 * 228.48 * 0.13538 / 1.01833 = 60.75 N.m, a
  // locked-rotor torque below the rated one: Kloss' formula is known to underestimate it
  // (it ignores the rotor's deep-bar effect); documented in the README.
  EXPECT_NEAR(motor.torque(0.0), 60.75, 0.01);
}

TEST(InductionMotor, SlopeIsTheDerivativeOfTheCurve) {
  const InductionMotor motor{InductionMotorParameters{}};
  const double ws = motor.parameters().synchronousSpeed;
  for (const double w : {0.0, 0.5 * ws, 0.9 * ws, 0.975 * ws, ws, 1.05 * ws}) {
    const double e = 1e-4;
    const double fd = (motor.torque(w + e) - motor.torque(w - e)) / (2.0 * e);
    EXPECT_NEAR(motor.torqueSlope(w), fd, 1e-6 * std::abs(fd) + 1e-9) << w;
  }
}

TEST(InductionMotor, SteadySpeedUnderLoadSolvesTheTorqueBalance) {
  const InductionMotorParameters p;
  const InductionMotor motor{p};
  for (const double fraction : {0.0, 0.3, 1.0, 2.0}) {
    const double load = fraction * p.ratedTorque;
    const double expected = bisectSteadySpeed(p, load);
    // From synchronous speed, 1 s = ~200 time constants, step 10 us (~1/500 of one).
    const double speed = integrateSpeed(motor, p.synchronousSpeed, load, 1.0, 1e-5);
    EXPECT_NEAR(speed, expected, 1e-9 * expected) << "load " << load;
    if (fraction == 1.0) {
      // Rated load: the rated speed less the friction's share, b w = 0.64 N.m of
      // 81.6 at a slope T_r/s_r: (0.64 / 81.6) 0.025 w_s ~ 0.037 rad/s below 1755 rpm.
      EXPECT_LT(speed, p.synchronousSpeed * (1.0 - p.ratedSlip));
      EXPECT_GT(speed, p.synchronousSpeed * (1.0 - p.ratedSlip) - 0.05);
    }
  }
}

TEST(InductionMotor, LoadStepResponseIsTheLinearisedFirstOrderLag) {
  const InductionMotorParameters p;
  const InductionMotor motor{p};
  const double load0 = p.ratedTorque;
  const double w0 = bisectSteadySpeed(p, load0);
  // The time constant from the closed-form slope at the rated slip, and written out:
  // dT/ds(s_r) = (T_r / s_r)(s_b^2 - s_r^2)/(s_b^2 + s_r^2), so near the rated point
  // tau = J w_s s_r / (T_r (s_b^2 - s_r^2)/(s_b^2 + s_r^2) + b w_s s_r).
  const double stiffness = p.viscousFriction - motor.torqueSlope(w0);  // N.m.s/rad, > 0
  const double tau = p.inertia / stiffness;
  const double sr = p.ratedSlip, sb = motor.breakdownSlip(), ws = p.synchronousSpeed;
  const double tauRated = p.inertia * ws * sr /
                          (p.ratedTorque * (sb * sb - sr * sr) / (sb * sb + sr * sr) + p.viscousFriction * ws * sr);
  EXPECT_NEAR(tau, tauRated, 0.005 * tauRated);  // w0 lies 0.03 % of w_s off the rated point
  EXPECT_NEAR(tau, 4.954e-3, 0.001e-3);          // 5.0 ms
  // A step of 1 % of the rated torque: the speed falls by dT/K (1 - exp(-t/tau)).
  const double dLoad = 0.01 * p.ratedTorque;
  const double drop = dLoad / stiffness;
  double w = w0, t = 0.0;
  for (const double factor : {0.5, 1.0, 2.0, 5.0}) {
    const double tEnd = factor * tau;
    w = integrateSpeed(motor, w, load0 + dLoad, tEnd - t, tau / 2000.0);
    t = tEnd;
    const double expected = w0 - drop * (1.0 - std::exp(-t / tau));
    // The curvature of T(w) over the 0.0025 rad/s excursion changes the slope by ~0.1 %.
    EXPECT_NEAR(w, expected, 2e-3 * drop) << "t = " << factor << " tau";
  }
}

TEST(InductionMotor, RefusesParametersWithoutAMotor) {
  const auto message = [](InductionMotorParameters p) {
    try {
      InductionMotor motor{p};
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  InductionMotorParameters p;
  p.breakdownTorqueRatio = 1.0;
  EXPECT_NE(message(p).find("breakdownTorqueRatio"), std::string::npos) << message(p);
  p = {};
  p.ratedSlip = 0.0;
  EXPECT_NE(message(p).find("ratedSlip"), std::string::npos);
  p = {};
  p.ratedSlip = 1.0;
  EXPECT_NE(message(p).find("ratedSlip"), std::string::npos);
  p = {};
  p.inertia = 0.0;
  EXPECT_NE(message(p).find("inertia"), std::string::npos);
  p = {};
  p.synchronousSpeed = -1.0;
  EXPECT_NE(message(p).find("synchronousSpeed"), std::string::npos);
  p = {};
  p.viscousFriction = -1e-3;
  EXPECT_NE(message(p).find("viscousFriction"), std::string::npos);
  p = {};
  p.initialSpeed = std::nan("");
  EXPECT_NE(message(p).find("initialSpeed"), std::string::npos);
}

}  // namespace
}  // namespace gp::circuit
