// The HydraulicLine FMU's model: a TransmissionLine (transmission_line.hpp) bound to the
// variable table, written against gp::fmi2::Model directly: the line is a delay element
// with a history, not an ODE, so the circuit runtime's ComponentModel (CVODES, immutable
// components) does not fit it.
// - doStep: the line advanced by the step (refused when longer than the delay);
// - outputDerivatives: the characteristics' rates from the history (exact: what the line
//   will do over the next step is known from it), the port relations' inputs from their ramps;
// - b.m_flow_step: the mass delivered at b over the last step / h (the line's own integral,
//   so m changes by the integral of a.m_flow minus h b.m_flow_step), written by doStep only
//   (b.m_flow before the first step), output derivative 0;
// - FMU state: the line's time, characteristics, mass gained and history, bitwise (the
//   step mean is a value of the store, which the layer saves).
#pragma once

#include <memory>

#include "circuit/line/transmission_line.hpp"
#include "fmi2/model.hpp"

namespace gp::circuit {

class HydraulicLineModel final : public fmi2::Model {
 public:
  explicit HydraulicLineModel(const fmi2::ModelContext& context);

  void calculateParameters(fmi2::ValueStore& values) override;
  void exitInitialization(fmi2::ValueStore& values, double startTime) override;
  void updateOutputs(fmi2::ValueStore& values) override;
  void doStep(fmi2::ValueStore& values, const fmi2::InputDerivatives& derivatives, double currentTime,
              double stepSize) override;
  void outputDerivatives(const fmi2::ValueStore& values, const fmi2::InputDerivatives& derivatives,
                         std::vector<double>& out) override;
  void saveState(fmi2::StateWriter& out) override;
  void loadState(fmi2::StateReader& in, const fmi2::ValueStore& values, double startTime) override;

 private:
  std::unique_ptr<TransmissionLine> build(const fmi2::ValueStore& values, double startTime) const;
  LineInputs inputs(const fmi2::ValueStore& values) const;
  void writeOutputs(fmi2::ValueStore& values, const TransmissionLine& line, const LineInputs& u) const;

  md::ModelInfo info_;
  // Real value references.
  unsigned massFlowA_ = 0, pressureB_ = 0;
  unsigned cA_ = 0, zcA_ = 0, pA_ = 0, cB_ = 0, massFlowB_ = 0, massFlowBStep_ = 0, mass_ = 0;
  unsigned waveSpeed_ = 0, zc_ = 0, delay_ = 0;
  std::unique_ptr<TransmissionLine> line_;
};

}  // namespace gp::circuit
