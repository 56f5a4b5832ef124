// What a pump kind gives the simulation core (PumpSimulation): its state layout, a start,
// the state rates with their Jacobian, and the rates of the quadratures behind the
// revolution means. Everything else (CVODES, error weights, input ramps, revolution stops,
// snapshots and rollback) is the core's. The external gear pump (pump/) is the first; the
// continuous-contact helical gear pump is the next.
#pragma once

#include <span>
#include <vector>

#include "simulation/pump_inputs.hpp"
#include "simulation/state_layout.hpp"
#include "solvers/stiff_integrator.hpp"

namespace gp::simulation {

// One point of the trajectory: time, drive shaft angle and the inputs there.
struct TrajectoryPoint {
  double time = 0;
  double shaftAngle = 0;  // rad
  const PumpInputs& inputs;
  double shaftAcceleration = 0;  // rad/s2, of the drive's prescribed motion (the speed's ramp)
};

class PumpModel {
 public:
  virtual ~PumpModel() = default;
  virtual const StateLayout& stateLayout() const = 0;
  // m3 per revolution of the drive shaft, the volumetric efficiency's reference.
  virtual double displacement() const = 0;
  virtual std::vector<double> initialState(const TrajectoryPoint& at) const = 0;
  // dy/dt at (at, y): the Newton iterations' right-hand side.
  virtual void stateRates(const TrajectoryPoint& at, std::span<const double> y, std::span<double> ydot) = 0;
  // d(ydot)/dy at (at, y), into a zeroed column-major matrix; an approximation is enough.
  virtual void jacobian(const TrajectoryPoint& at, std::span<const double> y, solvers::JacobianView jacobian) = 0;
  // The rates of the quadratures (simulation/revolution_means.hpp: Quadrature) at (at, y),
  // once per step.
  virtual void quadratureRates(const TrajectoryPoint& at, std::span<const double> y, std::span<double> qdot) = 0;
  // A held shaft speed that changes between communication steps jumps from `from` to `to`
  // (rad/s): states measured relative to the rigid rotation (a body's vibratory angle and
  // its rate) change with it, as the bodies' inertia holds their absolute speed. Default:
  // nothing to change.
  virtual void onShaftSpeedStep(double from, double to, std::span<double> y) const {
    (void)from;
    (void)to;
    (void)y;
  }
  // The integration restarts from a snapshot or a restored state (PumpSimulation::snapshot,
  // restore): what the model keeps from earlier evaluations to speed up later ones (warm
  // starts, reused film solves) is forgotten, so that a run continued from a snapshot and
  // one restored from it compute the same numbers. Default: nothing kept.
  virtual void onRestart() const {}
  // The inputs as the ports see them at state y (the error weights' references): ports at
  // the end of a transmission line have their pressure from the wave variable and the
  // port flow. Default: the inputs themselves.
  virtual PumpInputs portInputs(const TrajectoryPoint& at, std::span<const double> y) const {
    (void)y;
    return at.inputs;
  }
};

}  // namespace gp::simulation
