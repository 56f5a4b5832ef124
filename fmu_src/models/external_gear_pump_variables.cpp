#include "models/external_gear_pump_variables.hpp"

#include <numbers>
#include <string>
#include <utility>

#include "models/external_gear_pump_outputs.hpp"
#include "models/fluid_parameter_variables.hpp"
#include "models/variable_builders.hpp"

namespace gp::models::egp {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRpm = std::numbers::pi / 30.0;
using P = ExternalGearPumpParameters;

md::Variable booleanParameter(std::string name, bool start, std::string description) {
  md::Variable v = integerParameter(std::move(name), start ? 1 : 0, {}, std::move(description));
  v.type = md::ScalarType::Boolean;
  return v;
}
}  // namespace

std::vector<md::EnumerationType> enumerationTypes() {
  const auto item = [](std::string name, auto value, std::string description) {
    return md::EnumerationItem{std::move(name), static_cast<int>(value), std::move(description)};
  };
  using pump::friction::BearingModelKind;
  return {
      {"BearingType",
       "Friction model of the shaft bearings",
       {
           item("needle", BearingModelKind::needlePalmgren, "rolling (needle) bearings, Palmgren friction"),
           item("journal", BearingModelKind::journal,
                "plain journal bearings: hydrodynamic film, finite length (docs/physics.md#journal-bearings)"),
           item("journalFilm", BearingModelKind::journalFilm,
                "plain journal bearings solved as Reynolds films (JFO cavitation)"),
       }},
      {"FilmModel",
       "How the lateral gaps between the gears and the bushings are computed",
       {
           item("closedForm", pump::FilmModel::closedForm,
                "channel laws at the fixed clearance.lateral (paper 002 Eq. 5, 13-17)"),
           item("reynolds", pump::FilmModel::reynolds,
                "Reynolds films (JFO cavitation, asperity contact) under pressure-balanced bushings"),
       }},
      {"GearMotion",
       "How the gear centres move in their bearings",
       {
           item("fixed", pump::GearMotion::fixed, "rigid in their nominal position: the nominal tip gap everywhere"),
           item("quasiStatic", pump::GearMotion::quasiStatic,
                "in force equilibrium in their bearings at every instant: each tip at its local gap"),
           item("dynamic", pump::GearMotion::dynamic,
                "vibrating bodies, 6 degrees of freedom (paper 001): mesh stiffness, backlash, bearing and shaft "
                "dynamics integrated with the fluid"),
       }},
      {"JournalFilmSolve",
       "How the Reynolds films of bearing.type = journalFilm are evaluated",
       {
           item("direct", pump::friction::JournalFilmSolve::direct,
                "a Reynolds film solve per evaluation (the reference)"),
           item("map", pump::friction::JournalFilmSolve::map,
                "interpolated in a dimensionless film map built from the same solves at initialisation "
                "(docs/physics.md#reynolds-film-journal-bearings)"),
       }},
  };
}

