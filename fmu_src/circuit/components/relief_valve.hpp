// ReliefValve: a direct-acting poppet relief valve with a conical seat. States: stroke x
// (m, 0 = seated, positive opening) and velocity v (m/s). With dp = p_in - p_out,
//   m_p dv/dt = dp A_s - (F_0 + k x) - c v - F_jet + F_seat - F_stop,   dx/dt = v,
//   A_s = pi d^2/4 (seat area), F_0 = p_crack A_s (preload: the valve cracks at p_crack),
//   A(x) = pi d x sin(alpha)  (flow area of the conical seat, Merritt sec. 3.8, the
//          frustum between seat edge and cone, small strokes),
//   F_jet = f 2 C_d A(x) max(dp, 0) cos(alpha)  (steady flow force of the jet, closing;
//          Merritt sec. 5.4, f = flowForceFactor, 0 leaves it out),
//   m = orifice law through A(x) + A_leak (two_port_flow.hpp).
// End stops: the seat (x < 0) and the full stroke (x > x_max) are stiff, damped springs
// k_stop delta + c_stop d(delta)/dt on the penetration delta, never pulling (no adhesion).
// The opening, the penetrations and their rates go through smoothRamp (smooth_ramp.hpp,
// width 0.1 um), so the right-hand side is C1 (the integrator sees no switch) while every
// law is exact once the poppet is 0.1 um off a stop.
// The laminar transition uses the hydraulic diameter of the gap at full stroke,
// 2 x_max sin(alpha), at every stroke: near cracking the gap is narrow, but the jet past a
// sharp seat is no developed gap flow, and the turbulent law gives the characteristic of
// Merritt's valve analysis (and pressureGain).
#pragma once

#include "circuit/components/two_port_flow.hpp"
#include "circuit/runtime/circuit_component.hpp"

namespace gp::circuit {

struct PoppetParameters {
  double seatDiameter, halfAngle, crackingPressure, springStiffness, mass, damping, maximumStroke;
  double flowForceFactor, leakageArea, stopStiffness, stopDamping;
};

class ReliefValveComponent final : public CircuitComponent {
 public:
  // The smoothing width of openings and stop penetrations, m.
  static constexpr double kSmoothing = 1e-7;

  explicit ReliefValveComponent(const ParameterReader& parameters);
  std::size_t stateCount() const override { return 2; }
  void initialState(Values u, Out x0) const override;
  void rates(double t, Values x, Values u, Out xdot) const override;
  void outputs(double t, Values x, Values q, Values u, Out y) const override;
  void calculatedParameters(Out values) const override;
  solvers::IntegratorOptions integratorOptions() const override;

  // The net force on the poppet (N, positive opening) at stroke x, velocity v and the inputs.
  double force(double x, double v, const TwoPortInputs& u) const;
  // The static equilibrium stroke (v = 0) for the inputs, stops included.
  double equilibriumStroke(const TwoPortInputs& u) const;
  TwoPortFlow flow(double x, const TwoPortInputs& u) const;
  double seatArea() const { return seatArea_; }
  const PoppetParameters& poppet() const { return poppet_; }
  const fluid::FluidModel& fluid() const { return fluid_; }

 private:
  fluid::FluidModel fluid_;
  PoppetParameters poppet_;
  double seatArea_;
  double preload_;
  double areaPerStroke_;  // pi d sin(alpha)
  OpeningGeometry opening_;
};

ComponentType reliefValveType();

}  // namespace gp::circuit
