// The boundary conditions a circuit imposes on a pump of any kind (shaft speed, port
// pressures and entering temperatures) and how they change over one communication step.
#pragma once

namespace gp::simulation {

// SI units, absolute pressures.
//
// A port either sees the pressure the circuit imposes (impedance 0: the pressure field is
// the port pressure) or is one end of a transmission line (TLM, Krus et al. 1990; the
// ExternalGearPumpTLM FMU): the pressure field is then the line's wave variable c and the
// port pressure follows from the line's characteristic p = c + Z_c m, m the mass flow
// into the line, solved with the port flow at every evaluation (Ports::linePressure).
struct PumpInputs {
  double shaftSpeed = 209.43951023931953;  // rad/s (2000 rpm)
  double inletPressure = 1.0e5;            // Pa; with a line impedance: the wave variable c
  double outletPressure = 101.0e5;
  double inletTemperature = 323.15;
  double outletTemperature = 323.15;
  double inletImpedance = 0;   // Pa s/kg, Z_c of the line's mass flow (a / A); 0 = no line
  double outletImpedance = 0;
  bool transmissionLines() const { return inletImpedance != 0 || outletImpedance != 0; }
  bool operator==(const PumpInputs&) const = default;
};

// How the inputs change over one communication step (FMI input derivatives, FMI 2.0 sec.
// 4.2.1): per second; the speed's rate is the shaft's angular acceleration, rad/s2.
struct PumpInputRates {
  double shaftAcceleration = 0;
  double inletPressure = 0;
  double outletPressure = 0;
  double inletTemperature = 0;
  double outletTemperature = 0;
  double inletImpedance = 0;
  double outletImpedance = 0;
  bool any() const {
    return shaftAcceleration != 0 || inletPressure != 0 || outletPressure != 0 || inletTemperature != 0 ||
           outletTemperature != 0 || inletImpedance != 0 || outletImpedance != 0;
  }
  bool operator==(const PumpInputRates&) const = default;
};

// The inputs dt after the point where they are u and change at rates r.
PumpInputs rampedInputs(const PumpInputs& u, const PumpInputRates& r, double dt);

// Where the shaft turns by `delta` (rad, signed) from a point where it turns at `speed` and
// accelerates at `acceleration`: the smallest non-negative solution of
// speed t + acceleration t^2 / 2 = delta, or -1 when the shaft never gets there.
double timeToTurn(double delta, double speed, double acceleration);

}  // namespace gp::simulation
