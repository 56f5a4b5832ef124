// Fluid network stage of the right-hand side (paper 002 Sec. 2.1-2.2): the tooth-space
// volumes (TSVs) of both gears, the inlet and outlet port chambers and the drain volume as
// control volumes, joined by the connection kinds of pump/connections (openings, relief
// grooves, tip and lateral gaps with the drain path, mesh chambers, the drain channel,
// ports). Every connection carries mass and the enthalpy of its upstream volume (Eq. 6);
// friction at the tips, lateral faces and drain interface (Eq. 9-17), at the mesh (Eq.
// 18-21) and in the bearings is shaft power turned into heat where it arises. Gives dp/dt
// (Eq. 1) and, in the thermal model, dT/dt (Eq. 2) of every volume, the port flows, the
// shaft torque and its breakdown.
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "fluid/flow_accumulator.hpp"
#include "fluid/fluid_properties.hpp"
#include "pump/connections/connection.hpp"
#include "pump/connections/ports.hpp"
#include "pump/friction/friction_losses.hpp"
#include "pump/geometry/tooth_space_kinematics.hpp"
#include "pump/micromotion/dynamic_gears.hpp"
#include "pump/micromotion/gear_micromotion.hpp"
#include "pump/network_flows.hpp"
#include "pump/network_layout.hpp"
#include "pump/pump_parameters.hpp"
#include "solvers/stiff_integrator.hpp"

namespace gp::pump {

class FluidNetwork {
 public:
  FluidNetwork(const ExternalGearPumpParameters& parameters, const PumpGeometry& geometry,
               const ToothSpaceKinematics& kinematics,
               std::shared_ptr<const fluid::LiquidPropertyTable> liquid = nullptr);
  // Holds references to its siblings and to its own fluid model: neither copied nor moved.
  FluidNetwork(const FluidNetwork&) = delete;
  FluidNetwork& operator=(const FluidNetwork&) = delete;

  const NetworkLayout& layout() const { return layout_; }
  const fluid::FluidModel& fluid() const { return fluid_; }
  // State rates and flows at shaft angle theta (rad). state holds the pressures of every
  // volume and, in the thermal model, their temperatures (NetworkLayout). With a jacobian,
  // also an approximate d(rates)/d(state): the conductance of every connection, the
  // pressure dependence of K/rho, the enthalpy transport and the coupling of Eq. 1 and 2
  // (column-major, zeroed by the caller); density and viscosity changes of the flows are
  // left out, as Newton needs an approximate Jacobian only. A call with a jacobian is for
  // the Jacobian: its thermal rates leave out the friction heat (not in the Jacobian).
  // Either part may be skipped, as the integrator asks for them separately: empty rates
  // skips the balances (port flows, torque and leakages are still computed); withOutputs =
  // false skips the torque breakdown and leakage sums that only outputs need.
  // shaftAcceleration (rad/s2): the drive's, which the dynamic gears' rotations feel.
  void evaluate(double shaftAngle, const PumpInputs& inputs, std::span<const double> state,
                std::span<double> rates, NetworkFlows& flows, solvers::JacobianView* jacobian = nullptr,
                bool withOutputs = true, double shaftAcceleration = 0.0) const;
  // A plausible start: port chambers at the port pressures, TSVs at the pressure of the
  // side they are open to, ramping linearly across the sealed arc; every temperature at
  // the inlet temperature; dynamic gears in their static equilibrium under the mean loads
  // of that start over one gear pitch (paper 001).
  std::vector<double> initialState(double shaftAngle, const PumpInputs& inputs) const;
  // The inputs as the ports see them at this state: unchanged for ports at an imposed
  // pressure; at the end of a transmission line (an impedance > 0) the pressure fields
  // become the line pressures p = c + Z_c m (Ports::linePressure). evaluate() does this
  // itself; the error weights and the outputs ask for it.
  PumpInputs portInputs(const PumpInputs& inputs, std::span<const double> state) const;
  // PumpModel::onRestart: every connection forgets the solves it reuses, so a restored run
  // computes what the original computes.
  void forgetCaches() const;
  // Dynamic gears only: the mechanical states of the static equilibrium under the mean loads
  // of initialState's pressures over one gear pitch from shaftAngle.
  std::array<double, micromotion::kMechanicalStates> staticEquilibrium(double shaftAngle, const PumpInputs& inputs) const;
  const micromotion::DynamicGears* dynamicGears() const { return dynamicGears_.get(); }
  // Volume of each control volume at this shaft angle (TSVs from the tables), m3.
  double volumeOf(int volume, double shaftAngle) const;

