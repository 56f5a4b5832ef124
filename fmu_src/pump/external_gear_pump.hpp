// The external gear pump model, free of FMI (paper 002): geometry preprocessing once, then
// the lumped fluid network (FluidNetwork, with its connection kinds and gap models) as a
// PumpModel, integrated by the pump-independent simulation core (simulation/). One
// right-hand side runs kinematics (shaft angle -> tooth-space tables), the connections
// (openings, grooves, gaps, mesh chambers, ports), friction, the volume balances.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "pump/dynamics/mesh_load.hpp"
#include "pump/fluid_network.hpp"
#include "pump/micromotion/gear_modes.hpp"
#include "pump/geometry/tooth_space_kinematics.hpp"
#include "pump/geometry/tooth_space_tables.hpp"
#include "pump/pump_parameters.hpp"
#include "simulation/pump_model.hpp"
#include "simulation/pump_simulation.hpp"
#include "simulation/revolution_means.hpp"

namespace gp::pump {

using simulation::RevolutionMeans;
using simulation::RevolutionTracker;

class ExternalGearPump final : public simulation::PumpModel {
 public:
  // Builds the geometry tables; throws std::invalid_argument for impossible parameters.
  // liquid: the property table of the working fluid (null = the built-in correlation).
  explicit ExternalGearPump(const ExternalGearPumpParameters& parameters,
                            std::shared_ptr<const LiquidPropertyTable> liquid = nullptr);
  // Its parts hold references to each other: neither copied nor moved.
  ExternalGearPump(const ExternalGearPump&) = delete;
  ExternalGearPump& operator=(const ExternalGearPump&) = delete;

  // Initial state at time t0 with the shaft at angle 0.
  void start(double t0, const PumpInputs& inputs) { simulation_->start(t0, inputs); }
  // Integrate to tEnd with the inputs starting at `inputs` and changing linearly at `rates`
  // (zero: held constant); the shaft angle is the integral of the ramped speed. On failure
  // the state before the call is restored and solvers::IntegrationFailure is rethrown.
  void advance(double tEnd, const PumpInputs& inputs, const PumpInputRates& rates = {}) {
    simulation_->advance(tEnd, inputs, rates);
  }

  // Instantaneous flows and torque at the current state for these inputs.
  NetworkFlows flows(const PumpInputs& inputs) const { return flowsAt(state(), shaftAngle(), inputs); }
  // The same at any state and shaft angle (e.g. one extrapolated along the state rates).
  NetworkFlows flowsAt(std::span<const double> state, double shaftAngle, const PumpInputs& inputs) const;
  // dy/dt of the state at the current point for these inputs (and this drive acceleration,
  // rad/s2, which the dynamic gears' rotations feel).
  std::vector<double> stateRates(const PumpInputs& inputs, double shaftAcceleration = 0.0) const;
  // Temperature of a volume in a given state (inlet.T in the isothermal model).
  double temperatureIn(std::span<const double> state, int volume, const PumpInputs& inputs) const {
    return layout().thermal ? state[static_cast<std::size_t>(layout().temperatureIndex(volume))]
                            : inputs.inletTemperature;
  }
  double trackedToothSpaceAngleAt(double shaftAngle) const { return kinematics_.positionAngle(0, 0, shaftAngle); }
  double trackedToothSpaceVolumeAt(double shaftAngle) const {
    return kinematics_.sample(0, trackedToothSpaceAngleAt(shaftAngle)).volume;
  }

  using Snapshot = simulation::PumpSimulation::Snapshot;
  Snapshot snapshot() { return simulation_->snapshot(); }
  // Throws std::invalid_argument (pump unchanged) when the sizes do not fit this pump or
  // a number is not finite.
  void restore(const Snapshot& snapshot) { simulation_->restore(snapshot); }
  const RevolutionMeans& revolutionMeans() const { return simulation_->revolutionMeans(); }
  const PumpGeometry& geometry() const { return geometry_; }
  const ExternalGearPumpParameters& parameters() const { return parameters_; }
  // The mesh load of these flows at this shaft angle: flank normal and axial force, static
  // transmission error (pump/dynamics/mesh_load.hpp); with dynamic gears those of the body
  // dynamics.
  dynamics::MeshLoad meshLoadAt(const NetworkFlows& flows, double shaftAngle) const {
    const GearMotionFlows& m = flows.gearMotion;
    if (m.dynamicMesh) return meshLoad_.dynamicAt(m.meshForce, m.transmissionError, m.meshStiffness);
    return meshLoad_.at(flows.friction.meshNormalForce, shaftAngle);
  }
  // The gears' natural frequencies and modes about their mean loads over the last complete
  // revolution (micromotion/gear_modes.hpp); all zero before the first revolution.
  const dynamics::ModalResult& naturalModes() const;
  const NetworkLayout& layout() const { return network_->layout(); }
  double time() const { return simulation_->time(); }
  double shaftAngle() const { return simulation_->shaftAngle(); }
  // Position angle and volume of TSV 0 of the drive gear (the tracked tooth space).
  double trackedToothSpaceAngle() const { return trackedToothSpaceAngleAt(shaftAngle()); }
  double trackedToothSpaceVolume() const { return trackedToothSpaceVolumeAt(shaftAngle()); }
  // The state: pressures of every volume, then (thermal model) their temperatures.
  std::span<const double> state() const { return simulation_->state(); }
  double pressure(int volume) const { return state()[static_cast<std::size_t>(layout().pressureIndex(volume))]; }
  // Temperature of a volume: its state in the thermal model, inlet.T in the isothermal one.
  double temperature(int volume) const { return temperatureIn(state(), volume, simulation_->stepInputs()); }
  const FluidModel& fluid() const { return network_->fluid(); }
  solvers::IntegratorStatistics statistics() const { return simulation_->statistics(); }
  const solvers::StiffIntegrator& integrator() const { return simulation_->integrator(); }

  // simulation::PumpModel
  const simulation::StateLayout& stateLayout() const override { return stateLayout_; }
  double displacement() const override { return geometry_.derived.displacement; }
  std::vector<double> initialState(const simulation::TrajectoryPoint& at) const override;
  void stateRates(const simulation::TrajectoryPoint& at, std::span<const double> y, std::span<double> ydot) override;
  void jacobian(const simulation::TrajectoryPoint& at, std::span<const double> y,
                solvers::JacobianView jacobian) override;
  void quadratureRates(const simulation::TrajectoryPoint& at, std::span<const double> y,
                       std::span<double> qdot) override;
  // Dynamic gears: their vibratory rotation rates are relative to the rigid rotation.
  void onShaftSpeedStep(double from, double to, std::span<double> y) const override;
  void onRestart() const override;
  PumpInputs portInputs(const simulation::TrajectoryPoint& at, std::span<const double> y) const override {
    return network_->portInputs(at.inputs, y);
  }

 private:
  ExternalGearPumpParameters parameters_;
  PumpGeometry geometry_;
  ToothSpaceKinematics kinematics_;
  dynamics::MeshLoadModel meshLoad_;
  micromotion::GearModes gearModes_;
  // The modes of the mean loads modesLoads_ (a restored FMU state may bring other means
  // under the same revolution count, so the loads themselves are the key).
  mutable dynamics::ModalResult modes_{};
  mutable std::array<std::array<double, 2>, 2> modesLoads_{};
  mutable bool modesValid_ = false;
  std::unique_ptr<FluidNetwork> network_;
  simulation::StateLayout stateLayout_;
  std::unique_ptr<simulation::PumpSimulation> simulation_;
  NetworkFlows scratchFlows_;
  std::vector<double> scratchRates_;
};

}  // namespace gp::pump
