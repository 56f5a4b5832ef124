#include "pump/fluid_network.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pump/fluid/control_volume.hpp"
#include "pump/fluid/flow_laws.hpp"

namespace gp::pump {
namespace {
constexpr double kPi = std::numbers::pi;
double circleArea(double diameter) { return 0.25 * kPi * diameter * diameter; }
}  // namespace

FluidNetwork::FluidNetwork(const ExternalGearPumpParameters& parameters, const PumpGeometry& geometry,
                           const ToothSpaceKinematics& kinematics)
    : parameters_(parameters), geometry_(geometry), kinematics_(kinematics), fluid_(parameters.fluid) {
  layout_.teeth1 = kinematics.teeth(0);
  layout_.teeth2 = kinematics.teeth(1);
  inletPortArea_ = circleArea(parameters.casing.inletPortDiameter);
  outletPortArea_ = circleArea(parameters.casing.outletPortDiameter);
  const DerivedGeometry& d = geometry.derived;
  for (int g = 0; g < 2; ++g) {
    const double rs = parameters.casing.shaftRadius;
    const double rf = d.rootRadius[g];
    const double ra = d.tipRadius[g];
    if (!(rs < rf)) throw std::invalid_argument("casing.shaftRadius must be smaller than the root radius");
    // Solid face: the full annulus from the shaft to the root circle, and the teeth, which
    // fill about half of the ring between root and tip (the tooth spaces carry a deep
    // fluid layer and no appreciable shear).
    lateralFaceInertia_[g] = 0.5 * kPi * (std::pow(rf, 4) - std::pow(rs, 4)) +
                             0.5 * 0.5 * kPi * (std::pow(ra, 4) - std::pow(rf, 4));
    const double h = parameters.clearance.lateral;
    const int z = g == 0 ? kinematics.teeth(0) : kinematics.teeth(1);
    drainFactor_[g] = 2.0 * radialGapMassFlow(1.0, 1.0, 2.0 * kPi / z, h, rs, rf, 1.0, 0.0);
  }
  state_.resize(static_cast<std::size_t>(layout_.size()));
  cachedPressures_.resize(static_cast<std::size_t>(layout_.size()));
  outputStates_.resize(static_cast<std::size_t>(layout_.size()));
  samples_.resize(static_cast<std::size_t>(layout_.teeth1 + layout_.teeth2));
}

double FluidNetwork::transitionPressure(double area, double rhoMean, double nuMean) const {
  const OrificeParameters& o = parameters_.orifice;
  return orificeTransitionPressure(area, o.dischargeCoefficient, rhoMean, nuMean, o.criticalReynolds);
}

void FluidNetwork::evaluate(double shaftAngle, const PumpInputs& in, std::span<const double> p,
                            std::span<double> dpdt, NetworkFlows& out, solvers::JacobianView* jac,
                            bool withOutputs) const {
  const bool rates = !dpdt.empty();
  const NetworkLayout& L = layout_;
  const DerivedGeometry& d = geometry_.derived;
  const double temperature = in.inletTemperature;  // isothermal model: one temperature
  const double b = geometry_.parameters.faceWidth;
  const double hTip = parameters_.clearance.tip;
  const double hLat = parameters_.clearance.lateral;

  // CVODES evaluates the Jacobian at the very state and time of the preceding right-hand
  // side, and the quadratures at the time of the last Newton iterate: the TSV samples depend
  // on the angle only and the fluid states on the pressures only, so each is reused when its
  // own inputs are the same (bitwise the same numbers).
  if (!(samplesValid_ && shaftAngle == cachedAngle_)) {
    std::vector<double>::size_type idx = 0;
    for (int g = 0; g < 2; ++g)
      for (int i = 0; i < kinematics_.teeth(g); ++i)
        samples_[idx++] = kinematics_.sample(g, kinematics_.positionAngle(g, i, shaftAngle));
    cachedAngle_ = shaftAngle;
    samplesValid_ = true;
  }
  const bool cachedStates = statesValid_ && temperature == cachedTemperature_ &&
                            std::equal(p.begin(), p.end(), cachedPressures_.begin());
  if (rates && !cachedStates) {
    for (int k = 0; k < L.size(); ++k) state_[k] = fluid_.at(p[k], temperature);
    std::copy(p.begin(), p.end(), cachedPressures_.begin());
    cachedTemperature_ = temperature;
    statesValid_ = true;
  }
  // Without the balances, the TSVs' densities are not needed: every leakage output is a mass
  // flow divided by the same density it was computed with, and the shear needs only the
  // viscosity. Those states carry the viscosity and a unit density that cancels; the port
  // chambers are evaluated in full.
  if (!rates && !cachedStates) {
    for (int k = 0; k < L.teeth1 + L.teeth2; ++k)
      outputStates_[k] = FluidState{1.0, 1.0, fluid_.viscosity(p[k], temperature), 1.0};
    for (int k : {L.inletChamber(), L.outletChamber()}) outputStates_[k] = fluid_.at(p[k], temperature);
  }
  const std::vector<FluidState>& state = (rates || cachedStates) ? state_ : outputStates_;

  // Net mass inflow of each control volume; the volume change term is added below.
  std::fill(dpdt.begin(), dpdt.end(), 0.0);
  if (!rates) jac = nullptr;
  out = NetworkFlows{};
  const double cd = parameters_.orifice.dischargeCoefficient;
  // A connection carrying m from a to c with conductance G = dm/d(pa - pc): net inflows
  // and, for the Jacobian, d(net inflow)/dp (scaled to d(dp/dt)/dp at the end).
  auto transfer = [&](int a, int c, double m, double conductance) {
    if (!rates) return;
    dpdt[a] -= m;
    dpdt[c] += m;
    if (jac) {
      (*jac)(a, a) -= conductance;
      (*jac)(a, c) += conductance;
      (*jac)(c, a) += conductance;
      (*jac)(c, c) -= conductance;
    }
  };
  auto connectOrifice = [&](int a, int c, double area) {
    if (!rates) return;  // only the balances need the openings' flows
    // Below a square micrometre an opening carries nothing measurable; skipping it keeps the
    // sealed tooth spaces (areas ~1e-20 from the interpolation) cheap.
    if (area <= 1e-12) return;
    const double rho = 0.5 * (state[a].density + state[c].density);
    const double nu = 0.5 * (state[a].kinematicViscosity + state[c].kinematicViscosity);
    const double pcr = transitionPressure(area, rho, nu);
    transfer(a, c, orificeMassFlow(cd, area, rho, p[a], p[c], pcr),
             jac ? orificeConductance(cd, area, rho, p[a], p[c], pcr) : 0.0);
  };

  double pressureMoment[2] = {0.0, 0.0};  // on each gear, in its own rotation sense
  double shearTorqueAtDrive[2] = {0.0, 0.0};  // tip, lateral
  double virtualWorkTorque = 0.0;
  for (int g = 0; g < 2; ++g) {
    const int z = kinematics_.teeth(g);
    const double ratio = kinematics_.angleRatio(g);
    const double omega = in.shaftSpeed * ratio;  // rad/s of this gear
    const double ra = d.tipRadius[g];
    const double rf = d.rootRadius[g];
    for (int i = 0; i < z; ++i) {
      const int k = L.toothSpace(g, i);
      const int ahead = L.toothSpace(g, (i + 1) % z);
      const ToothSpaceSample& s = samples_[static_cast<std::size_t>(k)];

      connectOrifice(k, L.inletChamber(), s.inletArea);
      connectOrifice(k, L.outletChamber(), s.outletArea);

      const double rho = 0.5 * (state[k].density + state[ahead].density);
      const double mu = 0.5 * (state[k].dynamicViscosity + state[ahead].dynamicViscosity);
      // Tooth tip leading this TSV, paper 002 Eq. (5): relative to the tooth the casing
      // moves backwards, so Couette and Poiseuille terms both carry fluid from the TSV ahead.
      const double sealWidth = b * s.leadingTipSealFraction;
      const double tipLand = d.tipLandThickness[g];
      const double tipSpeed = omega * ra;
      const double mTip = sealWidth <= 0.0 ? 0.0 : couettePoiseuilleMassFlow(rho, mu, sealWidth, hTip, tipLand, p[ahead], p[k], tipSpeed);
      const double gTip = hTip > 0 ? rho * sealWidth * hTip * hTip * hTip / (12.0 * mu * tipLand) : 0.0;
      transfer(ahead, k, mTip, gTip);
      if (withOutputs) {
        out.tipLeakage += mTip / rho;
        const double tauTip = gapWallShearStress(mu, tipSpeed, hTip, p[ahead] - p[k], tipLand);
        shearTorqueAtDrive[0] += tauTip * sealWidth * tipLand * ra * ratio;
      }

      // Lateral gaps (two sides) across the same tooth: Poiseuille over the tooth height
      // along the mean tooth thickness, Couette from the face speed omega r integrated
      // from r_f to r_a.
      if (hLat > 0.0) {
        const double poiseuille = hLat * hLat * hLat * (p[ahead] - p[k]) * (ra - rf) /
                                  (12.0 * mu * d.meanToothThickness[g]);
        const double couette = 0.25 * omega * hLat * (ra * ra - rf * rf);
        const double mLat = 2.0 * rho * (poiseuille + couette);
        const double gLat = 2.0 * rho * hLat * hLat * hLat * (ra - rf) / (12.0 * mu * d.meanToothThickness[g]);
        transfer(ahead, k, mLat, gLat);
        if (withOutputs) out.lateralLeakage += mLat / rho;
        // Drain: radial flow through both lateral gaps from the root circle to the shaft,
        // which the internal drain returns to the inlet (paper 002 Fig. 2b).
        const int drain = L.inletChamber();
        const double rhoD = 0.5 * (state[k].density + state[drain].density);
        const double muD = 0.5 * (state[k].dynamicViscosity + state[drain].dynamicViscosity);
        // radialGapMassFlow through both gaps, its geometry precomputed in drainFactor_.
        const double gDrain = drainFactor_[g] * rhoD / muD;
        transfer(k, drain, gDrain * (p[k] - p[drain]), gDrain);
        const double mDrain = gDrain * (p[k] - p[drain]);
        if (withOutputs) out.drainLeakage += mDrain / rhoD;
      }

      if (withOutputs) {
        pressureMoment[g] += p[k] * s.momentOnOwnGear;
        pressureMoment[1 - g] += p[k] * s.momentOnOtherGear;
        virtualWorkTorque -= p[k] * s.dVolume_dPsi * ratio;
      }
    }
    if (hLat > 0.0 && withOutputs) {
      const double muFace = state[L.inletChamber()].dynamicViscosity;
      shearTorqueAtDrive[1] += 2.0 * muFace * omega * lateralFaceInertia_[g] / hLat * ratio;
    }
  }

  // Mesh chambers: the two TSVs that share one are joined through the backlash gap at the
  // coast flanks, which do not seal (single-flank contact).
  for (int i = 0; i < layout_.teeth1; ++i) {
    const double area = samples_[static_cast<std::size_t>(L.toothSpace(0, i))].meshPartnerArea;
    if (area <= 1e-12) continue;
    connectOrifice(L.toothSpace(0, i), L.toothSpace(1, kinematics_.meshPartner(i, shaftAngle)), area);
  }

  // Port connections to the lines.
  // The line states depend on the inputs only, constant over a communication step.
  if (!(linesValid_ && in.inletPressure == cachedLinePressures_[0] && in.outletPressure == cachedLinePressures_[1] &&
        temperature == cachedLineTemperature_)) {
    lineStates_ = {fluid_.at(in.inletPressure, temperature), fluid_.at(in.outletPressure, temperature)};
    cachedLinePressures_ = {in.inletPressure, in.outletPressure};
    cachedLineTemperature_ = temperature;
    linesValid_ = true;
  }
  const FluidState& lineIn = lineStates_[0];
  const FluidState& lineOut = lineStates_[1];
  {
    const int c = L.inletChamber();
    const double rho = 0.5 * (lineIn.density + state[c].density);
    const double nu = 0.5 * (lineIn.kinematicViscosity + state[c].kinematicViscosity);
    const double pcr = transitionPressure(inletPortArea_, rho, nu);
    out.inletMassFlow = orificeMassFlow(cd, inletPortArea_, rho, in.inletPressure, p[c], pcr);
    if (rates) dpdt[c] += out.inletMassFlow;
    if (jac) (*jac)(c, c) -= orificeConductance(cd, inletPortArea_, rho, in.inletPressure, p[c], pcr);
    out.inletVolumeFlow = out.inletMassFlow / lineIn.density;
  }
  {
    const int c = L.outletChamber();
    const double rho = 0.5 * (lineOut.density + state[c].density);
    const double nu = 0.5 * (lineOut.kinematicViscosity + state[c].kinematicViscosity);
    const double pcr = transitionPressure(outletPortArea_, rho, nu);
    out.outletMassFlow = orificeMassFlow(cd, outletPortArea_, rho, p[c], in.outletPressure, pcr);
    if (rates) dpdt[c] -= out.outletMassFlow;
    if (jac) (*jac)(c, c) -= orificeConductance(cd, outletPortArea_, rho, p[c], in.outletPressure, pcr);
    out.outletVolumeFlow = out.outletMassFlow / state[c].density;
  }

  // Pressure build-up, paper 000 Eq. (3.1): dp/dt = K / (rho V) (sum m_in - rho dV/dt).
  for (int k = 0; rates && k < L.size(); ++k) {
    double volume = 0.0;
    double volumeRate = 0.0;
    if (k == L.inletChamber()) {
      volume = parameters_.casing.inletVolume;
    } else if (k == L.outletChamber()) {
      volume = parameters_.casing.outletVolume;
    } else {
      const ToothSpaceSample& s = samples_[static_cast<std::size_t>(k)];
      const int g = k < L.teeth1 ? 0 : 1;
      volume = s.volume;
      volumeRate = s.dVolume_dPsi * in.shaftSpeed * kinematics_.angleRatio(g);
    }
    const double netInflow = dpdt[k];
    dpdt[k] = pressureRate(state_[k], volume, volumeRate, netInflow);
    if (jac) {
      // Row k so far holds d(net inflow)/dp; scale by K/(rho V) and add the pressure
      // dependence of K/rho and rho (d rho/dp = rho/K) in the balance.
      const double scale = state_[k].bulkModulus / (state_[k].density * volume);
      for (int j = 0; j < L.size(); ++j) (*jac)(k, j) *= scale;
      const double dp = 1e-6 * std::abs(p[k]) + 1.0;
      const FluidState shifted = fluid_.at(p[k] + dp, temperature);
      const double dScale = (shifted.bulkModulus / shifted.density - state_[k].bulkModulus / state_[k].density) /
                            (dp * volume);
      (*jac)(k, k) += dScale * (netInflow - state_[k].density * volumeRate) - volumeRate / volume;
    }
  }

  // Torque at the drive shaft: the drive gear's own pressure moment plus the driven gear's,
  // which reaches the drive through the mesh scaled by omega2/omega1 = z1/z2. The moments
  // act on the solid flanks only; the pressure drop along a tooth tip land is carried by the
  // gap wall shear h dp / (2 L) above. (Without a tip gap the moments equal the virtual-work
  // torque -sum p dV/dtheta exactly: tests/fluid.)
  out.pressureTorque = -(pressureMoment[0] + kinematics_.angleRatio(1) * pressureMoment[1]);
  out.tipShearTorque = shearTorqueAtDrive[0];
  out.lateralShearTorque = shearTorqueAtDrive[1];
  out.shaftTorque = out.pressureTorque + out.tipShearTorque + out.lateralShearTorque;
  out.virtualWorkPressureTorque = virtualWorkTorque;
}

std::vector<double> FluidNetwork::initialPressures(double shaftAngle, const PumpInputs& in) const {
  std::vector<double> p(static_cast<std::size_t>(layout_.size()), in.inletPressure);
  const double start = geometry_.parameters.casingSealStart;
  const double end = geometry_.parameters.casingSealEnd;
  for (int g = 0; g < 2; ++g) {
    for (int i = 0; i < kinematics_.teeth(g); ++i) {
      const double psi = kinematics_.positionAngle(g, i, shaftAngle);
      double fraction = 0.0;  // 0 = inlet side, 1 = outlet side
      if (psi >= end) fraction = 1.0;
      else if (psi > start) fraction = (psi - start) / (end - start);
      p[static_cast<std::size_t>(layout_.toothSpace(g, i))] =
          in.inletPressure + fraction * (in.outletPressure - in.inletPressure);
    }
  }
  p[static_cast<std::size_t>(layout_.inletChamber())] = in.inletPressure;
  p[static_cast<std::size_t>(layout_.outletChamber())] = in.outletPressure;
  return p;
}

}  // namespace gp::pump
