// Fluid network stage of the right-hand side (paper 002 Sec. 2.1, isothermal form): the
// tooth-space volumes (TSVs) of both gears and the inlet and outlet port chambers as
// control volumes, joined by orifices (TSV openings, relief grooves, port connections)
// and Couette-Poiseuille gaps (tooth tip, lateral, drain). Gives dp/dt of every volume
// (paper 000 Eq. 3.1 = paper 002 Eq. 1 without its temperature term) and the port flows
// and shaft torque.
#pragma once

#include <span>
#include <vector>

#include "pump/fluid/fluid_properties.hpp"
#include "pump/pump_parameters.hpp"
#include "pump/tooth_space_kinematics.hpp"
#include "solvers/stiff_integrator.hpp"

namespace gp::pump {

// Where each control volume sits in the pressure block of the state vector.
struct NetworkLayout {
  int teeth1 = 0;
  int teeth2 = 0;
  int toothSpace(int gear, int i) const { return gear == 0 ? i : teeth1 + i; }
  int inletChamber() const { return teeth1 + teeth2; }
  int outletChamber() const { return teeth1 + teeth2 + 1; }
  int size() const { return teeth1 + teeth2 + 2; }
};

// Everything one evaluation yields besides dp/dt: port flows, torque and its breakdown.
struct NetworkFlows {
  double inletMassFlow = 0;    // kg/s from the inlet line into the pump
  double outletMassFlow = 0;   // kg/s from the pump into the outlet line
  double inletVolumeFlow = 0;  // m3/s, at the inlet line's density
  double outletVolumeFlow = 0; // m3/s, at the outlet chamber's density
  double pressureTorque = 0;   // N.m the drive supplies against the TSV pressures
  double tipShearTorque = 0;   // N.m viscous shear on the tooth tips (both gears, at the drive)
  double lateralShearTorque = 0;  // N.m viscous shear on the lateral faces
  double shaftTorque = 0;      // N.m total
  double tipLeakage = 0;       // m3/s summed backward flow over all tooth tips
  double lateralLeakage = 0;   // m3/s summed backward flow across all lateral tooth faces
  double drainLeakage = 0;     // m3/s from all TSVs through the lateral gaps to the shafts
  // Cross-check of pressureTorque by virtual work, -sum p dV/dtheta (exact for rigid gears).
  double virtualWorkPressureTorque = 0;
};

class FluidNetwork {
 public:
  FluidNetwork(const ExternalGearPumpParameters& parameters, const PumpGeometry& geometry,
               const ToothSpaceKinematics& kinematics);

  const NetworkLayout& layout() const { return layout_; }
  // dp/dt of every control volume and the flows at shaft angle theta (rad). With a
  // jacobian, also d(dp/dt)/dp from the conductance of every connection and the pressure
  // dependence of K/rho (column-major n x n, zeroed by the caller). Density and viscosity
  // changes of the flows are left out: Newton needs an approximate Jacobian only.
  // Either part may be skipped, as the integrator asks for them separately: an empty
  // pressureRates skips the balances (port flows, torque and leakages are still computed);
  // withOutputs = false skips the torque and the leakage sums (port flows are computed).
  void evaluate(double shaftAngle, const PumpInputs& inputs, std::span<const double> pressures,
                std::span<double> pressureRates, NetworkFlows& flows,
                solvers::JacobianView* jacobian = nullptr, bool withOutputs = true) const;
  // A plausible start: port chambers at the port pressures, TSVs at the pressure of the
  // side they are open to, ramping linearly across the sealed arc.
  std::vector<double> initialPressures(double shaftAngle, const PumpInputs& inputs) const;

 private:
  double transitionPressure(double area, double rhoMean, double nuMean) const;

  const ExternalGearPumpParameters& parameters_;
  const PumpGeometry& geometry_;
  const ToothSpaceKinematics& kinematics_;
  FluidModel fluid_;
  NetworkLayout layout_;
  double inletPortArea_ = 0;
  double outletPortArea_ = 0;
  // Polar second moment of the solid lateral face of each gear (for the viscous face torque).
  std::array<double, 2> lateralFaceInertia_{};
  // Geometric part of the drain conductance of one TSV through both lateral gaps:
  // 2 (2 pi / z) h^3 / (12 ln(r_f / r_s)); multiply by rho / mu.
  std::array<double, 2> drainFactor_{};
  // Scratch per evaluation, sized once: no allocation in the right-hand side.
  mutable std::vector<FluidState> state_;
  mutable std::vector<FluidState> outputStates_;  // for outputs without balances, see evaluate
  mutable std::vector<ToothSpaceSample> samples_;
  mutable std::vector<double> cachedPressures_;  // the pressures state_ was computed for
  mutable double cachedAngle_ = 0;               // the shaft angle samples_ was computed for
  mutable double cachedTemperature_ = 0;
  mutable bool samplesValid_ = false;
  mutable bool statesValid_ = false;
  mutable std::array<FluidState, 2> lineStates_{};  // inlet and outlet line
  mutable std::array<double, 2> cachedLinePressures_{};
  mutable double cachedLineTemperature_ = 0;
  mutable bool linesValid_ = false;
};

}  // namespace gp::pump
