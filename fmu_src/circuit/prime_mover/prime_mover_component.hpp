// PrimeMover: the induction motor (induction_motor.hpp) as a CircuitComponent, rotor speed
// a state, so the pump's torque feeds back on the speed without an algebraic loop:
//   x = [w],  J dw/dt = T_motor(w) - T_load - b w,  quadrature: the shaft angle, int w dt.
// Input shaft.torque (the load, e.g. the pump's shaft.torque); outputs shaft.speed,
// shaft.angle, motor.torque, slip: none depends directly on the input.
#pragma once

#include "circuit/prime_mover/induction_motor.hpp"
#include "circuit/runtime/circuit_component.hpp"

namespace gp::circuit {

class PrimeMoverComponent final : public CircuitComponent {
 public:
  explicit PrimeMoverComponent(const ParameterReader& parameters);

  std::size_t stateCount() const override { return 1; }
  std::size_t quadratureCount() const override { return 1; }
  void initialState(Values u, Out x0) const override;
  void rates(double t, Values x, Values u, Out xdot) const override;
  void quadratureRates(double t, Values x, Values u, Out qdot) const override;
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
  void calculatedParameters(Out values) const override;
  solvers::IntegratorOptions integratorOptions() const override;
  bool hasJacobian() const override { return true; }
  void jacobian(double t, Values x, Values u, solvers::JacobianView J) const override;

  const InductionMotor& motor() const { return motor_; }

 private:
  InductionMotor motor_;
};

ComponentType primeMoverType();

}  // namespace gp::circuit