 private:
  void updateSamples(double shaftAngle) const;
  double startPressure(double psi, const PumpInputs& inputs) const;  // initialState's TSV pressure
  void updateStates(std::span<const double> state, double inletTemperature, bool full) const;
  void updateLineStates(const PumpInputs& inputs) const;
  void pressureTorque(const connections::NetworkContext& c, NetworkFlows& out, std::array<double, 2>& moment) const;
  void volumeBalances(const connections::NetworkContext& c, std::span<double> rates, NetworkFlows& out,
                      solvers::JacobianView* jacobian) const;
  // The dynamic gears' loads from this evaluation's pressures and moments (N, N m).
  micromotion::FluidLoads fluidLoads(const connections::NetworkContext& c, const std::array<double, 2>& pressureMoment,
                                     const std::array<double, 2>& otherMoment) const;
  void dynamicGearRates(const micromotion::GearContactForces& contact,
                        const micromotion::FluidLoads& loads, const micromotion::DriveAndOil& drive,
                        std::span<const double> mechanical, std::span<double> rates, NetworkFlows& out) const;
  void dynamicGearJacobian(const connections::NetworkContext& c, const micromotion::DriveAndOil& drive,
                           std::span<const double> mechanical, solvers::JacobianView& jacobian) const;

  const ExternalGearPumpParameters& parameters_;
  const PumpGeometry& geometry_;
  const ToothSpaceKinematics& kinematics_;
  fluid::FluidModel fluid_;
  FrictionModel friction_;
  micromotion::QuasiStaticMicromotion micromotion_;
  bool gearsMove_;  // GearMotion::quasiStatic
  std::unique_ptr<const micromotion::DynamicGears> dynamicGears_;  // GearMotion::dynamic, else null
  NetworkLayout layout_;
  std::vector<std::unique_ptr<const connections::Connection>> connections_;
  const connections::Ports* ports_ = nullptr;  // the one of connections_, for the line pressures
  std::vector<double> ambientShare_;  // share of the ambient conductance per volume
  // Scratch per evaluation, sized once: no allocation in the right-hand side.
  mutable fluid::FlowAccumulator accumulator_;
  mutable std::vector<fluid::FluidState> state_;
  mutable micromotion::GearPositions positions_;
  mutable std::vector<ToothSpaceSample> samples_;
  mutable std::vector<micromotion::ToothSpaceLoadSlope> loadSlopes_;  // dynamic gears' Jacobian
  mutable std::array<double, 2> meshFrictionPerForce_{};                // m, of the last rates' evaluation
  mutable std::vector<double> cachedState_;  // the state state_ was computed for
  mutable double cachedAngle_ = 0;           // the shaft angle samples_ was computed for
  mutable double cachedTemperature_ = 0;     // inlet temperature (isothermal model)
  mutable bool samplesValid_ = false;
  mutable bool statesValid_ = false;
  mutable bool statesFull_ = false;
  mutable std::array<fluid::FluidState, 2> lineStates_{};  // inlet and outlet line, at the entering temperatures
  mutable std::array<double, 4> cachedLineInputs_{};
  mutable bool linesValid_ = false;
};

}  // namespace gp::pump
