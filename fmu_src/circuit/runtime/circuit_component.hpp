// A circuit component as a small ODE, the part of an FMU that knows physics and nothing of
// FMI: ComponentModel (component_model.hpp) binds it to a variable table and integrates it.
//
//   x' = f(t, x, u)      stateCount() states (0: a static component)
//   q' = g(t, x, u)      quadratureCount() quadratures (integrals of the state, e.g. a
//                        valve's passed mass), integrated by CVODES beside the states
//   y  = h(t, x, q, u)   the Real outputs
//
// The last inputIntegralCount() states are input integrals: their rates depend on the
// inputs only, x_k' = g_k(u) (e.g. a node's mass, the integral of its net inflow). They are
// not integrated by CVODES but exactly, by 3-point Gauss-Legendre over the ramped inputs
// (exact for rates polynomial of degree <= 5 in time, so for any rate linear in the inputs),
// also inside the right-hand side, where they are seen at the time of the evaluation. A
// component of input integrals only needs no integrator at all.
//
// Step means: the outputs ComponentType::stepMeans names (flows that a circuit connects into
// a volume or a tank) are also reported as their mean over each communication step, the
// output "<name>_step" = (mass passed in [t_k - h, t_k]) / h. The runtime integrates them:
// as CVODES quadratures of y beside the states (error-controlled with the quadrature
// tolerances of integratorOptions()), or, without ODE states, by adaptive Gauss-Kronrod
// over the ramped inputs (step_quadrature.hpp). Inside a step the runtime knows the states
// and the input integrals but not the quadratures q: an output with a step mean must not
// depend on q (the runtime passes NaN for them there and refuses a non-finite result).
//
// u are the Real inputs and y the Real outputs, each in the order ComponentType lists them;
// the component is built once per parameter set (its constructor reads and validates the
// parameters) and is immutable afterwards, so every evaluation is a pure function.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "circuit/runtime/parameter_reader.hpp"
#include "model_description/model_info.hpp"
#include "solvers/stiff_integrator.hpp"

namespace gp::circuit {

using Values = std::span<const double>;
using Out = std::span<double>;

class CircuitComponent {
 public:
  virtual ~CircuitComponent() = default;

  virtual std::size_t stateCount() const = 0;
  virtual std::size_t quadratureCount() const { return 0; }
  // The last inputIntegralCount() of the states are input integrals (see above); rates()
  // writes their rates as well (the output derivatives use them), inputIntegralRates() alone.
  virtual std::size_t inputIntegralCount() const { return 0; }
  virtual void inputIntegralRates(Values /*u*/, Out /*rates*/) const {}
  // x at the start for the inputs there (a static equilibrium, a start value parameter).
  virtual void initialState(Values /*u*/, Out /*x0*/) const {}
  virtual void rates(double /*t*/, Values /*x*/, Values /*u*/, Out /*xdot*/) const {}
  virtual void quadratureRates(double /*t*/, Values /*x*/, Values /*u*/, Out /*qdot*/) const {}
  virtual void outputs(double t, Values x, Values q, Values u, Out y) const = 0;
  // The calculated parameters, in ComponentType::calculatedParameters order.
  virtual void calculatedParameters(Out /*values*/) const {}
  // Tolerances and limits of CVODES for the states (stateCount() > 0 only).
  virtual solvers::IntegratorOptions integratorOptions() const { return {}; }
  // An analytic d(xdot)/dx; without one CVODES takes difference quotients (fine for 1-3 states).
  virtual bool hasJacobian() const { return false; }
  virtual void jacobian(double /*t*/, Values /*x*/, Values /*u*/, solvers::JacobianView /*J*/) const {}
};

// Everything an FMU of one component needs: its table and how to build it.
struct ComponentType {
  md::ModelInfo info;  // value references assigned
  std::vector<std::string> inputs;                // every Real input, in the order of u
  std::vector<std::string> outputs;               // every Real output, in the order of y
  std::vector<std::string> calculatedParameters;  // every calculated parameter
  // Outputs (of `outputs`) reported also as their step mean "<name>_step", a row of the table
  // made by stepMeanOutput() (circuit_variables.hpp); the runtime does the rest.
  std::vector<std::string> stepMeans;
  // Reads and validates the parameters (fmi2::ModelError naming the variable otherwise).
  std::function<std::unique_ptr<CircuitComponent>(const ParameterReader&)> build;
};

}  // namespace gp::circuit