std::vector<RealParameterBinding> realParameters() {
  const P d{};
  std::vector<RealParameterBinding> rows = {
      {realParameter("gear.module", d.gear.normalModule, "m", "mm", {0.1e-3, 50e-3}, "Normal module m_n"),
       [](P& p) -> double& { return p.gear.normalModule; }},
      {realParameter("gear.faceWidth", d.gear.faceWidth, "m", "mm", {0.5e-3, 0.5}, "Face width b of both gears"),
       [](P& p) -> double& { return p.gear.faceWidth; }},
      {realParameter("gear.pressureAngle", d.gear.normalPressureAngle, "rad", "deg", {10 * kDeg, 35 * kDeg},
                     "Normal pressure angle alpha_n of the basic rack"),
       [](P& p) -> double& { return p.gear.normalPressureAngle; }},
      {realParameter("gear.helixAngle", d.gear.helixAngle, "rad", "deg", {0.0, 45 * kDeg},
                     "Helix angle beta at the pitch circle (0 = spur gears)"),
       [](P& p) -> double& { return p.gear.helixAngle; }},
      {realParameter("gear.profileShift1", d.gear.profileShift1, "1", "", {-1.0, 2.0},
                     "Profile shift coefficient x1 of the drive gear"),
       [](P& p) -> double& { return p.gear.profileShift1; }},
      {realParameter("gear.profileShift2", d.gear.profileShift2, "1", "", {-1.0, 2.0},
                     "Profile shift coefficient x2 of the driven gear"),
       [](P& p) -> double& { return p.gear.profileShift2; }},
      {realParameter("gear.addendumCoefficient", d.gear.addendumCoefficient, "1", "", {0.5, 1.5},
                     "Addendum coefficient h_a*: tip radius r + m (h_a* + x)"),
       [](P& p) -> double& { return p.gear.addendumCoefficient; }},
      {realParameter("gear.dedendumCoefficient", d.gear.dedendumCoefficient, "1", "", {0.8, 2.0},
                     "Dedendum coefficient h_f*: root radius r - m (h_f* - x)"),
       [](P& p) -> double& { return p.gear.dedendumCoefficient; }},
      {realParameter("gear.centreDistance", d.gear.centreDistance, "m", "mm", {0.0, 1.0},
                     "Centre distance a; 0 = zero-backlash distance from the profile shifts"),
       [](P& p) -> double& { return p.gear.centreDistance; }},
      {realParameter("clearance.tip", d.clearance.tip, "m", "um", {0.0, 500e-6},
                     "Radial gap between tooth tips and casing bore (0 = no tip leakage)"),
       [](P& p) -> double& { return p.clearance.tip; }},
      {realParameter("clearance.lateral", d.clearance.lateral, "m", "um", {0.0, 500e-6},
                     "Axial gap on each lateral side of the gears (0 = no lateral or drain leakage)"),
       [](P& p) -> double& { return p.clearance.lateral; }},
      {realParameter("clearance.minimumTip", d.micromotion.minimumTipGap, "m", "um", {0.0, 100e-6},
                     "Smallest local tip gap: where a displaced tip would reach the bore, the bore is worn to it "
                     "(running-in)"),
       [](P& p) -> double& { return p.micromotion.minimumTipGap; }},
      {realParameter("casing.sealStartAngle", d.gear.casingSealStart, "rad", "deg", {10 * kDeg, 170 * kDeg},
                     "Position angle where the casing bore starts to seal the tooth tips"),
       [](P& p) -> double& { return p.gear.casingSealStart; }},
      {realParameter("casing.sealEndAngle", d.gear.casingSealEnd, "rad", "deg", {190 * kDeg, 350 * kDeg},
                     "Position angle where the casing bore stops sealing (opens to the outlet)"),
       [](P& p) -> double& { return p.gear.casingSealEnd; }},
      {realParameter("casing.inletVolume", d.casing.inletVolume, "m3", "cm3", {1e-8, 1e-2},
                     "Volume of the inlet port chamber"),
       [](P& p) -> double& { return p.casing.inletVolume; }},
      {realParameter("casing.outletVolume", d.casing.outletVolume, "m3", "cm3", {1e-8, 1e-2},
                     "Volume of the outlet port chamber"),
       [](P& p) -> double& { return p.casing.outletVolume; }},
      {realParameter("casing.inletPortDiameter", d.casing.inletPortDiameter, "m", "mm", {1e-3, 0.2},
                     "Diameter of the connection from the inlet line into the inlet chamber"),
       [](P& p) -> double& { return p.casing.inletPortDiameter; }},
      {realParameter("casing.outletPortDiameter", d.casing.outletPortDiameter, "m", "mm", {1e-3, 0.2},
                     "Diameter of the connection from the outlet chamber into the outlet line"),
       [](P& p) -> double& { return p.casing.outletPortDiameter; }},
      {realParameter("casing.shaftRadius", d.casing.shaftRadius, "m", "mm", {1e-3, 0.2},
                     "Radius where the lateral gaps end at the shafts (drain leakage path)"),
       [](P& p) -> double& { return p.casing.shaftRadius; }},
      {realParameter("casing.drainVolume", d.casing.drainVolume, "m3", "cm3", {1e-9, 1e-3},
                     "Drain volume around the shafts and bearings, fed by the lateral gaps"),
       [](P& p) -> double& { return p.casing.drainVolume; }},
      {realParameter("casing.drainChannelDiameter", d.casing.drainChannelDiameter, "m", "mm", {0.1e-3, 50e-3},
                     "Diameter of the internal drain channel back to the inlet"),
       [](P& p) -> double& { return p.casing.drainChannelDiameter; }},
      {realParameter("casing.drainChannelLength", d.casing.drainChannelLength, "m", "mm", {1e-3, 1.0},
                     "Length of the internal drain channel back to the inlet"),
       [](P& p) -> double& { return p.casing.drainChannelLength; }},
      {realParameter("thermal.ambientConductance", d.thermal.ambientConductance, "W/K", "", {0.0, 1e4},
                     "Heat conductance from the fluid in the pump to the surroundings (0 = adiabatic)"),
       [](P& p) -> double& { return p.thermal.ambientConductance; }},
      {realParameter("thermal.ambientTemperature", d.thermal.ambientTemperature, "K", "degC", {173.15, 573.15},
                     "Temperature of the surroundings"),
       [](P& p) -> double& { return p.thermal.ambientTemperature; }},
      {realParameter("mesh.minimumFrictionCoefficient", d.friction.ehl.minimumCoefficient, "1", "", {0.0, 0.3},
                     "Lower bound of the Benedict-Kelley EHL mesh friction coefficient"),
       [](P& p) -> double& { return p.friction.ehl.minimumCoefficient; }},
      {realParameter("mesh.maximumFrictionCoefficient", d.friction.ehl.maximumCoefficient, "1", "", {0.0, 0.3},
                     "Upper bound of the EHL mesh friction coefficient (near the pitch point)"),
       [](P& p) -> double& { return p.friction.ehl.maximumCoefficient; }},
      {realParameter("bearing.pitchDiameter", d.friction.bearing.pitchDiameter, "m", "mm", {1e-3, 0.5},
                     "Pitch diameter d_m of each needle bearing (Palmgren friction torque)"),
       [](P& p) -> double& { return p.friction.bearing.pitchDiameter; }},
      {realParameter("bearing.f0", d.friction.bearing.f0, "1", "", {0.0, 100.0},
                     "Palmgren viscous factor f0 (needle bearing, oil bath: 12)"),
       [](P& p) -> double& { return p.friction.bearing.f0; }},
      {realParameter("bearing.f1", d.friction.bearing.f1, "1", "", {0.0, 0.1},
                     "Palmgren load factor f1 (needle bearing: 0.0005)"),
       [](P& p) -> double& { return p.friction.bearing.f1; }},
      {realParameter("bearing.radialClearance", d.friction.bearing.radialClearance, "m", "um", {0.0, 200e-6},
                     "Radial clearance of each needle bearing: the gear micromotion along the load (paper 002 "
                     "Sec. 2.2.7)"),
       [](P& p) -> double& { return p.friction.bearing.radialClearance; }},
      {realParameter("bearing.contactStiffness", d.friction.bearing.contactStiffness, "N/m", "", {1e6, 1e12},
                     "Radial stiffness of each needle bearing beyond its clearance (needle contact deflection)"),
       [](P& p) -> double& { return p.friction.bearing.contactStiffness; }},
      {realParameter("dynamics.density", d.bodies.density, "kg/m3", "", {1000.0, 20000.0},
                     "Density of the gears and shafts (steel), for their masses and inertias"),
       [](P& p) -> double& { return p.bodies.density; }},
      {realParameter("dynamics.journalLength", d.bodies.journalLength, "m", "mm", {0.0, 0.2},
                     "Length of each gear's shaft journal on each side (mass and inertia)"),
       [](P& p) -> double& { return p.bodies.journalLength; }},
      {realParameter("dynamics.driveShaftExtension", d.bodies.driveShaftExtension, "m", "mm", {0.0, 0.5},
                     "Length of the drive shaft beyond its journal, to the coupling (mass and inertia)"),
       [](P& p) -> double& { return p.bodies.driveShaftExtension; }},
      {realParameter("dynamics.driveShaftStiffness", d.bodies.driveShaftStiffness, "N.m/rad", "", {1.0, 1e9},
                     "Torsional stiffness K_T of the drive shaft to its coupling (paper 001 Eq. 7)"),
       [](P& p) -> double& { return p.bodies.driveShaftStiffness; }},
      {realParameter("dynamics.gear1Mass", d.bodies.gear1Mass, "kg", "", {0.0, 100.0},
                     "Mass of the drive gear with its shaft; 0 = from the geometry and the density"),
       [](P& p) -> double& { return p.bodies.gear1Mass; }},
      {realParameter("dynamics.gear2Mass", d.bodies.gear2Mass, "kg", "", {0.0, 100.0},
                     "Mass of the driven gear with its shaft; 0 = from the geometry and the density"),
       [](P& p) -> double& { return p.bodies.gear2Mass; }},
      {realParameter("dynamics.gear1PolarMoment", d.bodies.gear1PolarMoment, "kg.m2", "", {0.0, 1.0},
                     "Polar moment of inertia of the drive gear with its shaft; 0 = from the geometry"),
       [](P& p) -> double& { return p.bodies.gear1PolarMoment; }},
      {realParameter("dynamics.gear2PolarMoment", d.bodies.gear2PolarMoment, "kg.m2", "", {0.0, 1.0},
                     "Polar moment of inertia of the driven gear with its shaft; 0 = from the geometry"),
       [](P& p) -> double& { return p.bodies.gear2PolarMoment; }},
      {realParameter("bearing.damping", d.friction.bearing.damping, "N.s/m", "", {0.0, 1e7},
                     "Viscous damping of each needle bearing (model.gearMotion = dynamic)"),
       [](P& p) -> double& { return p.friction.bearing.damping; }},
      {realParameter("dynamics.driveShaftDamping", d.bodies.driveShaftDamping, "N.m.s/rad", "", {0.0, 1e3},
                     "Torsional damping C_T of the drive shaft (model.gearMotion = dynamic)"),
       [](P& p) -> double& { return p.bodies.driveShaftDamping; }},
      {realParameter("mesh.dampingRatio", d.bodies.meshDampingRatio, "1", "", {0.0, 1.0},
                     "Damping ratio of the mesh's torsional mode (model.gearMotion = dynamic; paper 001 gamma_m)"),
       [](P& p) -> double& { return p.bodies.meshDampingRatio; }},
      {realParameter("mesh.edgeRamp", d.bodies.meshEdgeRamp, "1", "", {0.0, 0.45},
                     "Fraction of the path of contact over which a pair's stiffness ramps in and out "
                     "(model.gearMotion = dynamic; a tip relief)"),
       [](P& p) -> double& { return p.bodies.meshEdgeRamp; }},
      {realParameter("mesh.contactSmoothing", d.bodies.meshContactSmoothing, "m", "um", {0.0, 1e-5},
                     "Penetration over which the mesh contact law is rounded (model.gearMotion = dynamic)"),
       [](P& p) -> double& { return p.bodies.meshContactSmoothing; }},
      {realParameter("mesh.runout1", d.bodies.meshRunout[0], "m", "um", {0.0, 100e-6},
                     "Runout (pitch circle eccentricity) e1 of the drive gear: tooth i has the error e1 sin(2 pi i / "
                     "z1 + mesh.runoutAngle1) along the line of action (model.gearMotion = dynamic; paper 001 "
                     "Eq. 8-10)"),
       [](P& p) -> double& { return p.bodies.meshRunout[0]; }},
      {realParameter("mesh.runout2", d.bodies.meshRunout[1], "m", "um", {0.0, 100e-6},
                     "Runout (pitch circle eccentricity) e2 of the driven gear: tooth k has the error e2 sin(2 pi k / "
                     "z2 + mesh.runoutAngle2) along the line of action (model.gearMotion = dynamic; paper 001 "
                     "Eq. 8-10)"),
       [](P& p) -> double& { return p.bodies.meshRunout[1]; }},
      {realParameter("mesh.runoutAngle1", d.bodies.meshRunoutAngle[0], "rad", "deg", {-360 * kDeg, 360 * kDeg},
                     "Phase phi1 of the drive gear's runout: tooth 0's error is e1 sin(phi1), 90 deg gives tooth 0 "
                     "the largest (model.gearMotion = dynamic)"),
       [](P& p) -> double& { return p.bodies.meshRunoutAngle[0]; }},
      {realParameter("mesh.runoutAngle2", d.bodies.meshRunoutAngle[1], "rad", "deg", {-360 * kDeg, 360 * kDeg},
                     "Phase phi2 of the driven gear's runout: tooth 0's error is e2 sin(phi2), 90 deg gives tooth 0 "
                     "the largest (model.gearMotion = dynamic)"),
       [](P& p) -> double& { return p.bodies.meshRunoutAngle[1]; }},
      {realParameter("mesh.profileError1", d.bodies.meshProfileError[0], "m", "um", {-50e-6, 50e-6},
                     "Profile error of every drive gear tooth along the line of action, > 0 thicker teeth (less "
                     "backlash, more interference; model.gearMotion = dynamic; paper 001 Eq. 8-10)"),
       [](P& p) -> double& { return p.bodies.meshProfileError[0]; }},
      {realParameter("mesh.profileError2", d.bodies.meshProfileError[1], "m", "um", {-50e-6, 50e-6},
                     "Profile error of every driven gear tooth along the line of action, > 0 thicker teeth (less "
                     "backlash, more interference; model.gearMotion = dynamic; paper 001 Eq. 8-10)"),
       [](P& p) -> double& { return p.bodies.meshProfileError[1]; }},
      {realParameter("lateralFilm.compositeRoughness", d.lateralFilm.compositeRoughness, "m", "um", {0.0, 10e-6},
                     "Composite roughness sigma of gear face and bushing, Greenwood-Tripp (model.films = reynolds)"),
       [](P& p) -> double& { return p.lateralFilm.compositeRoughness; }},
      {realParameter("lateralFilm.asperityDensity", d.lateralFilm.asperityDensity, "1/m2", "", {1e6, 1e16},
                     "Asperity summit density eta (model.films = reynolds)"),
       [](P& p) -> double& { return p.lateralFilm.asperityDensity; }},
      {realParameter("lateralFilm.asperityRadius", d.lateralFilm.asperityRadius, "m", "um", {1e-7, 1e-2},
                     "Asperity summit radius beta (model.films = reynolds)"),
       [](P& p) -> double& { return p.lateralFilm.asperityRadius; }},
      {realParameter("lateralFilm.contactModulus", d.lateralFilm.contactModulus, "Pa", "", {1e9, 1e12},
                     "Hertz contact modulus E* of gear and bushing (model.films = reynolds)"),
       [](P& p) -> double& { return p.lateralFilm.contactModulus; }},
      {realParameter("lateralFilm.boundaryFriction", d.lateralFilm.boundaryFriction, "1", "", {0.0, 1.0},
                     "Friction coefficient of the asperity contact (model.films = reynolds)"),
       [](P& p) -> double& { return p.lateralFilm.boundaryFriction; }},
      {realParameter("bushing.balanceArea", d.bushing.balanceArea, "m2", "mm2", {0.0, 0.1},
                     "Area of each bushing's balance chamber, fed from the outlet (model.films = reynolds)"),
       [](P& p) -> double& { return p.bushing.balanceArea; }},
      {realParameter("bushing.balanceCentroidX", d.bushing.balanceCentroidX, "m", "mm", {-0.1, 0.1},
                     "Balance force's line of action along the line of centres, from their midpoint "
                     "(model.films = reynolds)"),
       [](P& p) -> double& { return p.bushing.balanceCentroidX; }},
      {realParameter("bushing.balanceCentroidY", d.bushing.balanceCentroidY, "m", "mm", {-0.1, 0.1},
                     "Balance force's line of action towards the inlet (< 0: the outlet side), from the midpoint "
                     "of the gear centres (model.films = reynolds)"),
       [](P& p) -> double& { return p.bushing.balanceCentroidY; }},
      {realParameter("bushing.maximumGap", d.bushing.maximumGap, "m", "um", {1e-6, 1e-3},
                     "Gap at which a bushing meets its stop (model.films = reynolds)"),
       [](P& p) -> double& { return p.bushing.maximumGap; }},
      {realParameter("bearing.journalDiameter", d.friction.journal.diameter, "m", "mm", {1e-3, 0.5},
                     "Journal diameter D of each plain bearing (bearing.type = journal, journalFilm)"),
       [](P& p) -> double& { return p.friction.journal.diameter; }},
      {realParameter("bearing.journalLength", d.friction.journal.length, "m", "mm", {0.5e-3, 0.5},
                     "Bush length L of each plain bearing (bearing.type = journal, journalFilm)"),
       [](P& p) -> double& { return p.friction.journal.length; }},
      {realParameter("bearing.journalClearance", d.friction.journal.radialClearance, "m", "um", {1e-6, 500e-6},
                     "Radial clearance c of each plain bearing (bearing.type = journal, journalFilm)"),
       [](P& p) -> double& { return p.friction.journal.radialClearance; }},
      {realParameter("groove.outletOffset", d.gear.outletGrooveOffset, "rad", "deg", {-20 * kDeg, 20 * kDeg},
                     "Outlet relief groove closes this far after the minimum trapped volume (0 = ideal)"),
       [](P& p) -> double& { return p.gear.outletGrooveOffset; }},
      {realParameter("groove.inletOffset", d.gear.inletGrooveOffset, "rad", "deg", {-20 * kDeg, 20 * kDeg},
                     "Inlet relief groove opens this far after the minimum trapped volume (0 = ideal)"),
       [](P& p) -> double& { return p.gear.inletGrooveOffset; }},
      {realParameter("groove.area", d.gear.grooveArea, "m2", "mm2", {1e-9, 1e-3},
                     "Full opening area of a relief groove to a trapped tooth space"),
       [](P& p) -> double& { return p.gear.grooveArea; }},
      {realParameter("groove.transition", d.gear.grooveTransition, "rad", "deg", {0.1 * kDeg, 20 * kDeg},
                     "Angle over which a relief groove opens or closes"),
       [](P& p) -> double& { return p.gear.grooveTransition; }},
  };
  // The fluid.* rows: the table every FMU of the project shares (models/fluid_parameter_variables.hpp).
  for (const FluidParameterRow& f : fluidParameterRows())
    rows.push_back({f.variable, [field = f.field](P& p) -> double& { return p.fluid.*field; }});
  const std::vector<RealParameterBinding> rest = {
      {realParameter("orifice.dischargeCoefficient", d.orifice.dischargeCoefficient, "1", "", {0.1, 1.0},
                     "Discharge coefficient of every opening, groove and port connection"),
       [](P& p) -> double& { return p.orifice.dischargeCoefficient; }},
      {realParameter("orifice.criticalReynolds", d.orifice.criticalReynolds, "1", "", {1.0, 1e4},
                     "Reynolds number of the laminar-turbulent transition in the orifice law"),
       [](P& p) -> double& { return p.orifice.criticalReynolds; }},
      {realParameter("solver.relativeTolerance", d.solver.relativeTolerance, "1", "", {1e-10, 1e-2},
                     "CVODES relative tolerance"),
       [](P& p) -> double& { return p.solver.relativeTolerance; }},
      {realParameter("solver.absoluteTolerancePressure", d.solver.absoluteTolerancePressure, "Pa", "", {1e-6, 1e5},
                     "CVODES absolute tolerance of every pressure"),
       [](P& p) -> double& { return p.solver.absoluteTolerancePressure; }},
      {realParameter("solver.absoluteToleranceTemperature", d.solver.absoluteToleranceTemperature, "K", "",
                     {1e-8, 10.0}, "CVODES absolute tolerance of every temperature (thermal model)"),
       [](P& p) -> double& { return p.solver.absoluteToleranceTemperature; }},
      {realParameter("solver.absoluteTolerancePosition", d.solver.absoluteTolerancePosition, "m", "um", {1e-15, 1e-4},
                     "Absolute tolerance of the dynamic gears' positions and mesh deflection (model.gearMotion = "
                     "dynamic)"),
       [](P& p) -> double& { return p.solver.absoluteTolerancePosition; }},
      {realParameter("solver.absoluteToleranceFrequency", d.solver.absoluteToleranceFrequency, "Hz", "", {1.0, 1e7},
                     "Frequency that turns the position tolerance into the velocities' (model.gearMotion = dynamic)"),
       [](P& p) -> double& { return p.solver.absoluteToleranceFrequency; }},
      {realParameter("solver.maxStep", d.solver.maximumStep, "s", "ms", {0.0, 1.0},
                     "Largest internal step (0 = no limit)"),
       [](P& p) -> double& { return p.solver.maximumStep; }},
  };
  rows.insert(rows.end(), rest.begin(), rest.end());
  return rows;
}

