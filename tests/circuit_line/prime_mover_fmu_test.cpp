// The PrimeMover FMU (CVODES through the circuit runtime) against the closed forms of the
// motor's physics: the steady speed under a load (bisection on Kloss' formula), the
// load-step lag of the linearised equation, the angle as the speed's integral, the output
// derivatives as the equation of motion; refusals with names; FMU state bitwise.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "circuit/prime_mover/induction_motor.hpp"
#include "circuit_fmu.hpp"

namespace circuittest {
namespace {

using gp::circuit::InductionMotor;
using gp::circuit::InductionMotorParameters;

double bisectSteadySpeed(const InductionMotorParameters& p, double load) {
  const double k = p.breakdownTorqueRatio;
  const double sb = p.ratedSlip * (k + std::sqrt(k * k - 1.0));
  const auto residual = [&](double w) {
    const double s = (p.synchronousSpeed - w) / p.synchronousSpeed;
    return 2.0 * k * p.ratedTorque / (s / sb + sb / s) - load - p.viscousFriction * w;
  };
  double lo = p.synchronousSpeed * (1.0 - sb), hi = p.synchronousSpeed * (1.0 - 1e-12);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(PrimeMoverFmu, SteadySpeedUnderLoadSolvesTheTorqueBalance) {
  const InductionMotorParameters p;
  for (const double load : {20.0, 81.6, 150.0}) {
    Instance motor("PrimeMover");
    motor.initialize({{"shaft.torque", load}});
    EXPECT_EQ(motor.get("breakdownSlip"), InductionMotor(p).breakdownSlip());
    motor.advance(0.3, 1e-3);  // 60 time constants
    const double expected = bisectSteadySpeed(p, load);
    EXPECT_NEAR(motor.get("shaft.speed"), expected, 1e-8 * expected) << load;
    EXPECT_NEAR(motor.get("motor.torque"), load + p.viscousFriction * expected, 1e-6) << load;
    EXPECT_NEAR(motor.get("slip"), 1.0 - expected / p.synchronousSpeed, 1e-10);
    // In steady state the angle advances by w dt.
    const double angle = motor.get("shaft.angle");
    motor.advance(0.4, 1e-3);
    EXPECT_NEAR(motor.get("shaft.angle") - angle, 0.1 * expected, 1e-7 * 0.1 * expected);
  }
}

// From the steady state under the rated torque, a load step of 1 %: the speed falls along
// w0 - dT/K (1 - exp(-t/tau)), K = b - dT/dw, tau = J / K (4.95 ms), sampled at 0.1 tau.
TEST(PrimeMoverFmu, LoadStepFollowsTheLinearisedLag) {
  const InductionMotorParameters p;
  const InductionMotor curve(p);
  const double w0 = bisectSteadySpeed(p, p.ratedTorque);
  const double stiffness = p.viscousFriction - curve.torqueSlope(w0);
  const double tau = p.inertia / stiffness;
  Instance motor("PrimeMover");
  motor.initialize({{"shaft.torque", p.ratedTorque}, {"initialSpeed", w0}});
  const double h = tau / 10.0;
  motor.advance(20.0 * h, h);
  EXPECT_NEAR(motor.get("shaft.speed"), w0, 1e-9 * w0);  // started in equilibrium
  const double dLoad = 0.01 * p.ratedTorque, drop = dLoad / stiffness;
  motor.set("shaft.torque", p.ratedTorque + dLoad);
  const double tStep = motor.time();
  for (int k = 1; k <= 50; ++k) {
    motor.advance(tStep + k * h, h);
    const double expected = w0 - drop * (1.0 - std::exp(-(motor.time() - tStep) / tau));
    // The slope changes by ~0.1 % over the excursion (Kloss' curvature).
    EXPECT_NEAR(motor.get("shaft.speed"), expected, 2e-3 * drop) << "t = " << k << " h";
  }
}

// A start from standstill without load or friction: J dw = T(w) dt with dw = -w_s ds, so
// the time to slip s_e is J w_s / (2 T_b s_b) [(1 - s_e^2) / 2 + s_b^2 ln(1 / s_e)]
// (Kloss' curve integrated in closed form): 0.1309 s to 90 % of synchronous speed.
TEST(PrimeMoverFmu, SpinUpFromStandstillTakesTheClosedFormTime) {
  InductionMotorParameters p;
  p.viscousFriction = 0.0;
  const InductionMotor curve(p);
  const double sb = curve.breakdownSlip(), tb = curve.breakdownTorque(), se = 0.1;
  const double expected =
      p.inertia * p.synchronousSpeed / (2.0 * tb * sb) * (0.5 * (1.0 - se * se) + sb * sb * std::log(1.0 / se));
  EXPECT_NEAR(expected, 0.13094, 0.00001);
  Instance motor("PrimeMover");
  motor.initialize({{"initialSpeed", 0.0}, {"viscousFriction", 0.0}});
  const double target = (1.0 - se) * p.synchronousSpeed, h = 1e-4;
  double previous = motor.get("shaft.speed"), crossing = -1.0;
  for (int k = 1; k <= 2000 && crossing < 0.0; ++k) {
    motor.advance(k * h, h);
    const double w = motor.get("shaft.speed");
    if (w >= target) crossing = motor.time() - h * (w - target) / (w - previous);  // linear between the points
    previous = w;
  }
  // The speed's curvature within one 0.1 ms step moves the interpolated crossing by < 1 us.
  EXPECT_NEAR(crossing, expected, 1e-6);
}

TEST(PrimeMoverFmu, OutputDerivativesAreTheEquationOfMotion) {
  const InductionMotorParameters p;
  const InductionMotor curve(p);
  Instance motor("PrimeMover");
  motor.initialize({{"shaft.torque", 70.0}, {"initialSpeed", 180.0}});
  motor.advance(2e-3, 1e-4);
  const double w = motor.get("shaft.speed");
  const double dw = curve.acceleration(w, 70.0);
  EXPECT_GT(std::abs(dw), 100.0);  // still accelerating: not a trivial check
  EXPECT_NEAR(motor.outputDerivative("shaft.speed"), dw, 1e-6 * std::abs(dw));
  EXPECT_NEAR(motor.outputDerivative("shaft.angle"), w, 1e-6 * w);
  EXPECT_NEAR(motor.outputDerivative("motor.torque"), curve.torqueSlope(w) * dw, 1e-5 * std::abs(curve.torqueSlope(w) * dw));
  EXPECT_NEAR(motor.outputDerivative("slip"), -dw / p.synchronousSpeed, 1e-6 * std::abs(dw) / p.synchronousSpeed);
}

TEST(PrimeMoverFmu, RefusesBadParametersAndInputsByName) {
  {
    Instance motor("PrimeMover");
    motor.slave().setupExperiment(std::nullopt, 0.0, std::nullopt);
    motor.slave().enterInitializationMode();
    motor.set("breakdownTorqueRatio", 1.0);  // inside the table's range, refused by the model
    const std::string m = refusal(motor, [&] { motor.slave().exitInitializationMode(); });
    EXPECT_NE(m.find("variable 'breakdownTorqueRatio' = 1: must exceed 1"), std::string::npos) << m;
  }
  {
    Instance motor("PrimeMover");
    motor.slave().setupExperiment(std::nullopt, 0.0, std::nullopt);
    motor.slave().enterInitializationMode();
    const std::string m = refusal(motor, [&] { motor.set("ratedSlip", 0.0); });
    EXPECT_NE(m.find("variable 'ratedSlip'"), std::string::npos) << m;
    EXPECT_NE(m.find("outside its range"), std::string::npos) << m;
  }
  {
    Instance motor("PrimeMover");
    motor.initialize();
    const std::string m = refusal(motor, [&] { motor.set("shaft.torque", std::numeric_limits<double>::quiet_NaN()); });
    EXPECT_NE(m.find("variable 'shaft.torque': value nan is not finite"), std::string::npos) << m;
  }
}

TEST(PrimeMoverFmu, ContinuesBitwiseAfterARestoredState) {
  Instance motor("PrimeMover");
  motor.initialize({{"shaft.torque", 40.0}, {"initialSpeed", 150.0}});
  motor.advance(5e-3, 1e-4);
  motor.setInputDerivative("shaft.torque", 2000.0);  // a ramp across the state
  const fmi2FMUstate state = motor.getState();
  const auto run = [&] {
    std::vector<double> seen;
    for (int i = 0; i < 30; ++i) {
      if (i == 10) motor.set("shaft.torque", 90.0);
      motor.slave().doStep(5e-3 + i * 1e-4, 1e-4);
      for (const char* name : {"shaft.speed", "shaft.angle", "motor.torque"}) seen.push_back(motor.get(name));
    }
    return seen;
  };
  const std::vector<double> first = run();
  motor.setState(state);
  const std::vector<double> second = run();
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(first[i], second[i]) << i;  // bitwise
}

}  // namespace
}  // namespace circuittest
