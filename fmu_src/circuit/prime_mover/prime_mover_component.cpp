#include "circuit/prime_mover/prime_mover_component.hpp"

#include <memory>
#include <stdexcept>

#include "circuit/runtime/circuit_variables.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit {
namespace {

InductionMotorParameters readMotor(const ParameterReader& p) {
  InductionMotorParameters m;
  m.synchronousSpeed = p.real("synchronousSpeed");
  m.ratedTorque = p.real("ratedTorque");
  m.ratedSlip = p.real("ratedSlip");
  m.breakdownTorqueRatio = p.real("breakdownTorqueRatio");
  m.inertia = p.real("inertia");
  m.viscousFriction = p.real("viscousFriction");
  m.initialSpeed = p.real("initialSpeed");
  // The table's ranges admit k = 1 (a closed bound); Kloss' rated point needs k > 1.
  if (!(m.breakdownTorqueRatio > 1.0))
    p.refuse("breakdownTorqueRatio", m.breakdownTorqueRatio,
             "must exceed 1: the breakdown torque lies above the rated torque (s_b = s_r (k + sqrt(k^2 - 1)))");
  return m;
}

// The curve's own checks, for whatever the reader let through.
InductionMotor buildMotor(const InductionMotorParameters& m) {
  try {
    return InductionMotor(m);
  } catch (const std::invalid_argument& e) {
    throw fmi2::ModelError(std::string("invalid motor parameters: ") + e.what());
  }
}

}  // namespace

PrimeMoverComponent::PrimeMoverComponent(const ParameterReader& parameters)
    : motor_(buildMotor(readMotor(parameters))) {}

void PrimeMoverComponent::initialState(Values, Out x0) const { x0[0] = motor_.parameters().initialSpeed; }

void PrimeMoverComponent::rates(double, Values x, Values u, Out xdot) const {
  xdot[0] = motor_.acceleration(x[0], u[0]);
}

void PrimeMoverComponent::quadratureRates(double, Values x, Values, Out qdot) const { qdot[0] = x[0]; }

void PrimeMoverComponent::outputs(double, Values x, Values q, Values, Out y) const {
  y[0] = x[0];
  y[1] = q[0];
  y[2] = motor_.torque(x[0]);
  y[3] = motor_.slip(x[0]);
}

void PrimeMoverComponent::calculatedParameters(Out values) const {
  values[0] = motor_.breakdownSlip();
  values[1] = motor_.breakdownTorque();
}

solvers::IntegratorOptions PrimeMoverComponent::integratorOptions() const {
  solvers::IntegratorOptions o;
  // 1e-9 rad/s of a speed near 190 rad/s: the speed to ~1e-11 of itself, well below what a
  // master or test resolves; the angle to 1e-10 of itself plus 1e-10 rad.
  o.relativeTolerance = 1e-9;
  o.absoluteTolerances = {1e-9};
  o.quadratureRelativeTolerance = 1e-10;
  o.quadratureAbsoluteTolerance = 1e-10;
  return o;
}

void PrimeMoverComponent::jacobian(double, Values x, Values, solvers::JacobianView J) const {
  const InductionMotorParameters& p = motor_.parameters();
  J(0, 0) = (motor_.torqueSlope(x[0]) - p.viscousFriction) / p.inertia;
}

ComponentType primeMoverType() {
  using models::calculatedParameter;
  using models::realInput;
  using models::realOutput;
  using models::realParameter;
  const InductionMotorParameters d;
  ComponentType type;
  md::ModelInfo& info = type.info;
  info = componentInfo("PrimeMover",
                       "Three-phase induction motor driving the pump shaft: Kloss' torque-speed curve from the rated "
                       "point and the breakdown torque ratio, rotor speed a state (J dw/dt = T_motor - T_load - b w). "
                       "Defaults: a 15 kW 4-pole 60 Hz motor, catalogue-typical values.");
  auto& vars = info.variables;
  vars.push_back(realInput("shaft.torque", 0.0, "N.m", "", {},
                           "Load torque on the motor shaft (the pump's shaft.torque), opposing the rotation"));
  vars.push_back(realParameter("synchronousSpeed", d.synchronousSpeed, "rad/s", "rpm", {1.0, 1e4},
                               "Synchronous speed w_s = 2 pi f / pole pairs (1800 rpm: 4 poles, 60 Hz)"));
  vars.push_back(realParameter("ratedTorque", d.ratedTorque, "N.m", "", {1e-3, 1e6},
                               "Rated torque T_r (at the rated slip)"));
  vars.push_back(realParameter("ratedSlip", d.ratedSlip, "1", "%", {1e-4, 0.5},
                               "Rated slip s_r = (w_s - w_rated) / w_s"));
  vars.push_back(realParameter("breakdownTorqueRatio", d.breakdownTorqueRatio, "1", "", {1.0, 10.0},
                               "Breakdown (pull-out) torque over rated torque k = T_b / T_r, > 1"));
  vars.push_back(realParameter("inertia", d.inertia, "kg.m2", "", {1e-6, 1e3},
                               "Moment of inertia J of the rotor and the coupling"));
  vars.push_back(realParameter("viscousFriction", d.viscousFriction, "N.m.s/rad", "", {0.0, 1e3},
                               "Viscous friction and windage coefficient b of the motor bearings and fan"));
  vars.push_back(realParameter("initialSpeed", d.initialSpeed, "rad/s", "rpm", {0.0, 1e4},
                               "Rotor speed at the start (default: synchronous, the no-load speed)"));
  vars.push_back(realOutput("shaft.speed", "rad/s", "rpm", {}, "Rotor (shaft) speed w, a state"));
  vars.push_back(realOutput("shaft.angle", "rad", "deg", {}, "Shaft angle, the integral of the speed from 0"));
  vars.push_back(realOutput("motor.torque", "N.m", "", {}, "Electromagnetic torque of the motor T_motor(w)"));
  vars.push_back(realOutput("slip", "1", "%", {}, "Slip s = (w_s - w) / w_s"));
  vars.push_back(calculatedParameter("breakdownSlip", "1", "%", "Breakdown slip s_b = s_r (k + sqrt(k^2 - 1))"));
  vars.push_back(calculatedParameter("breakdownTorque", "N.m", "", "Breakdown torque T_b = k T_r"));
  info.assignValueReferences();
  type.inputs = {"shaft.torque"};
  type.outputs = {"shaft.speed", "shaft.angle", "motor.torque", "slip"};
  type.calculatedParameters = {"breakdownSlip", "breakdownTorque"};
  type.build = [](const ParameterReader& p) { return std::make_unique<PrimeMoverComponent>(p); };
  return type;
}

}  // namespace gp::circuit
