// Everything one evaluation of the external gear pump's fluid network yields besides the
// state rates: port flows, enthalpy flows, torque and its breakdown, leakage per path.
#pragma once

#include <array>

#include "pump/friction/friction_losses.hpp"
#include "pump/geometry/planar.hpp"

namespace gp::pump {

// The gears' micromotion (pump/micromotion/gear_micromotion.hpp) as the outputs see it.
struct GearMotionFlows {
  std::array<geometry::Vec2, 2> displacement{};  // m, gear centres from nominal, global frame
  std::array<geometry::Vec2, 2> bearingLoad{};   // N, of each gear on its two bearings
  std::array<double, 2> eccentricityRatio{};     // |displacement| over the bearings' radial clearance
  std::array<double, 2> minimumTipGap{};         // m, smallest local gap of the tips facing the bore
  double trackedTipGap = 0;                      // m, at the leading tip of the tracked TSV
  // GearMotion::dynamic: the mesh of the body dynamics instead of the rigid balance.
  bool dynamicMesh = false;
  double meshForce = 0;          // N, transverse, the drive flanks (direct line of action)
  double coastMeshForce = 0;     // N, transverse, the coast flanks (inverse line), after backlash closes
  double transmissionError = 0;  // m, along the direct line from the flanks just touching
  double meshStiffness = 0;      // N/m, the drive-flank pairs in contact
};

// model.films = reynolds: the lateral films and the bushings (connections/film_lateral_gaps.hpp).
struct LateralFilmFlows {
  bool active = false;
  double bushingGap = 0;     // m, at the midpoint of the gear centres
  double bushingSlopeX = 0;  // rad, dh/dx along the line of centres
  double bushingSlopeY = 0;  // rad, dh/dy towards the inlet
  bool bushingOnStop = false;
  double meanGap = 0;        // m, over the film cells of both faces
  double minimumGap = 0;     // m
  double trackedGap = 0;     // m, at the leading tooth of the tracked TSV, mid-tooth height
  double contactForce = 0;   // N, asperity contact load on both bushings
  double asperityTorque = 0; // N m at the drive shaft, the asperity friction's share of the face torque
};

struct NetworkFlows {
  // Pa, the pressures at the ports: the inputs, or at the end of a transmission line the
  // line pressures solved with the port flows (FluidNetwork::portInputs).
  double inletPortPressure = 0;
  double outletPortPressure = 0;
  double inletMassFlow = 0;    // kg/s from the inlet line into the pump
  double outletMassFlow = 0;   // kg/s from the pump into the outlet line
  double inletVolumeFlow = 0;  // m3/s, at the inlet line's density
  double outletVolumeFlow = 0; // m3/s, at the outlet chamber's density
  // Enthalpy flows through the ports (W), each carrying its upstream state (Eq. 6):
  // into the pump at the inlet, out of the pump at the outlet.
  double inletEnthalpyFlow = 0;
  double outletEnthalpyFlow = 0;
  double heatToAmbient = 0;    // W from the fluid to the surroundings
  // W of friction heat deposited in the volumes: the friction powers, the tips' less the
  // flow work their leakage releases in the enthalpy balance (pump/gaps/tip_gap.hpp).
  double heatToFluid = 0;
  // Temperature of fluid leaving through each port: the chamber's enthalpy at the line
  // pressure (the port connection is an isenthalpic throttle), K.
  double inletOutflowTemperature = 0;
  double outletOutflowTemperature = 0;
  double pressureTorque = 0;   // N.m the drive supplies against the TSV pressures
  // Friction torques at the drive shaft (both gears), N.m, and their powers, W.
  FrictionBreakdown friction;
  double shaftTorque = 0;      // N.m total
  double tipLeakage = 0;       // m3/s summed backward flow over all tooth tips
  double lateralLeakage = 0;   // m3/s summed backward flow across all lateral tooth faces
  double drainLeakage = 0;     // m3/s from all TSVs through the lateral gaps to the shafts
  double drainReturnFlow = 0;  // m3/s from the drain volume through the channel to the inlet
  // Cross-check of pressureTorque by virtual work, -sum p dV/dtheta (exact for rigid gears).
  double virtualWorkPressureTorque = 0;
  // N, film pressure on one lateral face of each gear (the gears' faces are balanced: the
  // same on both sides), for the body dynamics and bushing balance to come.
  std::array<double, 2> lateralAxialForce{};
  GearMotionFlows gearMotion;
  LateralFilmFlows lateralFilm;
};

}  // namespace gp::pump
