#include "pump/external_gear_pump.hpp"

#include <array>
#include <numbers>

namespace gp::pump {
namespace {

// The pump's states: every control volume's pressure, then (thermal model) its temperature.
simulation::StateLayout stateLayoutOf(const FluidNetwork& network, const SolverParameters& solver) {
  const NetworkLayout& L = network.layout();
  using simulation::ErrorReference;
  using simulation::StateKind;
  simulation::StateLayout layout;
  layout.add("p", StateKind::pressure, static_cast<std::size_t>(L.volumeCount()), solver.absoluteTolerancePressure);
  // The port chambers matter through the small pressure drop across the port connection
  // (a few kPa): judged relative to their own 100 bar, their error would swamp the port
  // flows and the revolution mass balance (measured: 0.5 % outliers at rtol 1e-3). So their
  // relative tolerance applies to the drop to the line.
  layout.setReference(static_cast<std::size_t>(L.inletChamber()), ErrorReference::inletPressure);
  layout.setReference(static_cast<std::size_t>(L.outletChamber()), ErrorReference::outletPressure);
  if (L.thermal) {
    // Temperatures matter through their rise above the entering fluid (a few kelvin), not
    // through their absolute value.
    layout.add("T", StateKind::temperature, static_cast<std::size_t>(L.volumeCount()),
               solver.absoluteToleranceTemperature, ErrorReference::inletTemperature);
    // The temperatures move the pressures through alpha_p dT/dt (Eq. 1) only weakly within
    // a Newton iteration: leaving d(dp/dt)/dT out makes the Newton matrix block lower
    // triangular, factorised as two blocks of half the size (measured: the same steps and
    // right-hand sides, 15 % less time).
    layout.weaklyCoupledSplit = static_cast<std::size_t>(L.volumeCount());
  }
  if (L.dynamicGears) {
    // The gears' q = (x1, y1, theta1, x2, y2, theta2) and their rates (dynamic_gears.hpp).
    // Absolute tolerances (SolverParameters): of the centres and of the mesh deflection in
    // the rotations, and the velocities of those amplitudes at the reference frequency.
    const double position = solver.absoluteTolerancePosition;
    const double velocity = position * 2.0 * std::numbers::pi * solver.absoluteToleranceFrequency;
    const micromotion::DynamicGears& d = *network.dynamicGears();
    const std::array<double, dynamics::kDofs> scale{1.0, 1.0, 1.0 / d.model().mesh.baseRadius[0],
                                                    1.0, 1.0, 1.0 / d.model().mesh.baseRadius[1]};
    const std::size_t q = layout.add("gear.q", StateKind::position, dynamics::kDofs, position);
    const std::size_t v = layout.add("gear.v", StateKind::velocity, dynamics::kDofs, velocity);
    for (std::size_t i = 0; i < dynamics::kDofs; ++i) {
      layout.setAbsoluteTolerance(q + i, position * scale[i]);
      layout.setAbsoluteTolerance(v + i, velocity * scale[i]);
    }
    // The fluid's rates do not see the gears' states in the Jacobian (their tip gaps move
    // the leakage by a few per cent): block lower triangular, factorised as two blocks.
    if (!L.thermal) layout.weaklyCoupledSplit = static_cast<std::size_t>(L.volumeCount());
  }
  return layout;
}

simulation::SimulationOptions simulationOptionsOf(const SolverParameters& s) {
  simulation::SimulationOptions o;
  o.relativeTolerance = s.relativeTolerance;
  o.maximumStep = s.maximumStep;
  o.jacobianInterval = s.jacobianInterval;
  o.setupInterval = s.setupInterval;
  o.maximumOrder = s.maximumOrder;
  return o;
}

}  // namespace

ExternalGearPump::ExternalGearPump(const ExternalGearPumpParameters& parameters,
                                   std::shared_ptr<const LiquidPropertyTable> liquid)
    : parameters_(parameters),
      geometry_(computePumpGeometry([&] {
        GearPairParameters g = parameters.gear;
        g.tipClearance = parameters.clearance.tip;
        return g;
      }())),
      kinematics_(geometry_), meshLoad_(geometry_, kinematics_), gearModes_(parameters_, geometry_) {
  network_ = std::make_unique<FluidNetwork>(parameters_, geometry_, kinematics_, std::move(liquid));
  stateLayout_ = stateLayoutOf(*network_, parameters_.solver);
  scratchRates_.resize(stateLayout_.size());
  simulation_ = std::make_unique<simulation::PumpSimulation>(*this, simulationOptionsOf(parameters_.solver));
}

std::vector<double> ExternalGearPump::initialState(const simulation::TrajectoryPoint& at) const {
  return network_->initialState(at.shaftAngle, at.inputs);
}

void ExternalGearPump::stateRates(const simulation::TrajectoryPoint& at, std::span<const double> y,
                                  std::span<double> ydot) {
  network_->evaluate(at.shaftAngle, at.inputs, y, ydot, scratchFlows_, nullptr, false, at.shaftAcceleration);
}

void ExternalGearPump::jacobian(const simulation::TrajectoryPoint& at, std::span<const double> y,
                                solvers::JacobianView jacobian) {
  network_->evaluate(at.shaftAngle, at.inputs, y, scratchRates_, scratchFlows_, &jacobian, false, at.shaftAcceleration);
}

void ExternalGearPump::quadratureRates(const simulation::TrajectoryPoint& at, std::span<const double> y,
                                       std::span<double> qdot) {
  using namespace simulation;
  const PumpInputs& u = at.inputs;
  NetworkFlows& f = scratchFlows_;
  network_->evaluate(at.shaftAngle, u, y, {}, f);  // outputs only
  qdot[qInletMass] = f.inletMassFlow;
  qdot[qOutletMass] = f.outletMassFlow;
  qdot[qInletVolume] = f.inletVolumeFlow;
  qdot[qOutletVolume] = f.outletVolumeFlow;
  qdot[qShaftWork] = f.shaftTorque * u.shaftSpeed;
  qdot[qHydraulicWork] = (f.outletPortPressure - f.inletPortPressure) * f.outletVolumeFlow;
  qdot[qTorqueTime] = f.shaftTorque;
  qdot[qTipLeakage] = f.tipLeakage;
  qdot[qLateralLeakage] = f.lateralLeakage;
  qdot[qDrainLeakage] = f.drainLeakage;
  qdot[qInletEnthalpy] = f.inletEnthalpyFlow;
  qdot[qOutletEnthalpy] = f.outletEnthalpyFlow;
  qdot[qHeatToAmbient] = f.heatToAmbient;
  qdot[qTipFrictionPower] = f.friction.tipPower;
  qdot[qLateralFrictionPower] = f.friction.lateralPower;
  qdot[qDrainInterfacePower] = f.friction.drainInterfacePower;
  qdot[qMeshFrictionPower] = f.friction.meshPower;
  qdot[qBearingPower] = f.friction.bearingPower;
  qdot[qOutletTemperatureMass] = f.outletOutflowTemperature * f.outletMassFlow;
  qdot[qBearingLoad1X] = f.gearMotion.bearingLoad[0].x;
  qdot[qBearingLoad1Y] = f.gearMotion.bearingLoad[0].y;
  qdot[qBearingLoad2X] = f.gearMotion.bearingLoad[1].x;
  qdot[qBearingLoad2Y] = f.gearMotion.bearingLoad[1].y;
}

NetworkFlows ExternalGearPump::flowsAt(std::span<const double> state, double shaftAngle,
                                       const PumpInputs& inputs) const {
  NetworkFlows f;
  network_->evaluate(shaftAngle, inputs, state, {}, f);  // outputs only
  return f;
}

std::vector<double> ExternalGearPump::stateRates(const PumpInputs& inputs, double shaftAcceleration) const {
  std::vector<double> rates(state().size());
  NetworkFlows f;
  network_->evaluate(shaftAngle(), inputs, state(), rates, f, nullptr, false, shaftAcceleration);
  return rates;
}

void ExternalGearPump::onRestart() const { network_->forgetCaches(); }

void ExternalGearPump::onShaftSpeedStep(double from, double to, std::span<double> y) const {
  const NetworkLayout& L = layout();
  if (!L.dynamicGears) return;
  // The gears keep their absolute speeds through a step of the motor's: their rates
  // relative to the rigid rotation change by -delta omega (drive) and -z1/z2 delta omega.
  const auto v = static_cast<std::size_t>(L.mechanicalOffset() + dynamics::kDofs);
  y[v + dynamics::kTheta1] -= to - from;
  y[v + dynamics::kTheta2] -= kinematics_.angleRatio(1) * (to - from);
}

const dynamics::ModalResult& ExternalGearPump::naturalModes() const {
  const RevolutionMeans& m = revolutionMeans();
  if (m.completedRevolutions == 0) {
    modes_ = {};
    modesValid_ = false;
    return modes_;
  }
  if (modesValid_ && m.bearingLoad == modesLoads_) return modes_;
  modesLoads_ = m.bearingLoad;
  modesValid_ = true;
  const int drain = layout().drainVolume();
  friction::BearingOperatingPoint oil;
  oil.oilPressure = pressure(drain);
  oil.oilTemperature = temperature(drain);
  oil.oil = fluid().at(oil.oilPressure, oil.oilTemperature);
  const std::array<geometry::Vec2, 2> loads{geometry::Vec2{m.bearingLoad[0][0], m.bearingLoad[0][1]},
                                            geometry::Vec2{m.bearingLoad[1][0], m.bearingLoad[1][1]}};
  modes_ = gearModes_.at(loads, oil, simulation_->stepInputs().shaftSpeed);
  return modes_;
}

}  // namespace gp::pump