std::vector<IntegerParameterBinding> integerParameters() {
  const P d{};
  return {
      {integerParameter("gear.teeth", d.gear.teeth1, {6, 40}, "Number of teeth z of each gear"),
       [](P& p) -> int& { return p.gear.teeth1; }},
      {integerParameter("model.axialSlices", d.gear.axialSlices, {0, 200},
                        "Axial slices of the face width for helical gears; 0 = automatic from the helix twist"),
       [](P& p) -> int& { return p.gear.axialSlices; }},
      {integerParameter("model.tableSamples", d.gear.tableSamples, {360, 36000},
                        "Samples per revolution of the geometry angle tables"),
       [](P& p) -> int& { return p.gear.tableSamples; }},
      {integerParameter("bearing.filmCellsCircumferential", d.friction.journal.filmCellsCircumferential, {8, 720},
                        "Cells around each plain bearing's Reynolds film (bearing.type = journalFilm)"),
       [](P& p) -> int& { return p.friction.journal.filmCellsCircumferential; }},
      {integerParameter("bearing.filmCellsAxial", d.friction.journal.filmCellsAxial, {2, 200},
                        "Cells over the bush length of each Reynolds film, solved on the symmetric half "
                        "(bearing.type = journalFilm)"),
       [](P& p) -> int& { return p.friction.journal.filmCellsAxial; }},
      {enumerationParameter("model.gearMotion", "GearMotion", d.micromotion.gearMotion,
                            "How the gears move: fixed, quasi-static in their bearings (paper 002 Sec. 2.2.7) or dynamic (paper 001)"),
       [](P& p) -> int& { return p.micromotion.gearMotion; }},
      {enumerationParameter("model.films", "FilmModel", d.lateralFilm.model,
                            "Lateral gaps: closed-form channels at clearance.lateral, or Reynolds films under "
                            "pressure-balanced bushings (their gap found by the bushing balance)"),
       [](P& p) -> int& { return p.lateralFilm.model; }},
      {integerParameter("lateralFilm.cellsPerPitch", d.lateralFilm.cellsPerPitch, {4, 64},
                        "Cells of each lateral film per tooth pitch around the gear (model.films = reynolds)"),
       [](P& p) -> int& { return p.lateralFilm.cellsPerPitch; }},
      {integerParameter("lateralFilm.radialCells", d.lateralFilm.radialCells, {4, 100},
                        "Cells of each lateral film from the shaft bore to the tip circle (model.films = reynolds)"),
       [](P& p) -> int& { return p.lateralFilm.radialCells; }},
      {integerParameter("lateralFilm.solvesPerPitch", d.lateralFilm.solvesPerPitch, {1, 64},
                        "Bushing balance and film solves per tooth pitch of the drive gear; in between the films' "
                        "linear response to the pressures (model.films = reynolds)"),
       [](P& p) -> int& { return p.lateralFilm.solvesPerPitch; }},
      {enumerationParameter("bearing.type", "BearingType", d.friction.bearingModel,
                            "Friction model of the four shaft bearings"),
       [](P& p) -> int& { return p.friction.bearingModel; }},
      {enumerationParameter("bearing.journalFilmSolve", "JournalFilmSolve", d.friction.journal.filmSolve,
                            "How the Reynolds films are evaluated: direct solves or the film map (bearing.type = "
                            "journalFilm)"),
       [](P& p) -> int& { return p.friction.journal.filmSolve; }},
  };
}

