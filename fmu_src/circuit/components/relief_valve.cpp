#include "circuit/components/relief_valve.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "circuit/components/smooth_ramp.hpp"
#include "circuit/runtime/circuit_variables.hpp"
#include "model_description/xml_writer.hpp"
#include "models/variable_builders.hpp"

namespace gp::circuit {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

TwoPortInputs portInputs(Values u) { return {u[0], u[1], u[2], u[3]}; }
}  // namespace

ReliefValveComponent::ReliefValveComponent(const ParameterReader& p) : fluid_(fluidModel(p)) {
  PoppetParameters& q = poppet_;
  q.seatDiameter = p.real("seat.diameter");
  q.halfAngle = p.real("seat.halfAngle");
  q.crackingPressure = p.real("crackingPressure");
  q.springStiffness = p.real("spring.stiffness");
  q.mass = p.real("poppet.mass");
  q.damping = p.real("poppet.damping");
  q.maximumStroke = p.real("stroke.max");
  q.flowForceFactor = p.real("flowForceFactor");
  q.leakageArea = p.real("leakageArea");
  q.stopStiffness = p.real("stop.stiffness");
  q.stopDamping = p.real("stop.damping");
  seatArea_ = std::numbers::pi * q.seatDiameter * q.seatDiameter / 4.0;
  preload_ = q.crackingPressure * seatArea_;
  areaPerStroke_ = std::numbers::pi * q.seatDiameter * std::sin(q.halfAngle);
  opening_ = {0.0, 2.0 * q.maximumStroke * std::sin(q.halfAngle), p.real("dischargeCoefficient"),
              p.real("criticalReynolds")};
}

TwoPortFlow ReliefValveComponent::flow(double x, const TwoPortInputs& u) const {
  OpeningGeometry g = opening_;
  g.area = poppet_.leakageArea + areaPerStroke_ * smoothRamp(x, kSmoothing);
  return openingFlow(fluid_, u, g);
}

double ReliefValveComponent::force(double x, double v, const TwoPortInputs& u) const {
  const PoppetParameters& q = poppet_;
  const double dp = u.inletPressure - u.outletPressure;
  const double jet = q.flowForceFactor * 2.0 * opening_.dischargeCoefficient * areaPerStroke_ *
                     smoothRamp(x, kSmoothing) * std::max(dp, 0.0) * std::cos(q.halfAngle);
  // A stop pushes back with stiffness and damping on its penetration, never pulls.
  const auto stop = [&](double penetration, double rate) {
    const double f = q.stopStiffness * smoothRamp(penetration, kSmoothing) +
                     q.stopDamping * smoothRampSlope(penetration, kSmoothing) * rate;
    return std::max(f, 0.0);
  };
  const double seat = stop(-x, -v);
  const double top = stop(x - q.maximumStroke, v);
  return dp * seatArea_ - (preload_ + q.springStiffness * x) - q.damping * v - jet + seat - top;
}

