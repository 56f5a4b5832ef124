#include "models/external_gear_pump_outputs.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "models/variable_builders.hpp"

namespace gp::models::egp {
namespace {
using V = std::vector<std::string>;
using S = OutputSources;
using pump::PumpInputRates;
using pump::PumpInputs;
using G = pump::PumpGeometry;
namespace dynamics = pump::dynamics;
// Instantaneous quantities that depend on the speed and the properties at inlet.T.
const V kSpeedAndProperties{"shaft.speed", "inlet.T"};

// Mode i of the natural modes (binding rows take plain function pointers).
template <std::size_t I>
double naturalFrequency(const S& s) {
  return s.pump.naturalModes().modes[I].frequency;
}
template <std::size_t I>
int modeKind(const S& s) {
  if (s.means().completedRevolutions == 0) return 0;
  return static_cast<int>(s.pump.naturalModes().modes[I].kind) + 1;
}
constexpr std::array<double (*)(const S&), 6> kNaturalFrequency{naturalFrequency<0>, naturalFrequency<1>,
                                                                naturalFrequency<2>, naturalFrequency<3>,
                                                                naturalFrequency<4>, naturalFrequency<5>};
constexpr std::array<int (*)(const S&), 6> kModeKind{modeKind<0>, modeKind<1>, modeKind<2>,
                                                     modeKind<3>, modeKind<4>, modeKind<5>};
static_assert(dynamics::kDofs == 6);
}  // namespace

std::vector<InputBinding> inputs(PortCoupling coupling) {
  const PumpInputs u{};
  std::vector<InputBinding> rows{
      {realInput("shaft.speed", u.shaftSpeed, "rad/s", "rpm", {-1e4, 1e4},
                 "Drive shaft speed (positive pumps from inlet to outlet)"),
       [](PumpInputs& x) -> double& { return x.shaftSpeed; },
       [](PumpInputRates& r) -> double& { return r.shaftAcceleration; }},
      {realInput("inlet.p", u.inletPressure, "Pa", "bar", {0.0, 1e8}, "Absolute pressure at the inlet port"),
       [](PumpInputs& x) -> double& { return x.inletPressure; },
       [](PumpInputRates& r) -> double& { return r.inletPressure; }},
      {realInput("outlet.p", u.outletPressure, "Pa", "bar", {0.0, 1e8}, "Absolute pressure at the outlet port"),
       [](PumpInputs& x) -> double& { return x.outletPressure; },
       [](PumpInputRates& r) -> double& { return r.outletPressure; }},
      {realInput("inlet.T", u.inletTemperature, "K", "degC", {233.15, 473.15},
                 "Temperature of fluid entering through the inlet (isothermal model: of all fluid)"),
       [](PumpInputs& x) -> double& { return x.inletTemperature; },
       [](PumpInputRates& r) -> double& { return r.inletTemperature; }},
      {realInput("outlet.T", u.outletTemperature, "K", "degC", {233.15, 473.15},
                 "Temperature of fluid entering through the outlet (backflow)"),
       [](PumpInputs& x) -> double& { return x.outletTemperature; },
       [](PumpInputRates& r) -> double& { return r.outletTemperature; }},
  };
  if (coupling == PortCoupling::pressure) return rows;
  // The ends of transmission lines: the port pressures give way to the wave variables and
  // the lines' impedances (PumpInputs), in their place in the table.
  const auto wave = [&](std::size_t row, const char* port) {
    md::Variable& c = rows[row].variable;
    c.name = std::string(port) + ".c";
    c.min = -1e8;
    c.description = std::string("Wave variable c of the transmission line at the ") + port +
                    " port: the port pressure is c + Zc m, m the mass flow into the line";
  };
  wave(1, "inlet");
  wave(2, "outlet");
  rows.insert(rows.begin() + 3,
              {{realInput("outlet.Zc", 0.0, "Pa.s/kg", "", {0.0, 1e12},
                          "Characteristic impedance of the outlet line for mass flow (a / A of the line)"),
                [](PumpInputs& x) -> double& { return x.outletImpedance; },
                [](PumpInputRates& r) -> double& { return r.outletImpedance; }}});
  rows.insert(rows.begin() + 2,
              {{realInput("inlet.Zc", 0.0, "Pa.s/kg", "", {0.0, 1e12},
                          "Characteristic impedance of the inlet line for mass flow (a / A of the line)"),
                [](PumpInputs& x) -> double& { return x.inletImpedance; },
                [](PumpInputRates& r) -> double& { return r.inletImpedance; }}});
  return rows;
}

std::vector<RealOutputBinding> realOutputs(PortCoupling coupling) {
  std::vector<RealOutputBinding> rows{
      // Ports and shaft, instantaneous.
      {realOutput("inlet.V_flow", "m3/s", "L/min", V{"inlet.p", "inlet.T"},
                  "Volume flow into the pump at the inlet, at inlet line density"),
       [](const S& s) { return s.flows.inletVolumeFlow; }},
      {realOutput("outlet.V_flow", "m3/s", "L/min", V{"outlet.p", "outlet.T", "inlet.T"},
                  "Volume flow out of the pump at the outlet, at outlet chamber density"),
       [](const S& s) { return s.flows.outletVolumeFlow; }},
      {realOutput("inlet.m_flow", "kg/s", "", V{"inlet.p", "inlet.T"}, "Mass flow into the pump at the inlet"),
       [](const S& s) { return s.flows.inletMassFlow; }},
      {realOutput("outlet.m_flow", "kg/s", "", V{"outlet.p", "outlet.T", "inlet.T"}, "Mass flow out of the pump at the outlet"),
       [](const S& s) { return s.flows.outletMassFlow; }},
      {realOutput("shaft.torque", "N.m", "", kSpeedAndProperties,
                  "Torque the drive must supply (pressure moments, viscous shear, mesh and bearing friction; "
                  "model.gearMotion = dynamic: the drive shaft's torsion)"),
       [](const S& s) { return s.flows.shaftTorque; }},
      {realOutput("shaft.angle", "rad", "deg", V{}, "Drive shaft angle since the start"),
       [](const S& s) { return s.shaftAngle; }},
      // Means over the last complete revolution.
      {realOutput("performance.volumetricEfficiency", "1", "%", V{},
                  "Delivered volume (at outlet chamber density) over displacement, last complete revolution"),
       [](const S& s) { return s.means().volumetricEfficiency; }},
      {realOutput("performance.hydromechanicalEfficiency", "1", "%", V{},
                  "Total over volumetric efficiency, last complete revolution"),
       [](const S& s) { return s.means().hydromechanicalEfficiency; }},
      {realOutput("performance.totalEfficiency", "1", "%", V{},
                  "Hydraulic work (p_out - p_in) V_out over shaft work, last complete revolution"),
       [](const S& s) { return s.means().totalEfficiency; }},
      {realOutput("performance.meanInletVolumeFlow", "m3/s", "L/min", V{}, "Mean inlet volume flow, last revolution"),
       [](const S& s) { return s.means().inletVolumeFlow; }},
      {realOutput("performance.meanOutletVolumeFlow", "m3/s", "L/min", V{}, "Mean outlet volume flow, last revolution"),
       [](const S& s) { return s.means().outletVolumeFlow; }},
      {realOutput("performance.meanInletMassFlow", "kg/s", "", V{}, "Mean inlet mass flow, last revolution"),
       [](const S& s) { return s.means().inletMassFlow; }},
      {realOutput("performance.meanOutletMassFlow", "kg/s", "", V{}, "Mean outlet mass flow, last revolution"),
       [](const S& s) { return s.means().outletMassFlow; }},
      {realOutput("performance.meanTorque", "N.m", "", V{}, "Mean shaft torque, last revolution"),
       [](const S& s) { return s.means().shaftTorque; }},
      {realOutput("performance.meanShaftPower", "W", "kW", V{}, "Mean shaft power, last revolution"),
       [](const S& s) { return s.means().shaftPower; }},
      {realOutput("performance.meanHydraulicPower", "W", "kW", V{}, "Mean hydraulic power, last revolution"),
       [](const S& s) { return s.means().hydraulicPower; }},
      // Leakage per path.
      {realOutput("losses.tipLeakage", "m3/s", "L/min", kSpeedAndProperties,
                  "Backward flow summed over all tooth tips (instantaneous)"),
       [](const S& s) { return s.flows.tipLeakage; }},
      {realOutput("losses.lateralLeakage", "m3/s", "L/min", kSpeedAndProperties,
                  "Backward flow summed across all lateral tooth faces (instantaneous)"),
       [](const S& s) { return s.flows.lateralLeakage; }},
      {realOutput("losses.drainLeakage", "m3/s", "L/min", V{"inlet.T"},
                  "Flow from the tooth spaces through the lateral gaps to the shafts and inlet"),
       [](const S& s) { return s.flows.drainLeakage; }},
      {realOutput("losses.meanTipLeakage", "m3/s", "L/min", V{}, "Tip leakage, mean over the last revolution"),
       [](const S& s) { return s.means().tipLeakage; }},
      {realOutput("losses.meanLateralLeakage", "m3/s", "L/min", V{}, "Lateral leakage, mean over the last revolution"),
       [](const S& s) { return s.means().lateralLeakage; }},
      {realOutput("losses.meanDrainLeakage", "m3/s", "L/min", V{}, "Drain leakage, mean over the last revolution"),
       [](const S& s) { return s.means().drainLeakage; }},
      {realOutput("losses.tipShearTorque", "N.m", "", kSpeedAndProperties, "Torque lost to viscous shear at the tooth tips"),
       [](const S& s) { return s.flows.friction.tipTorque; }},
      {realOutput("losses.lateralShearTorque", "N.m", "", kSpeedAndProperties,
                  "Torque lost to viscous shear in the lateral gaps"),
       [](const S& s) { return s.flows.friction.lateralTorque; }},
      {realOutput("losses.pressureTorque", "N.m", "", V{}, "Torque from the tooth-space pressures alone"),
       [](const S& s) { return s.flows.pressureTorque; }},
      // Control volumes.
      {realOutput("toothSpace.p", "Pa", "bar", V{}, "Pressure in the tracked tooth space (drive gear, TSV 0)"),
       [](const S& s) { return s.pressure(s.pump.layout().toothSpace(0, 0)); }},
      {realOutput("toothSpace.psi", "rad", "deg", V{}, "Position angle of the tracked tooth space"),
       [](const S& s) { return s.pump.trackedToothSpaceAngleAt(s.shaftAngle); }},
      {realOutput("toothSpace.V", "m3", "cm3", V{}, "Volume of the tracked tooth space"),
       [](const S& s) { return s.pump.trackedToothSpaceVolumeAt(s.shaftAngle); }},
      {realOutput("toothSpace.T", "K", "degC", V{"inlet.T"},
                  "Temperature in the tracked tooth space (isothermal model: inlet.T)"),
       [](const S& s) { return s.temperature(s.pump.layout().toothSpace(0, 0)); }},
      {realOutput("inletChamber.p", "Pa", "bar", V{}, "Pressure in the inlet port chamber"),
       [](const S& s) { return s.pressure(s.pump.layout().inletChamber()); }},
      {realOutput("outletChamber.p", "Pa", "bar", V{}, "Pressure in the outlet port chamber"),
       [](const S& s) { return s.pressure(s.pump.layout().outletChamber()); }},
      {realOutput("inletChamber.T", "K", "degC", V{"inlet.T"}, "Temperature in the inlet port chamber"),
       [](const S& s) { return s.temperature(s.pump.layout().inletChamber()); }},
      {realOutput("outletChamber.T", "K", "degC", V{"inlet.T"}, "Temperature in the outlet port chamber"),
       [](const S& s) { return s.temperature(s.pump.layout().outletChamber()); }},
      {realOutput("drain.p", "Pa", "bar", V{}, "Pressure in the drain volume around the shafts"),
       [](const S& s) { return s.pressure(s.pump.layout().drainVolume()); }},
      {realOutput("drain.T", "K", "degC", V{"inlet.T"}, "Temperature in the drain volume around the shafts"),
       [](const S& s) { return s.temperature(s.pump.layout().drainVolume()); }},
      // The thermal balance.
      {realOutput("outlet.T_out", "K", "degC", V{"outlet.p", "outlet.T", "inlet.T"},
                  "Temperature of fluid leaving through the outlet (outlet chamber throttled to outlet.p)"),
       [](const S& s) { return s.flows.outletOutflowTemperature; }},
      {realOutput("inlet.T_out", "K", "degC", V{"inlet.p", "inlet.T"},
                  "Temperature of fluid leaving through the inlet (inlet chamber throttled to inlet.p)"),
       [](const S& s) { return s.flows.inletOutflowTemperature; }},
      {realOutput("performance.meanOutletTemperature", "K", "degC", V{},
                  "Mass-flow weighted temperature of the delivered fluid, last revolution"),
       [](const S& s) { return s.means().outletTemperature; }},
      {realOutput("performance.meanInletEnthalpyFlow", "W", "kW", V{},
                  "Enthalpy flow into the pump at the inlet, mean over the last revolution"),
       [](const S& s) { return s.means().inletEnthalpyFlow; }},
      {realOutput("performance.meanOutletEnthalpyFlow", "W", "kW", V{},
                  "Enthalpy flow out of the pump at the outlet, mean over the last revolution"),
       [](const S& s) { return s.means().outletEnthalpyFlow; }},
      {realOutput("performance.meanHeatToAmbient", "W", "", V{},
                  "Heat from the fluid to the surroundings, mean over the last revolution"),
       [](const S& s) { return s.means().heatToAmbient; }},
      // Friction per source (paper 002 Sec. 2.2): torque at the drive shaft, power, mean power.
      {realOutput("losses.tipShearPower", "W", "", kSpeedAndProperties,
                  "Power lost to viscous shear at the tooth tips (paper 002 Eq. 9-12), turned into heat"),
       [](const S& s) { return s.flows.friction.tipPower; }},
      {realOutput("losses.meanTipShearPower", "W", "", V{},
                  "Power lost to viscous shear at the tooth tips (paper 002 Eq. 9-12), mean over the last revolution"),
       [](const S& s) { return s.means().tipFrictionPower; }},
      {realOutput("losses.lateralShearPower", "W", "", kSpeedAndProperties,
                  "Power lost to viscous shear on the lateral tooth faces (Eq. 13-15), turned into heat"),
       [](const S& s) { return s.flows.friction.lateralPower; }},
      {realOutput("losses.meanLateralShearPower", "W", "", V{},
                  "Power lost to viscous shear on the lateral tooth faces (Eq. 13-15), mean over the last revolution"),
       [](const S& s) { return s.means().lateralFrictionPower; }},
      {realOutput("losses.drainShearTorque", "N.m", "", kSpeedAndProperties,
                  "Torque lost to viscous shear at the drain interface, shaft to root circle (Eq. 16-17)"),
       [](const S& s) { return s.flows.friction.drainInterfaceTorque; }},
      {realOutput("losses.drainShearPower", "W", "", kSpeedAndProperties,
                  "Power lost to viscous shear at the drain interface, shaft to root circle (Eq. 16-17), turned into "
                  "heat"),
       [](const S& s) { return s.flows.friction.drainInterfacePower; }},
      {realOutput("losses.meanDrainShearPower", "W", "", V{},
                  "Power lost to viscous shear at the drain interface, shaft to root circle (Eq. 16-17), mean over "
                  "the last revolution"),
       [](const S& s) { return s.means().drainInterfacePower; }},
      {realOutput("losses.meshFrictionTorque", "N.m", "", kSpeedAndProperties,
                  "Torque lost to EHL friction at the meshing teeth (Eq. 18-21)"),
       [](const S& s) { return s.flows.friction.meshTorque; }},
      {realOutput("losses.meshFrictionPower", "W", "", kSpeedAndProperties,
                  "Power lost to EHL friction at the meshing teeth (Eq. 18-21), turned into heat"),
       [](const S& s) { return s.flows.friction.meshPower; }},
      {realOutput("losses.meanMeshFrictionPower", "W", "", V{},
                  "Power lost to EHL friction at the meshing teeth (Eq. 18-21), mean over the last revolution"),
       [](const S& s) { return s.means().meshFrictionPower; }},
      {realOutput("losses.bearingTorque", "N.m", "", kSpeedAndProperties,
                  "Torque lost to friction in the four shaft bearings"),
       [](const S& s) { return s.flows.friction.bearingTorque; }},
      {realOutput("losses.bearingPower", "W", "", kSpeedAndProperties,
                  "Power lost to friction in the four shaft bearings, turned into heat"),
       [](const S& s) { return s.flows.friction.bearingPower; }},
      {realOutput("losses.meanBearingPower", "W", "", V{},
                  "Power lost to friction in the four shaft bearings, mean over the last revolution"),
       [](const S& s) { return s.means().bearingPower; }},
      {realOutput("losses.meshNormalForce", "N", "", V{}, "Normal force between the meshing teeth"),
       [](const S& s) { return s.flows.friction.meshNormalForce; }},
      {realOutput("losses.meshFrictionCoefficient", "1", "", V{},
                  "EHL friction coefficient of the loaded tooth pair (load-weighted)"),
       [](const S& s) { return s.flows.friction.meshFrictionCoefficient; }},
      // Gear micromotion (model.gearMotion; paper 002 Sec. 2.2.7): zero displacements, and the
      // nominal tip gap everywhere, for fixed gears.
      {realOutput("gear1.x", "m", "um", V{"inlet.p"}, "Drive gear centre displacement from nominal, x (towards gear 2)"),
       [](const S& s) { return s.flows.gearMotion.displacement[0].x; }},
      {realOutput("gear1.y", "m", "um", V{"inlet.p"}, "Drive gear centre displacement from nominal, y (towards the inlet)"),
       [](const S& s) { return s.flows.gearMotion.displacement[0].y; }},
      {realOutput("gear2.x", "m", "um", V{"inlet.p"}, "Driven gear centre displacement from nominal, x"),
       [](const S& s) { return s.flows.gearMotion.displacement[1].x; }},
      {realOutput("gear2.y", "m", "um", V{"inlet.p"}, "Driven gear centre displacement from nominal, y (towards the inlet)"),
       [](const S& s) { return s.flows.gearMotion.displacement[1].y; }},
      {realOutput("gear1.eccentricityRatio", "1", "", V{"inlet.p"},
                  "Drive gear displacement over its bearings' radial clearance"),
       [](const S& s) { return s.flows.gearMotion.eccentricityRatio[0]; }},
      {realOutput("gear2.eccentricityRatio", "1", "", V{"inlet.p"},
                  "Driven gear displacement over its bearings' radial clearance"),
       [](const S& s) { return s.flows.gearMotion.eccentricityRatio[1]; }},
      {realOutput("gear1.minimumTipGap", "m", "um", V{"inlet.p"}, "Smallest local tip gap of the drive gear's tips in the bore"),
       [](const S& s) { return s.flows.gearMotion.minimumTipGap[0]; }},
      {realOutput("gear2.minimumTipGap", "m", "um", V{"inlet.p"}, "Smallest local tip gap of the driven gear's tips in the bore"),
       [](const S& s) { return s.flows.gearMotion.minimumTipGap[1]; }},
      {realOutput("bearing1.force", "N", "", V{"inlet.p"},
                  "Load of the drive gear on its two bearings (pressure and mesh force), magnitude"),
       [](const S& s) { return pump::geometry::norm(s.flows.gearMotion.bearingLoad[0]); }},
      {realOutput("bearing2.force", "N", "", V{"inlet.p"},
                  "Load of the driven gear on its two bearings (pressure and mesh force), magnitude"),
       [](const S& s) { return pump::geometry::norm(s.flows.gearMotion.bearingLoad[1]); }},
      {realOutput("casing.forceX", "N", "", V{"inlet.p"},
                  "Net force of both gears on the casing through their bearings, x"),
       [](const S& s) { return s.flows.gearMotion.bearingLoad[0].x + s.flows.gearMotion.bearingLoad[1].x; }},
      {realOutput("casing.forceY", "N", "", V{"inlet.p"},
                  "Net force of both gears on the casing through their bearings, y"),
       [](const S& s) { return s.flows.gearMotion.bearingLoad[0].y + s.flows.gearMotion.bearingLoad[1].y; }},
      {realOutput("mesh.force", "N", "", V{},
                  "Contact force normal to the drive flanks of the meshing teeth (rigid moment balance; "
                  "model.gearMotion = dynamic: the body dynamics' mesh force; helical: the transverse force over "
                  "cos(beta_b))"),
       [](const S& s) { return s.mesh.normalForce; }},
      {realOutput("mesh.coastForce", "N", "", V{},
                  "Transverse contact force on the coast flanks after the backlash closes (model.gearMotion = "
                  "dynamic; 0 otherwise)"),
       [](const S& s) { return s.flows.gearMotion.coastMeshForce; }},
      {realOutput("mesh.axialForce", "N", "", V{},
                  "Axial component of the mesh force, F_n sin(beta_b) (0 for spur gears; paper 001 Eq. 45-49)"),
       [](const S& s) { return s.mesh.axialForce; }},
      {realOutput("mesh.tiltingMoment1", "N.m", "", V{},
                  "Moment of the axial mesh force about the drive gear's centre, about the axis normal to the line "
                  "of centres (contact at the pitch point; 0 for spur gears)"),
       [](const S& s) { return s.mesh.tiltingMoment[0]; }},
      {realOutput("mesh.tiltingMoment2", "N.m", "", V{},
                  "Moment of the axial mesh force about the driven gear's centre, about the axis normal to the line "
                  "of centres (contact at the pitch point; 0 for spur gears)"),
       [](const S& s) { return s.mesh.tiltingMoment[1]; }},
      {realOutput("mesh.transmissionError", "m", "um", V{},
                  "Transmission error along the line of action: static, F_t / K(t) with the ISO 6336 stiffness of "
                  "the pairs in contact; model.gearMotion = dynamic: the bodies' relative displacement from the "
                  "flanks just touching (negative: separated)"),
       [](const S& s) { return s.mesh.transmissionError; }},
      {realOutput("mesh.stiffness", "N/m", "", V{},
                  "Mesh stiffness of the tooth pairs in contact at this angle (ISO 6336-1 single stiffness, "
                  "time-varying along the path of contact)"),
       [](const S& s) { return s.mesh.stiffness; }},
      {realOutput("losses.bearingSideLeakage", "m3/s", "L/min", V{"inlet.p"},
                  "Oil through the four journal bearings' films, out of their ends (bearing.type = journalFilm; "
                  "a circulation within the drain volume)"),
       [](const S& s) { return s.flows.friction.bearingSideLeakage; }},
      {realOutput("bushing.gap", "m", "um", V{"inlet.p"},
                  "Lateral gap at the midpoint of the gear centres from the bushing balance (model.films = "
                  "reynolds; else clearance.lateral)"),
       [](const S& s) { return s.flows.lateralFilm.active ? s.flows.lateralFilm.bushingGap : s.pump.parameters().clearance.lateral; }},
      {realOutput("bushing.tiltX", "rad", "", V{"inlet.p"},
                  "Bushing slope dh/dx along the line of centres (model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.bushingSlopeX; }},
      {realOutput("bushing.tiltY", "rad", "", V{"inlet.p"},
                  "Bushing slope dh/dy towards the inlet (model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.bushingSlopeY; }},
      {realOutput("lateralFilm.minimumGap", "m", "um", V{"inlet.p"},
                  "Smallest lateral film height over both gear faces (model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.active ? s.flows.lateralFilm.minimumGap : s.pump.parameters().clearance.lateral; }},
      {realOutput("lateralFilm.meanGap", "m", "um", V{"inlet.p"},
                  "Mean lateral film height over both gear faces (model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.active ? s.flows.lateralFilm.meanGap : s.pump.parameters().clearance.lateral; }},
      {realOutput("toothSpace.lateralGap", "m", "um", V{"inlet.p"},
                  "Lateral film height at the leading tooth of the tracked tooth space (model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.active ? s.flows.lateralFilm.trackedGap : s.pump.parameters().clearance.lateral; }},
      {realOutput("lateralFilm.contactForce", "N", "", V{"inlet.p"},
                  "Asperity contact load on both bushings (model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.contactForce; }},
      {realOutput("lateralFilm.asperityTorque", "N.m", "", V{"inlet.p"},
                  "Asperity friction's share of the lateral and drain-interface torque at the shaft "
                  "(model.films = reynolds)"),
       [](const S& s) { return s.flows.lateralFilm.asperityTorque; }},
      {realOutput("toothSpace.tipGap", "m", "um", V{"inlet.p"},
                  "Local tip gap at the leading tip of the tracked tooth space"),
       [](const S& s) { return s.flows.gearMotion.trackedTipGap; }},
      {realOutput("performance.volumetricEfficiencyByMass", "1", "%", V{},
                  "Delivered mass over the mass the displacement takes in at inlet line density, last complete "
                  "revolution"),
       [](const S& s) { return s.means().massVolumetricEfficiency; }},
  };
  // Natural frequencies of the linearised gear dynamics (paper 001 Eq. 11-26), ascending.
  for (std::size_t i = 0; i < dynamics::kDofs; ++i)
    rows.push_back({realOutput("dynamics.naturalFrequency" + std::to_string(i + 1), "Hz", "", V{},
                               "Natural frequency " + std::to_string(i + 1) +
                                   " of the gears (6 DOF, linearised about the mean loads of the last complete "
                                   "revolution; 0 before it)"),
                    kNaturalFrequency[i]});
  if (coupling == PortCoupling::pressure) return rows;
  // At the ends of transmission lines the port pressures are outputs, solved with the port
  // flows, and what depended on a port pressure depends on that line's c and Zc.
  for (RealOutputBinding& row : rows) {
    V depends;
    for (const std::string& name : row.variable.dependsOn) {
      if (name == "inlet.p" || name == "outlet.p") {
        // The port solve evaluates the line's fluid at the port's entering temperature.
        const std::string port = name.substr(0, name.size() - 2);
        for (const char* input : {".c", ".Zc", ".T"})
          if (std::find(depends.begin(), depends.end(), port + input) == depends.end()) depends.push_back(port + input);
      } else if (std::find(depends.begin(), depends.end(), name) == depends.end()) {
        depends.push_back(name);
      }
    }
    row.variable.dependsOn = std::move(depends);
  }
  rows.insert(rows.begin(),
              {{realOutput("inlet.p", "Pa", "bar", V{"inlet.c", "inlet.Zc", "inlet.T"},
                           "Pressure at the inlet port, c + Zc m of the inlet line"),
                [](const S& s) { return s.flows.inletPortPressure; }},
               {realOutput("outlet.p", "Pa", "bar", V{"outlet.c", "outlet.Zc", "outlet.T", "inlet.T"},
                           "Pressure at the outlet port, c + Zc m of the outlet line"),
                [](const S& s) { return s.flows.outletPortPressure; }}});
  return rows;
}

std::vector<StepMeanBinding> stepMeanOutputs() {
  const auto stepMean = [](std::string name, std::string description) {
    md::Variable v = realOutput(std::move(name), "kg/s", "", V{}, std::move(description));
    v.variability = md::Variability::discrete;
    return v;
  };
  return {
      {stepMean("inlet.m_flow_step",
                "Mass flow into the pump at the inlet, mean over the last communication step (the mass that "
                "entered divided by the step): connect this to a volume or tank, which then loses exactly the "
                "mass the pump took in"),
       simulation::qInletMass, [](const S& s) { return s.flows.inletMassFlow; }},
      {stepMean("outlet.m_flow_step",
                "Mass flow out of the pump at the outlet, mean over the last communication step (the mass "
                "delivered divided by the step): connect this to a volume, which then receives exactly the "
                "mass the pump delivered"),
       simulation::qOutletMass, [](const S& s) { return s.flows.outletMassFlow; }},
  };
}

std::vector<IntegerOutputBinding> integerOutputs() {
  std::vector<IntegerOutputBinding> rows{
      {integerOutput("performance.completedRevolutions", "Revolutions completed; the performance means are valid from 1"),
       [](const S& s) { return s.means().completedRevolutions; }}};
  for (std::size_t i = 0; i < dynamics::kDofs; ++i)
    rows.push_back({integerOutput("dynamics.modeKind" + std::to_string(i + 1),
                                  "What mode " + std::to_string(i + 1) +
                                      " moves most (kinetic energy): 1 = bending of gear 1, 2 = bending of gear 2, "
                                      "3 = torsion; 0 before the first revolution"),
                    kModeKind[i]});
  return rows;
}

std::vector<GeometryBinding> geometryParameters() {
  return {
      {calculatedParameter("geometry.displacement", "m3", "cm3", "Displacement per revolution, from the TSV tables"),
       [](const G& g) { return g.derived.displacement; }},
      {calculatedParameter("geometry.tipRadius", "m", "mm", "Tip radius r_a"),
       [](const G& g) { return g.derived.tipRadius[0]; }},
      {calculatedParameter("geometry.rootRadius", "m", "mm", "Root radius r_f"),
       [](const G& g) { return g.derived.rootRadius[0]; }},
      {calculatedParameter("geometry.pitchRadius", "m", "mm", "Reference pitch radius r"),
       [](const G& g) { return g.derived.pitchRadius[0]; }},
      {calculatedParameter("geometry.baseRadius", "m", "mm", "Base radius r_b"),
       [](const G& g) { return g.derived.baseRadius[0]; }},
      {calculatedParameter("geometry.centreDistance", "m", "mm", "Centre distance a"),
       [](const G& g) { return g.derived.centreDistance; }},
      {calculatedParameter("geometry.basePitch", "m", "mm", "Transverse base pitch p_b"),
       [](const G& g) { return g.derived.basePitch; }},
      {calculatedParameter("geometry.workingPitchRadius", "m", "mm", "Working pitch radius r_w"),
       [](const G& g) { return g.derived.workingPitchRadius[0]; }},
      {calculatedParameter("geometry.workingPressureAngle", "rad", "deg", "Working pressure angle alpha_w"),
       [](const G& g) { return g.derived.workingPressureAngle; }},
      {calculatedParameter("geometry.contactRatio", "1", "", "Transverse contact ratio eps_alpha"),
       [](const G& g) { return g.derived.contactRatio; }},
      {calculatedParameter("geometry.overlapRatio", "1", "", "Overlap ratio eps_beta (helical)"),
       [](const G& g) { return g.derived.overlapRatio; }},
      {calculatedParameter("geometry.tipLandThickness", "m", "mm", "Arc length of the tooth tip land"),
       [](const G& g) { return g.derived.tipLandThickness[0]; }},
  };
}

}  // namespace gp::models::egp
