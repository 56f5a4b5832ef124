// The ExternalGearPump FMU's inputs and outputs as binding rows: each row is the variable
// as described (name, unit, dependencies) and the accessor that reads or computes it, so
// the description and the values can never disagree and the model finds every value by
// the row's value reference, never by name.
#pragma once

#include <span>
#include <vector>

#include "model_description/model_info.hpp"
#include "pump/external_gear_pump.hpp"

namespace gp::models::egp {

// Where the outputs are evaluated: the pump, and the state vector, shaft angle and inputs
// of one point of the trajectory (the current one, or one extrapolated from it), with the
// network's flows there.
struct OutputSources {
  const pump::ExternalGearPump& pump;
  std::span<const double> state;
  double shaftAngle = 0;
  const pump::PumpInputs& inputs;
  const pump::NetworkFlows& flows;
  const pump::dynamics::MeshLoad& mesh;  // of these flows at this angle (ExternalGearPump::meshLoadAt)
  const pump::RevolutionMeans& means() const { return pump.revolutionMeans(); }
  double pressure(int volume) const { return state[static_cast<std::size_t>(pump.layout().pressureIndex(volume))]; }
  double temperature(int volume) const { return pump.temperatureIn(state, volume, inputs); }
};

struct RealOutputBinding {
  md::Variable variable;
  double (*value)(const OutputSources&);
};
struct IntegerOutputBinding {
  md::Variable variable;
  int (*value)(const OutputSources&);
};
// A port's mass flow as its mean over the last communication step (delivered mass / step,
// from the pump's own quadrature): a discrete output, set by fmi2DoStep only (the value to
// connect to a volume, which then receives exactly the mass the pump delivered; the
// instantaneous flow, sampled, misses the ripple between the points). Before the first
// step: the instantaneous flow.
struct StepMeanBinding {
  md::Variable variable;
  std::size_t quadrature;  // simulation::Quadrature of the flow
  double (*initial)(const OutputSources&);
};
// A calculated parameter from the preprocessed geometry.
struct GeometryBinding {
  md::Variable variable;
  double (*value)(const pump::PumpGeometry&);
};
// A Real input, the field of the pump's inputs it sets and of their rates (FMI input
// derivatives) its derivative sets.
struct InputBinding {
  md::Variable variable;
  double& (*field)(pump::PumpInputs&);
  double& (*rate)(pump::PumpInputRates&);
};

// How the ports meet the circuit: at the pressure it imposes (inputs inlet.p, outlet.p;
// the ExternalGearPump FMU) or as the ends of transmission lines (inputs inlet.c,
// inlet.Zc, outlet.c, outlet.Zc and outputs inlet.p, outlet.p; ExternalGearPumpTLM).
enum class PortCoupling { pressure, transmissionLine };

std::vector<InputBinding> inputs(PortCoupling coupling = PortCoupling::pressure);
std::vector<RealOutputBinding> realOutputs(PortCoupling coupling = PortCoupling::pressure);
std::vector<IntegerOutputBinding> integerOutputs();
std::vector<StepMeanBinding> stepMeanOutputs();
std::vector<GeometryBinding> geometryParameters();

}  // namespace gp::models::egp