double ReliefValveComponent::equilibriumStroke(const TwoPortInputs& u) const {
  // force(x, 0) falls strictly with x (spring, jet and stops all resist opening more the
  // further it is open): bisection on a bracket widened until it holds the root.
  double lo = -poppet_.maximumStroke, hi = 2.0 * poppet_.maximumStroke;
  for (int i = 0; i < 60 && force(lo, 0.0, u) < 0.0; ++i) lo *= 2.0;
  for (int i = 0; i < 60 && force(hi, 0.0, u) > 0.0; ++i) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (force(mid, 0.0, u) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void ReliefValveComponent::initialState(Values u, Out x0) const {
  x0[0] = equilibriumStroke(portInputs(u));
  x0[1] = 0.0;
}

void ReliefValveComponent::rates(double, Values x, Values u, Out xdot) const {
  xdot[0] = x[1];
  xdot[1] = force(x[0], x[1], portInputs(u)) / poppet_.mass;
}

void ReliefValveComponent::outputs(double, Values x, Values, Values u, Out y) const {
  const TwoPortFlow f = flow(x[0], portInputs(u));
  y[0] = f.massFlow;
  y[1] = f.volumeFlow;
  y[2] = x[0];
  y[3] = x[1];
}

void ReliefValveComponent::calculatedParameters(Out values) const {
  const PoppetParameters& q = poppet_;
  // pressureGain: d m / d dp of the static characteristic at dp -> p_crack from above, with
  // the turbulent law (the transition pressure is far below p_crack): x = (dp - p_crack) A_s
  // / (k + f 2 C_d pi d sin(alpha) cos(alpha) dp), m = C_d (pi d sin(alpha) x + A_leak)
  // sqrt(2 rho dp). The fluid at the inlet at p_ref + p_crack, 50 degC, outlet at p_ref.
  const double pc = q.crackingPressure;
  const double rho = fluid_.at(fluid_.parameters().referencePressure + pc, kDefaultTemperature).density;
  const double cd = opening_.dischargeCoefficient;
  const double jetStiffness = q.flowForceFactor * 2.0 * cd * areaPerStroke_ * std::cos(q.halfAngle) * pc;
  const double strokeGain = seatArea_ / (q.springStiffness + jetStiffness);
  const double root = std::sqrt(2.0 * rho * pc);
  values[0] = cd * areaPerStroke_ * root * strokeGain + cd * q.leakageArea * rho / root;
  values[1] = std::sqrt(q.springStiffness / q.mass) / (2.0 * std::numbers::pi);
}

solvers::IntegratorOptions ReliefValveComponent::integratorOptions() const {
  solvers::IntegratorOptions o;
  o.relativeTolerance = 1e-7;
  // 1 pm and the speed of 1 pm at the natural frequency (or 1 nm/s for a slow poppet): the
  // flow grows by C_d pi d sin(alpha) sqrt(2 rho dp) = 450 kg/s per m of stroke at 100 bar,
  // so the nearly seated valve's flow and the mass it passes over a step (m_flow_step) are
  // right to 1e-7 from the lift-off on (with 1 nm: 1e-4 in the first 0.1 ms after cracking).
  const double omega = std::sqrt(poppet_.springStiffness / poppet_.mass);
  o.absoluteTolerances = {1e-12, std::min(1e-12 * omega, 1e-9)};
  return o;
}

ComponentType reliefValveType() {
  using models::calculatedParameter;
  using models::realOutput;
  using models::realParameter;
  ComponentType type;
  md::ModelInfo& info = type.info;
  info = componentInfo("ReliefValve",
                       "Direct-acting poppet relief valve, conical seat: poppet mass, spring with the preload of "
                       "the cracking pressure, viscous damping, steady flow force, stiff smooth end stops; "
                       "orifice law through the seat opening pi d x sin(alpha).");
  info.defaultExperiment = {0.0, 0.1, 1e-6, 1e-5};
  auto& vars = info.variables;
  for (const md::Variable& v : twoPortInputs()) vars.push_back(v);
  for (const md::Variable& v : twoPortOutputs()) vars.push_back(v);
  vars.push_back(realOutput("stroke", "m", "mm", {}, "Poppet stroke x (0 seated, stroke.max fully open)"));
  vars.push_back(realOutput("velocity", "m/s", "", {}, "Poppet velocity dx/dt (positive opening)"));
  vars.push_back(realParameter("seat.diameter", 6e-3, "m", "mm", {1e-4, 0.2}, "Seat diameter d (seat area pi d^2/4)"));
  vars.push_back(realParameter("seat.halfAngle", 45 * kDeg, "rad", "deg", {5 * kDeg, 85 * kDeg},
                               "Half cone angle alpha of the poppet"));
  vars.push_back(realParameter("crackingPressure", 100e5, "Pa", "bar", {1e3, 1e9},
                               "Pressure difference at which the valve cracks: spring preload p_crack pi d^2/4"));
  vars.push_back(realParameter("spring.stiffness", 1e5, "N/m", "", {1.0, 1e9}, "Spring stiffness k"));
  vars.push_back(realParameter("poppet.mass", 0.01, "kg", "", {1e-5, 10.0},
                               "Moving mass m_p (poppet plus a third of the spring)"));
  vars.push_back(realParameter("poppet.damping", 10.0, "N.s/m", "", {0.0, 1e6}, "Viscous damping coefficient c"));
  vars.push_back(realParameter("stroke.max", 1.5e-3, "m", "mm", {1e-5, 0.1}, "Full stroke x_max (upper stop; at least 100 smoothing widths)"));
  vars.push_back(realParameter("flowForceFactor", 1.0, "1", "", {0.0, 2.0},
                               "Factor on the steady flow force 2 C_d A(x) dp cos(alpha) (0 = none, 1 = Merritt)"));
  vars.push_back(realParameter("leakageArea", 1e-10, "m2", "mm2", {0.0, 1e-4},
                               "Flow area of the seated valve (leakage)"));
  vars.push_back(realParameter("stop.stiffness", 1e8, "N/m", "", {1e3, 1e12},
                               "Contact stiffness of the seat and of the full-stroke stop"));
  vars.push_back(realParameter("stop.damping", 2000.0, "N.s/m", "", {0.0, 1e8},
                               "Contact damping of the stops (2000: critical for the default mass and stiffness)"));
  vars.push_back(realParameter("dischargeCoefficient", 0.7, "1", "", {0.1, 1.0}, "Discharge coefficient C_d"));
  vars.push_back(realParameter("criticalReynolds", 1000.0, "1", "", {1.0, 1e4},
                               "Reynolds number of the laminar-turbulent transition"));
  appendFluidParameters(vars);
  vars.push_back(calculatedParameter("pressureGain", "kg/(s.Pa)", "",
                                     "d m_flow / d dp of the static characteristic just above cracking"));
  vars.push_back(calculatedParameter("naturalFrequency", "Hz", "", "sqrt(k / m_p) / (2 pi) of the poppet"));
  info.assignValueReferences();
  type.inputs = twoPortInputNames();
  type.outputs = {"m_flow", "V_flow", "stroke", "velocity"};
  type.stepMeans = {"m_flow"};
  type.calculatedParameters = {"pressureGain", "naturalFrequency"};
  type.build = [](const ParameterReader& p) { return std::make_unique<ReliefValveComponent>(p); };
  return type;
}

}  // namespace gp::circuit
