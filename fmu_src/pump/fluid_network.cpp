#include "pump/fluid_network.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "fluid/volume_balance.hpp"
#include "pump/connections/film_lateral_gaps.hpp"
#include "pump/connections/gap_connections.hpp"
#include "pump/connections/openings.hpp"
#include "pump/connections/ports.hpp"
#include "pump/gaps/lateral_face_geometry.hpp"
#include "pump/micromotion/gear_modes.hpp"

namespace gp::pump {
namespace {

fluid::VolumeIndexing volumeIndexing(const NetworkLayout& L) {
  fluid::VolumeIndexing ix;
  ix.count = static_cast<std::size_t>(L.volumeCount());
  ix.pressureOffset = static_cast<std::size_t>(L.pressureIndex(0));
  ix.temperatureOffset = static_cast<std::size_t>(L.temperatureIndex(0));
  ix.temperatures = L.thermal;
  return ix;
}

NetworkLayout layoutOf(const ExternalGearPumpParameters& parameters, const ToothSpaceKinematics& kinematics) {
  NetworkLayout L;
  L.teeth1 = kinematics.teeth(0);
  L.teeth2 = kinematics.teeth(1);
  L.thermal = parameters.thermal.enabled;
  L.dynamicGears = parameters.micromotion.gearMotion == static_cast<int>(GearMotion::dynamic);
  return L;
}

// The connection kinds of the external gear pump, in the order they are evaluated.
std::vector<std::unique_ptr<const connections::Connection>> connectionsOf(const ExternalGearPumpParameters& p,
                                                                          const PumpGeometry& geometry,
                                                                          const fluid::FluidModel& fluid) {
  using namespace connections;
  const DerivedGeometry& d = geometry.derived;
  const double b = geometry.parameters.faceWidth;
  std::array<TipGaps::Gear, 2> tips{};
  std::array<std::unique_ptr<const gaps::LateralGapModel>, 2> lateral;
  for (std::size_t g = 0; g < 2; ++g) {
    // tan(beta_a) = tan(beta) r_a / r: the helix is steeper at the tip than at the pitch circle.
    const double helixAtTip = std::atan(std::tan(geometry.parameters.helixAngle) * d.tipRadius[g] / d.pitchRadius[g]);
    tips[g] = {d.tipRadius[g], d.tipLandThickness[g], std::cos(helixAtTip)};
    lateral[g] = std::make_unique<gaps::ClosedFormLateralGap>(
        gaps::lateralFaceGeometry(geometry, static_cast<int>(g), p.casing.shaftRadius));
  }
  std::vector<std::unique_ptr<const Connection>> list;
  list.push_back(std::make_unique<ToothSpaceOpenings>(p.orifice));
  list.push_back(std::make_unique<TipGaps>(std::make_unique<gaps::CouettePoiseuilleTipGap>(), p.clearance.tip,
                                           p.micromotion.minimumTipGap, b, tips));
  if (p.lateralFilm.model == static_cast<int>(FilmModel::reynolds))
    list.push_back(std::make_unique<FilmLateralGaps>(p, geometry));
  else
    list.push_back(std::make_unique<LateralGaps>(std::move(lateral), p.clearance.lateral));
  list.push_back(std::make_unique<MeshChambers>(p.orifice));
  list.push_back(std::make_unique<DrainChannel>(p.casing.drainChannelDiameter, p.casing.drainChannelLength));
  list.push_back(std::make_unique<Ports>(p.orifice, p.casing.inletPortDiameter, p.casing.outletPortDiameter, fluid));
  return list;
}
}  // namespace

FluidNetwork::FluidNetwork(const ExternalGearPumpParameters& parameters, const PumpGeometry& geometry,
                           const ToothSpaceKinematics& kinematics, std::shared_ptr<const fluid::LiquidPropertyTable> liquid)
    : parameters_(parameters), geometry_(geometry), kinematics_(kinematics),
      fluid_(parameters.fluid, std::move(liquid)), friction_(parameters, geometry, kinematics),
      micromotion_(parameters, geometry, kinematics, friction_.radialLoadModel(), friction_.bearingModel()),
      gearsMove_(parameters.micromotion.gearMotion == static_cast<int>(GearMotion::quasiStatic)),
      layout_(layoutOf(parameters, kinematics)), connections_(connectionsOf(parameters, geometry, fluid_)),
      accumulator_(volumeIndexing(layout_)) {
  for (const auto& connection : connections_)
    if (const auto* ports = dynamic_cast<const connections::Ports*>(connection.get())) ports_ = ports;
  friction_.setFluid(&fluid_);
  if (layout_.dynamicGears) {
    // The bodies' masses and inertias as the natural frequencies use them.
    const micromotion::GearModes bodies(parameters, geometry);
    dynamicGears_ = std::make_unique<const micromotion::DynamicGears>(parameters, geometry, kinematics, bodies.bodies());
    loadSlopes_.resize(static_cast<std::size_t>(layout_.teeth1 + layout_.teeth2));
  }
  const auto n = static_cast<std::size_t>(layout_.volumeCount());
  // Ambient conductance in proportion to each volume's share of the fluid (TSVs at their
  // volume in the casing).
  ambientShare_.assign(n, 0.0);
  double total = 0.0;
  for (int k = 0; k < layout_.volumeCount(); ++k) {
    const double v = layout_.isToothSpace(k) ? geometry.toothSpace[layout_.gearOf(k)].maximumVolume : volumeOf(k, 0.0);
    ambientShare_[static_cast<std::size_t>(k)] = v;
    total += v;
  }
  for (double& s : ambientShare_) s /= total;
  state_.resize(n);
  cachedState_.resize(static_cast<std::size_t>(layout_.stateSize()));
  samples_.resize(static_cast<std::size_t>(layout_.teeth1 + layout_.teeth2));
}

double FluidNetwork::volumeOf(int k, double shaftAngle) const {
  const NetworkLayout& L = layout_;
  if (k == L.inletChamber()) return parameters_.casing.inletVolume;
  if (k == L.outletChamber()) return parameters_.casing.outletVolume;
  if (k == L.drainVolume()) return parameters_.casing.drainVolume;
  const int g = L.gearOf(k);
  const int i = g == 0 ? k : k - L.teeth1;
  return kinematics_.sample(g, kinematics_.positionAngle(g, i, shaftAngle)).volume;
}

void FluidNetwork::updateSamples(double shaftAngle) const {
  if (samplesValid_ && shaftAngle == cachedAngle_) return;
  std::size_t idx = 0;
  for (int g = 0; g < 2; ++g)
    for (int i = 0; i < kinematics_.teeth(g); ++i)
      samples_[idx++] = kinematics_.sample(g, kinematics_.positionAngle(g, i, shaftAngle));
  cachedAngle_ = shaftAngle;
  samplesValid_ = true;
}

void FluidNetwork::updateStates(std::span<const double> y, double inletTemperature, bool full) const {
  // CVODES evaluates the Jacobian at the very state of the preceding right-hand side and
  // the quadratures at the last Newton iterate: reuse the states for the same numbers.
  const bool same = statesValid_ && (statesFull_ || !full) && (layout_.thermal || inletTemperature == cachedTemperature_) &&
                    std::equal(y.begin(), y.end(), cachedState_.begin());
  if (same) return;
  const NetworkLayout& L = layout_;
  for (int k = 0; k < L.volumeCount(); ++k) {
    const double p = y[static_cast<std::size_t>(L.pressureIndex(k))];
    const double t = L.thermal ? y[static_cast<std::size_t>(L.temperatureIndex(k))] : inletTemperature;
    // Outputs of the isothermal model need only the viscosity of the TSVs: every leakage
    // output is a mass flow divided by the density it was computed with.
    if (full || !L.isToothSpace(k) || L.thermal) {
      state_[static_cast<std::size_t>(k)] = fluid_.at(p, t);
    } else {
      fluid::FluidState s{};
      s.density = 1.0;
      s.bulkModulus = 1.0;
      s.dynamicViscosity = fluid_.viscosity(p, t);
      s.kinematicViscosity = s.dynamicViscosity;
      state_[static_cast<std::size_t>(k)] = s;
    }
  }
  std::copy(y.begin(), y.end(), cachedState_.begin());
  cachedTemperature_ = inletTemperature;
  statesValid_ = true;
  statesFull_ = full || L.thermal;
}

void FluidNetwork::updateLineStates(const PumpInputs& in) const {
  // The line states depend on the port pressures and temperatures only: constant over a
  // communication step at held inputs (at the end of a transmission line the pressure moves
  // with the port flow, and the cache misses); fluid entering the pump has the entering
  // temperature of its port (inlet.T, outlet.T).
  const std::array<double, 4> key{in.inletPressure, in.outletPressure, in.inletTemperature, in.outletTemperature};
  if (linesValid_ && key == cachedLineInputs_) return;
  lineStates_ = {fluid_.at(in.inletPressure, in.inletTemperature), fluid_.at(in.outletPressure, in.outletTemperature)};
  cachedLineInputs_ = key;
  linesValid_ = true;
}

PumpInputs FluidNetwork::portInputs(const PumpInputs& in, std::span<const double> y) const {
  if (!in.transmissionLines()) return in;
  updateStates(y, in.inletTemperature, false);
  PumpInputs u = in;
  const NetworkLayout& L = layout_;
  const auto chamber = [&](int k) -> std::pair<double, const fluid::FluidState&> {
    return {y[static_cast<std::size_t>(L.pressureIndex(k))], state_[static_cast<std::size_t>(k)]};
  };
  if (in.inletImpedance != 0.0) {
    const auto [p, s] = chamber(L.inletChamber());
    u.inletPressure = ports_->linePressure(true, p, s, in.inletPressure, in.inletImpedance, in.inletTemperature);
  }
  if (in.outletImpedance != 0.0) {
    const auto [p, s] = chamber(L.outletChamber());
    u.outletPressure = ports_->linePressure(false, p, s, in.outletPressure, in.outletImpedance, in.outletTemperature);
  }
  return u;
}

void FluidNetwork::evaluate(double shaftAngle, const PumpInputs& lineInputs, std::span<const double> y,
                            std::span<double> rates, NetworkFlows& out, solvers::JacobianView* jac,
                            bool withOutputs, double shaftAcceleration) const {
  const NetworkLayout& L = layout_;
  const bool balances = !rates.empty();
  const bool dynamic = dynamicGears_ != nullptr;
  out = NetworkFlows{};
  updateSamples(shaftAngle);
  updateStates(y, lineInputs.inletTemperature, balances);
  // From here on every part sees the port pressures (the line pressures of TLM ports; the
  // inputs themselves, not a copy, for ports at imposed pressures).
  PumpInputs resolved;
  const PumpInputs& in = lineInputs.transmissionLines() ? (resolved = portInputs(lineInputs, y)) : lineInputs;
  out.inletPortPressure = in.inletPressure;
  out.outletPortPressure = in.outletPressure;
  updateLineStates(in);
  const auto vn = static_cast<std::size_t>(L.volumeCount());
  solvers::JacobianView* jacobian = balances ? jac : nullptr;
  const std::span<const double> mechanical =
      dynamic ? y.subspan(static_cast<std::size_t>(L.mechanicalOffset()), micromotion::kMechanicalStates)
              : std::span<const double>{};
  connections::NetworkContext c{shaftAngle,
                                      in,
                                      L,
                                      kinematics_,
                                      samples_,
                                      state_,
                                      y.first(vn),
                                      L.thermal ? y.subspan(vn, vn) : std::span<const double>{},
                                      lineStates_,
                                      balances,
                                      withOutputs,
                                      // The friction heat enters the temperature rates
                                      // and, with dynamic gears, the friction moments
                                      // their motion: not the Jacobian. A Jacobian
                                      // evaluation, whose rates nobody reads, skips it
                                      // and the mesh and bearing losses.
                                      withOutputs || (balances && (L.thermal || dynamic) && jacobian == nullptr),
                                      jacobian != nullptr};
  std::array<double, 2> pressureMoment{};
  const bool momentsWanted = c.withOutputs || c.heatWanted;
  if (momentsWanted || gearsMove_ || dynamic) pressureTorque(c, out, pressureMoment);
  if (dynamic) {
    // The gear centres are states: the tip gaps see where they are.
    positions_.displacement = dynamicGears_->displacement(mechanical);
    c.gearPositions = &positions_;
  } else if (gearsMove_ || c.withOutputs) {
    // Where the gears sit under this instant's loads (gear_micromotion.hpp), before the tip
    // gaps that depend on it; with fixed gears only the loads, for the outputs.
    friction::BearingOperatingPoint oil;
    const std::size_t drain = c.volume(L.drainVolume());
    oil.oil = state_[drain];
    oil.oilPressure = c.pressures[drain];
    oil.oilTemperature = L.thermal ? c.temperatures[drain] : in.inletTemperature;
    positions_ = micromotion_.solve(shaftAngle, in, y.first(static_cast<std::size_t>(L.teeth1 + L.teeth2)),
                                    pressureMoment[1], oil, gearsMove_);
    if (gearsMove_) c.gearPositions = &positions_;
    out.gearMotion.displacement = positions_.displacement;
    out.gearMotion.bearingLoad = positions_.bearingLoad;
    for (std::size_t g = 0; g < 2; ++g)
      out.gearMotion.eccentricityRatio[g] = micromotion_.eccentricityRatio(positions_.displacement[g]);
  }
  accumulator_.begin(state_, jacobian);
  connections::ConnectionResults results{out};
  for (const auto& connection : connections_) connection->apply(c, accumulator_, results);

  // With dynamic gears, what their state alone decides (mesh force, bearing reactions),
  // which the friction below needs too.
  micromotion::DriveAndOil drive;
  std::optional<micromotion::GearContactForces> contact;
  if (dynamic) {
    drive.shaftSpeed = in.shaftSpeed;
    drive.shaftAcceleration = shaftAcceleration;
    drive.bearingViscosity = state_[c.volume(L.drainVolume())].dynamicViscosity;
    if (jacobian == nullptr) contact = dynamicGears_->contactForces(shaftAngle, mechanical, drive);
  }
  // Moments on each gear in its pumping sense besides the pressures' and the mesh normal
  // force: viscous shear (resisting), then mesh and bearing friction.
  std::array<double, 2> otherMoment{-results.viscousMoment[0], -results.viscousMoment[1]};
  if (c.heatWanted) {
    // Mesh friction needs the contact force, which balances the moment on the driven gear
    // (Eq. 19): the mesh supplies what its pressure and viscous moments ask for; with
    // dynamic gears it is the body dynamics' own, and so are the bearing loads. Their heat
    // goes to the mesh TSVs and the drain volume (the bearings sit in the drain flow,
    // paper 002 Fig. 2b).
    const double drivenMoment = -pressureMoment[1] + results.viscousMoment[1];
    GivenGearLoads given;
    if (contact) {
      given.meshForce = contact->mesh.directForce;
      for (std::size_t g = 0; g < 2; ++g) given.bearingLoad[g] = -1.0 * contact->bearingForce[g];
    }
    const MeshAndBearingLosses mb = friction_.meshAndBearings(shaftAngle, in, y, drivenMoment, state_, out.friction,
                                                              contact ? &given : nullptr);
    for (int j = 0; j < mb.heatCount; ++j) {
      const VolumeHeat& h = mb.heat[static_cast<std::size_t>(j)];
      accumulator_.addHeat(static_cast<std::size_t>(h.volume), h.power);
      out.heatToFluid += h.power;
    }
    for (std::size_t g = 0; g < 2; ++g) otherMoment[g] += mb.gearMoment[g];
    if (contact && balances) {
      // For the next Jacobian: the mesh friction moments per unit mesh force.
      const double f = contact->mesh.directForce;
      for (std::size_t g = 0; g < 2; ++g) meshFrictionPerForce_[g] = f > 0.0 ? mb.meshFrictionMoment[g] / f : 0.0;
    }
  }
  out.shaftTorque = out.pressureTorque + out.friction.totalTorque();
  if (balances) volumeBalances(c, rates, out, jacobian);
  if (dynamic && jacobian != nullptr) dynamicGearJacobian(c, drive, mechanical, *jacobian);
  if (contact && (balances || c.withOutputs))
    dynamicGearRates(*contact, fluidLoads(c, pressureMoment, otherMoment), drive, mechanical, rates, out);
}

micromotion::FluidLoads FluidNetwork::fluidLoads(const connections::NetworkContext& c,
                                                 const std::array<double, 2>& pressureMoment,
                                                 const std::array<double, 2>& otherMoment) const {
  const NetworkLayout& L = layout_;
  micromotion::FluidLoads loads;
  const friction::GearRadialLoads pressure = friction_.radialLoadModel().radialLoads(
      c.pressures.first(static_cast<std::size_t>(L.teeth1 + L.teeth2)), c.inputs.inletPressure, c.shaftAngle, 0.0);
  for (std::size_t g = 0; g < 2; ++g) {
    loads.pressureForce[g] = pressure.gear[g].pressureForce;
    loads.moment[g] = pressureMoment[g] + otherMoment[g];
  }
  return loads;
}

void FluidNetwork::dynamicGearRates(const micromotion::GearContactForces& contact,
                                    const micromotion::FluidLoads& loads, const micromotion::DriveAndOil& drive,
                                    std::span<const double> mechanical, std::span<double> rates,
                                    NetworkFlows& out) const {
  const micromotion::DynamicGearResponse r = dynamicGears_->respond(contact, mechanical, loads, drive);
  if (!rates.empty()) {
    const auto o = static_cast<std::size_t>(layout_.mechanicalOffset());
    for (std::size_t i = 0; i < dynamics::kDofs; ++i) {
      rates[o + i] = mechanical[dynamics::kDofs + i];  // q' = v
      rates[o + dynamics::kDofs + i] = r.body.acceleration[i];
    }
  }
  // What the drive feels is the shaft's torsion, not the rigid sum of the moments (their
  // revolution means agree at a periodic steady state).
  out.shaftTorque = r.body.shaftTorque;
  GearMotionFlows& m = out.gearMotion;
  m.displacement = r.displacement;
  for (std::size_t g = 0; g < 2; ++g) {
    m.bearingLoad[g] = -1.0 * contact.bearingForce[g];
    m.eccentricityRatio[g] = micromotion_.eccentricityRatio(r.displacement[g]);
  }
  m.dynamicMesh = true;
  m.meshForce = contact.mesh.directForce;
  m.coastMeshForce = contact.mesh.inverseForce;
  m.transmissionError = r.body.transmissionError;
  m.meshStiffness = contact.directStiffness;
}

void FluidNetwork::dynamicGearJacobian(const connections::NetworkContext& c, const micromotion::DriveAndOil& drive,
                                       std::span<const double> mechanical, solvers::JacobianView& jacobian) const {
  const NetworkLayout& L = layout_;
  // d(pressure force)/dp: the force areas; d(pressure moment)/dp: the moment arms of
  // pressureTorque.
  const std::span<const ToothSpaceForces> areas = friction_.radialLoadModel().forceAreas(c.shaftAngle);
  for (int k = 0; k < L.teeth1 + L.teeth2; ++k) {
    const auto ik = static_cast<std::size_t>(k);
    const auto g = static_cast<std::size_t>(L.gearOf(k));
    micromotion::ToothSpaceLoadSlope& slope = loadSlopes_[ik];
    slope.force[g] = {areas[ik].onOwnGear[0], areas[ik].onOwnGear[1]};
    slope.force[1 - g] = {areas[ik].onOtherGear[0], areas[ik].onOtherGear[1]};
    slope.moment[g] = samples_[ik].momentOnOwnGear;
    slope.moment[1 - g] = samples_[ik].momentOnOtherGear;
  }
  dynamicGears_->jacobian(c.shaftAngle, mechanical, drive, loadSlopes_, static_cast<std::size_t>(L.mechanicalOffset()),
                          jacobian, meshFrictionPerForce_);
}

void FluidNetwork::pressureTorque(const connections::NetworkContext& c, NetworkFlows& out,
                                  std::array<double, 2>& moment) const {
  // Torque at the drive shaft: the drive gear's own pressure moment plus the driven gear's,
  // which reaches the drive through the mesh scaled by omega2/omega1 = z1/z2. The moments
  // act on the solid flanks only; the pressure drop along a tooth tip land is carried by the
  // gap wall shear h dp / (2 L) (Eq. 10). (Without a tip gap the moments equal the
  // virtual-work torque -sum p dV/dtheta exactly: tests/fluid.)
  const NetworkLayout& L = layout_;
  double virtualWork = 0.0;
  for (int k = 0; k < L.teeth1 + L.teeth2; ++k) {
    const int g = L.gearOf(k);
    const ToothSpaceSample& s = c.samples[c.volume(k)];
    const double p = c.pressures[c.volume(k)];
    moment[static_cast<std::size_t>(g)] += p * s.momentOnOwnGear;
    moment[static_cast<std::size_t>(1 - g)] += p * s.momentOnOtherGear;
    virtualWork -= p * s.dVolume_dPsi * kinematics_.angleRatio(g);
  }
  out.pressureTorque = -(moment[0] + kinematics_.angleRatio(1) * moment[1]);
  out.virtualWorkPressureTorque = virtualWork;
}

void FluidNetwork::volumeBalances(const connections::NetworkContext& c, std::span<double> rates, NetworkFlows& out,
                                  solvers::JacobianView* jac) const {
  const NetworkLayout& L = layout_;
  const fluid::FlowAccumulator& acc = accumulator_;
  const auto vn = static_cast<std::size_t>(L.volumeCount());
  const auto ns = static_cast<std::size_t>(L.stateSize());
  const double conductance = parameters_.thermal.ambientConductance;
  for (int k = 0; k < L.volumeCount(); ++k) {
    const auto ik = static_cast<std::size_t>(k);
    const fluid::FluidState& s = state_[ik];
    double volume = 0.0, volumeRate = 0.0;
    if (L.isToothSpace(k)) {
      const ToothSpaceSample& t = samples_[ik];
      volume = t.volume;
      volumeRate = t.dVolume_dPsi * c.inputs.shaftSpeed * kinematics_.angleRatio(L.gearOf(k));
    } else {
      volume = volumeOf(k, c.shaftAngle);
    }
    // Eq. (1) without its temperature term.
    const double netMass = acc.netMassInflow(ik);
    const double a = fluid::pressureRate(s, volume, volumeRate, netMass);
    const double pk = c.pressures[ik];
    const double tk = L.thermal ? c.temperatures[ik] : c.inputs.inletTemperature;
    if (jac) {
      // Row k so far holds d(net inflow)/dp; scale by K/(rho V) and add the pressure
      // dependence of K/rho in the balance and the volume change.
      const double scale = s.bulkModulus / (s.density * volume);
      for (std::size_t j = 0; j < vn; ++j) (*jac)(ik, j) *= scale;
      const double dp = 1e-6 * std::abs(pk) + 1.0;
      const fluid::FluidState shifted = fluid_.at(pk + dp, tk);
      const double dScale = (shifted.bulkModulus / shifted.density - s.bulkModulus / s.density) / (dp * volume);
      (*jac)(ik, ik) += dScale * (netMass - s.density * volumeRate) - volumeRate / volume;
    }
    if (!L.thermal) {
      rates[ik] = a;
      continue;
    }
    double q = acc.heat(ik);
    if (conductance > 0.0) {
      const double g = conductance * ambientShare_[ik];
      const double toAmbient = g * (tk - parameters_.thermal.ambientTemperature);
      q -= toAmbient;
      out.heatToAmbient += toAmbient;
      if (jac) (*jac)(vn + ik, vn + ik) -= g;
    }
    const double capacity = s.density * s.specificHeat * volume;
    const double bRate = (q + acc.enthalpyGain(ik)) / capacity;
    const fluid::ThermalCoupling tc = fluid::thermalCoupling(s);
    const double dpdt = tc.coupling * (a + tc.pressureFromHeat * bRate);
    rates[ik] = dpdt;
    rates[vn + ik] = bRate + tc.temperatureFromPressure * dpdt;
    if (jac) {
      // Raw rows: A (row k, done above) and B (row vn + k, still per unit capacity to scale).
      // Combine as the rates: P = c (A + K alpha B), T = B + e P.
      for (std::size_t j = 0; j < ns; ++j) {
        const double rowB = (*jac)(vn + ik, j) / capacity;
        const double rowP = tc.coupling * ((*jac)(ik, j) + tc.pressureFromHeat * rowB);
        (*jac)(ik, j) = rowP;
        (*jac)(vn + ik, j) = rowB + tc.temperatureFromPressure * rowP;
      }
    }
  }
}

double FluidNetwork::startPressure(double psi, const PumpInputs& in) const {
  // The side the TSV at psi is open to, ramping linearly across the sealed arc.
  const double start = geometry_.parameters.casingSealStart, end = geometry_.parameters.casingSealEnd;
  double fraction = 0.0;  // 0 = inlet side, 1 = outlet side
  if (psi >= end) fraction = 1.0;
  else if (psi > start) fraction = (psi - start) / (end - start);
  return in.inletPressure + fraction * (in.outletPressure - in.inletPressure);
}

void FluidNetwork::forgetCaches() const {
  for (const auto& connection : connections_) connection->forget();
}

std::vector<double> FluidNetwork::initialState(double shaftAngle, const PumpInputs& in) const {
  const NetworkLayout& L = layout_;
  std::vector<double> y(static_cast<std::size_t>(L.stateSize()), in.inletTemperature);
  for (int k = 0; k < L.volumeCount(); ++k) y[static_cast<std::size_t>(k)] = in.inletPressure;
  for (int g = 0; g < 2; ++g)
    for (int i = 0; i < kinematics_.teeth(g); ++i)
      y[static_cast<std::size_t>(L.toothSpace(g, i))] = startPressure(kinematics_.positionAngle(g, i, shaftAngle), in);
  y[static_cast<std::size_t>(L.outletChamber())] = in.outletPressure;
  if (dynamicGears_ != nullptr) {
    const std::array<double, micromotion::kMechanicalStates> q = staticEquilibrium(shaftAngle, in);
    std::copy(q.begin(), q.end(), y.begin() + L.mechanicalOffset());
  }
  return y;
}

std::array<double, micromotion::kMechanicalStates> FluidNetwork::staticEquilibrium(double shaftAngle,
                                                                                  const PumpInputs& in) const {
  // Paper 001 starts its integration from the static equilibrium under the mean loads over
  // one gear pitch: here those of the start's pressure distribution (initialState's TSV
  // pressures at each angle) from their pressure forces and moments at kPitchSamples shaft
  // angles over one pitch of the drive gear. The viscous and friction moments (a few per
  // cent of the torque) are not in it: the motion takes them up after the start.
  constexpr int kPitchSamples = 32;
  const NetworkLayout& L = layout_;
  const auto nt = static_cast<std::size_t>(L.teeth1 + L.teeth2);
  micromotion::FluidLoads mean;
  micromotion::DriveAndOil drive;
  drive.shaftSpeed = in.shaftSpeed;
  drive.bearingViscosity = fluid_.at(in.inletPressure, in.inletTemperature).dynamicViscosity;
  const double pitch = 2.0 * std::numbers::pi / L.teeth1;
  std::vector<double> pressures(nt);
  for (int j = 0; j < kPitchSamples; ++j) {
    const double angle = shaftAngle + pitch * (j + 0.5) / kPitchSamples;
    for (int g = 0; g < 2; ++g)
      for (int i = 0; i < kinematics_.teeth(g); ++i)
        pressures[static_cast<std::size_t>(L.toothSpace(g, i))] = startPressure(kinematics_.positionAngle(g, i, angle), in);
    const friction::GearRadialLoads loads =
        friction_.radialLoadModel().radialLoads(pressures, in.inletPressure, angle, 0.0);
    for (int k = 0; k < L.teeth1 + L.teeth2; ++k) {
      const int g = L.gearOf(k);
      const int i = g == 0 ? k : k - L.teeth1;
      const ToothSpaceSample sample = kinematics_.sample(g, kinematics_.positionAngle(g, i, angle));
      const double p = pressures[static_cast<std::size_t>(k)];
      mean.moment[static_cast<std::size_t>(g)] += p * sample.momentOnOwnGear / kPitchSamples;
      mean.moment[static_cast<std::size_t>(1 - g)] += p * sample.momentOnOtherGear / kPitchSamples;
    }
    for (std::size_t g = 0; g < 2; ++g)
      mean.pressureForce[g] = mean.pressureForce[g] + (1.0 / kPitchSamples) * loads.gear[g].pressureForce;
  }
  return dynamicGears_->staticEquilibrium(shaftAngle, mean, drive);
}

}  // namespace gp::pump
