#include "circuit/line/hydraulic_line_model.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "circuit/line/hydraulic_line_variables.hpp"
#include "circuit/runtime/parameter_reader.hpp"

namespace gp::circuit {
namespace {

using fmi2::ModelError;
using fmi2::ValueStore;

// 1: the line's numbers (TransmissionLine::serialize), counted.
constexpr std::uint32_t kModelStateVersion = 1;

unsigned vrOf(const md::ModelInfo& info, const std::string& name) {
  return info.variables.at(info.indexOf(name).value()).valueReference;
}

}  // namespace

HydraulicLineModel::HydraulicLineModel(const fmi2::ModelContext&) : info_(hydraulicLineInfo()) {
  massFlowA_ = vrOf(info_, "a.m_flow");
  pressureB_ = vrOf(info_, "b.p");
  cA_ = vrOf(info_, "a.c");
  zcA_ = vrOf(info_, "a.Zc");
  pA_ = vrOf(info_, "a.p");
  cB_ = vrOf(info_, "b.c");
  massFlowB_ = vrOf(info_, "b.m_flow");
  massFlowBStep_ = vrOf(info_, "b.m_flow_step");
  mass_ = vrOf(info_, "m");
  waveSpeed_ = vrOf(info_, "waveSpeed");
  zc_ = vrOf(info_, "Zc");
  delay_ = vrOf(info_, "delay");
}

std::unique_ptr<TransmissionLine> HydraulicLineModel::build(const ValueStore& values, double startTime) const {
  const LineParameters p = readLineParameters(ParameterReader(info_, values));
  try {
    return std::make_unique<TransmissionLine>(p, startTime);
  } catch (const std::invalid_argument& e) {
    throw ModelError(std::string("invalid line parameters: ") + e.what());
  }
}

LineInputs HydraulicLineModel::inputs(const ValueStore& values) const {
  return {values.reals[massFlowA_], values.reals[pressureB_]};
}

void HydraulicLineModel::writeOutputs(ValueStore& values, const TransmissionLine& line, const LineInputs& u) const {
  const LineProperties& r = line.properties();
  values.reals[waveSpeed_] = r.waveSpeed;
  values.reals[zc_] = r.impedance;
  values.reals[delay_] = r.delay;
  values.reals[cA_] = line.characteristics().a;
  values.reals[zcA_] = r.impedance;
  values.reals[pA_] = line.pressureA(u.massFlowA);
  values.reals[cB_] = line.characteristics().b;
  values.reals[massFlowB_] = -line.massFlowIntoLineB(u.pressureB);
  values.reals[mass_] = line.storedMass();
}

void HydraulicLineModel::calculateParameters(ValueStore& values) {
  // Initialization mode: the line as it will start, built for the occasion.
  const std::unique_ptr<TransmissionLine> line = build(values, 0.0);
  writeOutputs(values, *line, inputs(values));
  values.reals[massFlowBStep_] = values.reals[massFlowB_];  // before the first step: the instantaneous flow
}

void HydraulicLineModel::exitInitialization(ValueStore& values, double startTime) {
  line_ = build(values, startTime);
  writeOutputs(values, *line_, inputs(values));
  values.reals[massFlowBStep_] = values.reals[massFlowB_];
}

void HydraulicLineModel::updateOutputs(ValueStore& values) {
  if (line_) writeOutputs(values, *line_, inputs(values));
}

void HydraulicLineModel::doStep(ValueStore& values, const fmi2::InputDerivatives& derivatives, double currentTime,
                                double stepSize) {
  if (!line_) throw ModelError("HydraulicLine is not initialized");
  const LineInputs u = inputs(values);
  const LineInputs rates{derivatives[massFlowA_], derivatives[pressureB_]};
  StepMasses masses;
  try {
    masses = line_->advance(currentTime, stepSize, u, rates);
  } catch (const std::invalid_argument& e) {
    throw ModelError(e.what());
  }
  values.reals[massFlowBStep_] = -masses.intoB / stepSize;
  // The outputs at the step's end, with the inputs at the end of their ramps (the layer's).
  writeOutputs(values, *line_,
               {u.massFlowA + rates.massFlowA * stepSize, u.pressureB + rates.pressureB * stepSize});
}

void HydraulicLineModel::outputDerivatives(const ValueStore& values, const fmi2::InputDerivatives& derivatives,
                                           std::vector<double>& out) {
  if (!line_) throw ModelError("HydraulicLine is not initialized");
  const LineInputs u = inputs(values);
  const LineCharacteristics dc = line_->characteristicRates(u);
  const double Zc = line_->properties().impedance;
  out[cA_] = dc.a;
  out[zcA_] = 0.0;
  out[pA_] = dc.a + Zc * derivatives[massFlowA_];
  out[cB_] = dc.b;
  out[massFlowB_] = (dc.b - derivatives[pressureB_]) / Zc;
  out[massFlowBStep_] = 0.0;  // piecewise constant: it moves at steps only
  out[mass_] = u.massFlowA + line_->massFlowIntoLineB(u.pressureB);
}

void HydraulicLineModel::saveState(fmi2::StateWriter& out) {
  if (!line_) throw ModelError("HydraulicLine is not initialized: no state to save");
  out.u32(kModelStateVersion);
  const std::vector<double> state = line_->serialize();
  out.u64(state.size());
  for (const double x : state) out.f64(x);
}

void HydraulicLineModel::loadState(fmi2::StateReader& in, const ValueStore& values, double startTime) {
  const std::uint32_t version = in.u32();
  if (version != kModelStateVersion)
    in.fail("model state version " + std::to_string(version) + ", this FMU reads " +
            std::to_string(kModelStateVersion));
  const std::uint64_t count = in.u64();
  // 8 bytes per number: a count beyond what is left is damage (refused before allocating).
  if (count > in.remaining() / 8) in.fail("a line state of " + std::to_string(count) + " numbers");
  std::vector<double> state(static_cast<std::size_t>(count));
  for (double& x : state) x = in.f64();
  in.expectEnd();
  // A fresh model builds its line from the state's parameters first; nothing is kept until
  // everything has been read and accepted.
  std::unique_ptr<TransmissionLine> line = build(values, startTime);
  try {
    line->restore(state);
  } catch (const std::invalid_argument& e) {
    in.fail(std::string("the FMU state does not fit this line: ") + e.what());
  }
  line_ = std::move(line);
}

}  // namespace gp::circuit