std::vector<StringParameterBinding> stringParameters() {
  return {
      {stringParameter("fluid.propertyTable", "",
                       "CSV file in the FMU's resources/ with the liquid's properties over p and T (README); "
                       "empty = the built-in ISO VG 46 correlations set by the fluid.* parameters"),
       [](FmuOptions& o) -> std::string& { return o.propertyTable; }},
  };
}

std::vector<BooleanParameterBinding> booleanParameters() {
  const P d{};
  return {
      {booleanParameter("model.thermal", d.thermal.enabled,
                        "true: a temperature state in every control volume with friction heat (paper 002); "
                        "false: the isothermal model with all properties at inlet.T"),
       [](P& p) -> bool& { return p.thermal.enabled; }},
      {booleanParameter("model.meshFriction", d.friction.meshFriction,
                        "EHL friction at the meshing teeth (paper 002 Eq. 18-21): its torque and heat"),
       [](P& p) -> bool& { return p.friction.meshFriction; }},
      {booleanParameter("model.bearingLosses", d.friction.bearingLosses,
                        "Friction torque and heat of the four needle bearings"),
       [](P& p) -> bool& { return p.friction.bearingLosses; }},
  };
}

md::ModelInfo describe(PortCoupling coupling) {
  md::ModelInfo info;
  const bool lines = coupling == PortCoupling::transmissionLine;
  info.modelName = lines ? "ExternalGearPumpTLM" : "ExternalGearPump";
  info.modelIdentifier = info.modelName;
  info.description =
      "Involute external gear pump (spur or helical), lumped-parameter model of every tooth-space volume "
      "(paper 002 / HYGESim): ports, relief grooves, tip, lateral and drain leakage, shaft torque, and the "
      "thermal model: pressure and temperature of every control volume with friction heat.";
  if (lines)
    info.description += " Ports as the ends of transmission lines (TLM): the wave variable c and the impedance "
                        "Zc of each line in, the port pressure c + Zc m and the flows out.";
  info.defaultExperiment = {0.0, 0.1, 2e-3, 1e-4};
  // Every co-simulation capability of FMI 2.0 but asynchronous steps and directional
  // derivatives (fmu_src/fmi2/README.md; the model side in external_gear_pump_model.cpp).
  info.canHandleVariableCommunicationStepSize = true;
  info.canInterpolateInputs = true;
  info.maxOutputDerivativeOrder = 1;
  info.canGetAndSetFMUstate = true;
  info.canSerializeFMUstate = true;
  info.logCategories = {"logSolver"};
  info.logCategoryDescriptions = {"CVODES statistics of every communication step (steps, evaluations, failures, "
                                  "restarts, last step size and order)"};
  // Inputs, outputs, parameters, calculated parameters: each declared once, as a binding
  // row (external_gear_pump_outputs.cpp and the parameter tables above).
  info.enumerations = enumerationTypes();
  auto& vars = info.variables;
  for (auto& b : inputs(coupling)) vars.push_back(b.variable);
  for (auto& b : realOutputs(coupling)) vars.push_back(b.variable);
  for (auto& b : integerOutputs()) vars.push_back(b.variable);
  for (auto& b : stepMeanOutputs()) vars.push_back(b.variable);
  for (auto& b : realParameters()) vars.push_back(b.variable);
  for (auto& b : integerParameters()) vars.push_back(b.variable);
  for (auto& b : booleanParameters()) vars.push_back(b.variable);
  for (auto& b : stringParameters()) vars.push_back(b.variable);
  for (auto& b : geometryParameters()) vars.push_back(b.variable);
  info.assignValueReferences();
  return info;
}

}  // namespace gp::models::egp
