// The model class of the ExternalGearPump and ExternalGearPumpTLM FMUs: binds the variable
// table to the pump model. The FMI layer (fmu_src/fmi2) drives this class; it never sees an
// FMI call. The two FMUs differ only in their port inputs (PortCoupling).
//
// Co-simulation capabilities on the model side (FMI 2.0 sec. 4.2.1, 2.1.8):
// - input derivatives: shaft.speed ramps (the angle is the integral of the ramped speed),
//   the port pressures and temperatures ramp inside the right-hand side;
// - output derivatives: central differences of the outputs at the state extrapolated along
//   its own rates, the angle along the speed and the inputs along their ramps (the angle
//   and tooth-space position rates exactly: the shaft speed);
// - FMU state: the pump snapshot (state vector, quadratures, time, angle, revolution
//   tracker, the last step's inputs) and the warned-once flags; taking it restarts CVODES.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <cstdint>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "fmi2/model.hpp"
#include "model_description/xml_writer.hpp"
#include "models/external_gear_pump_model.hpp"
#include "models/external_gear_pump_outputs.hpp"
#include "models/external_gear_pump_state.hpp"
#include "models/external_gear_pump_variables.hpp"
#include "pump/external_gear_pump.hpp"

namespace gp::models::egp {
namespace {

using fmi2::ModelError;
using fmi2::StepDiscarded;
using fmi2::ValueStore;

// 2: the revolution means gained the mass-based volumetric efficiency.
// 3: the step's inputs gained the port line impedances (ExternalGearPumpTLM).
constexpr std::uint32_t kModelStateVersion = 3;

class ExternalGearPumpModel final : public fmi2::Model {
 public:
  ExternalGearPumpModel(fmi2::ModelContext context, PortCoupling coupling)
      : context_(std::move(context)), info_(describe(coupling)), reals_(realParameters()),
        integers_(integerParameters()), booleans_(booleanParameters()), strings_(stringParameters()),
        inputs_(inputs(coupling)), realOutputs_(realOutputs(coupling)), integerOutputs_(integerOutputs()),
        stepMeans_(stepMeanOutputs()),
        geometryRows_(geometryParameters()) {
    // The binding rows come from fresh tables: give them the value references of the
    // described one, once; from here on every value is found by its row.
    std::unordered_map<std::string, unsigned> byName;
    for (const md::Variable& v : info_.variables) byName.emplace(v.name, v.valueReference);
    const auto assign = [&](md::Variable& v) {
      const auto it = byName.find(v.name);
      if (it == byName.end()) throw std::logic_error("no variable " + v.name + " in the description");
      v.valueReference = it->second;
    };
    for (auto& b : reals_) assign(b.variable);
    for (auto& b : integers_) assign(b.variable);
    for (auto& b : booleans_) assign(b.variable);
    for (auto& b : strings_) assign(b.variable);
    for (auto& b : inputs_) assign(b.variable);
    for (auto& b : realOutputs_) assign(b.variable);
    for (auto& b : integerOutputs_) assign(b.variable);
    for (auto& b : stepMeans_) assign(b.variable);
    for (auto& b : geometryRows_) assign(b.variable);
    shaftAngleVr_ = byName.at("shaft.angle");
    toothSpaceAngleVr_ = byName.at("toothSpace.psi");
  }

  void calculateParameters(ValueStore& values) override {
    const pump::ExternalGearPumpParameters p = readParameters(values);
    writeGeometry(values, geometryOf(p));
    // The outputs at the initial state too: a master may read them in Initialization Mode
    // (FMI 2.0 sec. 3.2.3), as fmumaster cosim does to exchange the connected values before
    // the first step. The pump built for that is rebuilt only when a parameter changed (a
    // master sets inputs and reads outputs many times here), and replaced by a fresh one at
    // exitInitialization, so what follows never depends on whether outputs were read here.
    std::vector<double> key;
    for (const auto& b : reals_) key.push_back(values.reals.at(b.variable.valueReference));
    for (const auto& b : integers_) key.push_back(values.integers.at(b.variable.valueReference));
    for (const auto& b : booleans_) key.push_back(values.booleans.at(b.variable.valueReference));
    std::vector<std::string> strings;
    for (const auto& b : strings_) strings.push_back(values.strings.at(b.variable.valueReference));
    if (!pump_ || key != initializationKey_ || strings != initializationStrings_) {
      pump_.reset();  // a failed build leaves none
      pump_ = buildPump(values);
      initializationKey_ = std::move(key);
      initializationStrings_ = std::move(strings);
    }
    pumpFromInitialization_ = true;
    const pump::PumpInputs u = readInputs(values);
    pump_->start(0.0, u);
    writeOutputs(values, pump_->state(), pump_->shaftAngle(), u);
    writeInitialStepMeans(values, u);
  }

  void exitInitialization(ValueStore& values, double startTime) override {
    initializationKey_.clear();
    pump_.reset();
    pump_ = buildPump(values);
    pumpFromInitialization_ = false;
    warnedRangeFlags_ = 0;
    writeGeometry(values, pump_->geometry());
    pump_->start(startTime, readInputs(values));
    warnOutsidePropertyRange(values);
    updateOutputs(values);
    writeInitialStepMeans(values, readInputs(values));
  }

  void updateOutputs(ValueStore& values) override {
    if (!pump_) return;
    writeOutputs(values, pump_->state(), pump_->shaftAngle(), readInputs(values));
  }

  void outputDerivatives(const ValueStore& values, const fmi2::InputDerivatives& derivatives,
                         std::vector<double>& out) override {
    if (!pump_) throw ModelError("the pump is not initialized");
    const pump::PumpInputs u = readInputs(values);
    const pump::PumpInputRates r = readRates(derivatives);
    const std::vector<double> rates = pump_->stateRates(u, r.shaftAcceleration);
    const std::span<const double> y = pump_->state();
    // The increment: the shaft turns 1e-6 rad and no state moves by more than 1e-7 of
    // itself (plus 1 kPa, 1 mK, or the integrator's own absolute tolerance for the dynamic
    // gears' positions and velocities), so the difference sees the outputs' slope along the
    // trajectory, not the curvature of orifice laws or table cells; within [1e-12, 1e-6] s.
    double eps = 1e-6;
    if (u.shaftSpeed != 0.0) eps = std::min(eps, 1e-6 / std::abs(u.shaftSpeed));
    const pump::NetworkLayout& layout = pump_->layout();
    const auto volumes = static_cast<std::size_t>(layout.volumeCount());
    const auto fluidStates = static_cast<std::size_t>(layout.fluidStateSize());
    const std::vector<double>& tolerances = pump_->stateLayout().absoluteTolerances();
    for (std::size_t k = 0; k < y.size(); ++k) {
      const double floor = k < volumes ? 1e3 : k < fluidStates ? 1e-3 : tolerances[k];
      const double scale = std::abs(y[k]) + floor;
      if (rates[k] != 0.0) eps = std::min(eps, 1e-7 * scale / std::abs(rates[k]));
    }
    eps = std::max(eps, 1e-12);
    ValueStore plus = values, minus = values;
    std::vector<double> shifted(y.size());
    for (const double sign : {1.0, -1.0}) {
      const double dt = sign * eps;
      for (std::size_t k = 0; k < y.size(); ++k) shifted[k] = y[k] + dt * rates[k];
      const double angle = pump_->shaftAngle() + (u.shaftSpeed + 0.5 * r.shaftAcceleration * dt) * dt;
      writeOutputs(sign > 0 ? plus : minus, shifted, angle, pump::rampedInputs(u, r, dt));
    }
    for (const RealOutputBinding& b : realOutputs_) {
      const std::size_t k = b.variable.valueReference;
      out[k] = (plus.reals[k] - minus.reals[k]) / (2.0 * eps);
    }
    // Exact where the difference would suffer: the angle's rate is the speed, and the
    // tracked tooth space's position angle (drive gear) wraps at 2 pi.
    out[shaftAngleVr_] = u.shaftSpeed;
    out[toothSpaceAngleVr_] = u.shaftSpeed;
    for (const StepMeanBinding& b : stepMeans_) out[b.variable.valueReference] = 0.0;  // discrete
  }

  void doStep(ValueStore& values, const fmi2::InputDerivatives& derivatives, double currentTime,
              double stepSize) override {
    const pump::PumpInputs u = readInputs(values);
    const pump::PumpInputRates r = readRates(derivatives);
    const solvers::IntegratorStatistics before = pump_->statistics();
    const int revolutionsBefore = pump_->revolutionMeans().completedRevolutions;
    const std::vector<double> quadraturesBefore(pump_->integrator().quadratures().begin(),
                                                pump_->integrator().quadratures().end());
    try {
      pump_->advance(currentTime + stepSize, u, r);
    } catch (const solvers::IntegrationFailure& e) {
      throw StepDiscarded("the integrator could not complete the step from t = " + md::formatReal(currentTime) +
                          " s by " + md::formatReal(stepSize) + " s (state before the step kept): " + e.what());
    }
    const std::span<const double> quadratures = pump_->integrator().quadratures();
    for (const StepMeanBinding& b : stepMeans_)
      values.reals[b.variable.valueReference] = (quadratures[b.quadrature] - quadraturesBefore[b.quadrature]) / stepSize;
    updateOutputs(values);
    warnOutsidePropertyRange(values);
    logStep(currentTime, stepSize, before, revolutionsBefore);
  }

  void saveState(fmi2::StateWriter& out) override {
    if (!pump_) throw ModelError("the pump is not initialized: no state to save");
    out.u32(kModelStateVersion);
    out.u32(warnedRangeFlags_);
    writeSnapshot(out, pump_->snapshot());
  }

  void loadState(fmi2::StateReader& in, const ValueStore& values, double) override {
    const std::uint32_t version = in.u32();
    if (version != kModelStateVersion)
      in.fail("model state version " + std::to_string(version) + ", this FMU reads " +
              std::to_string(kModelStateVersion));
    const unsigned warned = in.u32();
    // A fresh model builds its pump from the state's parameters first; nothing is kept
    // until everything has been read and accepted.
    // (An Initialization Mode pump may have been built from parameters set differently since.)
    std::unique_ptr<pump::ExternalGearPump> built =
        pump_ && !pumpFromInitialization_ ? nullptr : buildPump(values);
    pump::ExternalGearPump& target = built ? *built : *pump_;
    const pump::ExternalGearPump::Snapshot snapshot = readSnapshot(in, target.state().size());
    in.expectEnd();
    try {
      target.restore(snapshot);
    } catch (const std::invalid_argument& e) {
      throw ModelError(std::string("the FMU state does not fit this pump: ") + e.what());
    }
    if (built) pump_ = std::move(built);
    pumpFromInitialization_ = false;
    warnedRangeFlags_ = warned;
  }

 private:
  // The pump of these parameters (geometry preprocessing included): exitInitialization,
  // and a fresh model restoring an FMU state.
  std::unique_ptr<pump::ExternalGearPump> buildPump(const ValueStore& values) {
    const pump::ExternalGearPumpParameters p = readParameters(values);
    FmuOptions options;
    for (const auto& b : strings_) b.field(options) = values.strings.at(b.variable.valueReference);
    std::shared_ptr<const pump::LiquidPropertyTable> liquid = propertyTable(options.propertyTable);
    try {
      return std::make_unique<pump::ExternalGearPump>(p, std::move(liquid));
    } catch (const std::invalid_argument& e) {
      throw ModelError(std::string("invalid pump parameters: ") + e.what());
    }
  }

  // Every output row at one point of the trajectory (the current one, or one extrapolated
  // from it along the state rates): one network evaluation, then the rows' accessors.
  void writeOutputs(ValueStore& values, std::span<const double> state, double shaftAngle,
                    const pump::PumpInputs& u) const {
    const pump::NetworkFlows f = pump_->flowsAt(state, shaftAngle, u);
    const pump::dynamics::MeshLoad mesh = pump_->meshLoadAt(f, shaftAngle);
    const OutputSources sources{*pump_, state, shaftAngle, u, f, mesh};
    for (const RealOutputBinding& b : realOutputs_) values.reals[b.variable.valueReference] = b.value(sources);
    for (const IntegerOutputBinding& b : integerOutputs_) values.integers[b.variable.valueReference] = b.value(sources);
  }

  // Before the first step the step means are the instantaneous flows at the initial state.
  void writeInitialStepMeans(ValueStore& values, const pump::PumpInputs& u) const {
    const pump::NetworkFlows f = pump_->flows(u);
    const pump::dynamics::MeshLoad mesh = pump_->meshLoadAt(f, pump_->shaftAngle());
    const OutputSources sources{*pump_, pump_->state(), pump_->shaftAngle(), u, f, mesh};
    for (const StepMeanBinding& b : stepMeans_) values.reals[b.variable.valueReference] = b.initial(sources);
  }

  // logSolver: CVODES' work in this step; logEvents: revolutions completed, restarts.
  void logStep(double t0, double h, const solvers::IntegratorStatistics& before, int revolutionsBefore) const {
    if (!context_.isLogging || !context_.log) return;
    const solvers::IntegratorStatistics after = pump_->statistics();
    if (context_.isLogging("logSolver")) {
      const solvers::IntegratorStatistics& b = before;
      std::ostringstream text;
      text << "step [" << t0 << ", " << t0 + h << "] s: " << after.steps - b.steps << " CVODES steps, "
           << after.rhsEvaluations - b.rhsEvaluations << " right-hand sides, "
           << after.jacobianEvaluations - b.jacobianEvaluations << " Jacobians, "
           << after.nonlinearConvergenceFailures - b.nonlinearConvergenceFailures << " Newton convergence failures, "
           << after.errorTestFailures - b.errorTestFailures << " error test failures, "
           << after.restarts - b.restarts << " restarts; last step " << pump_->integrator().lastStepSize()
           << " s, order " << pump_->integrator().lastOrder();
      context_.log(fmi2::LogLevel::ok, "logSolver", text.str());
    }
    if (context_.isLogging("logEvents")) {
      const pump::RevolutionMeans& m = pump_->revolutionMeans();
      if (m.completedRevolutions != revolutionsBefore) {
        std::ostringstream text;
        text << "revolution " << m.completedRevolutions << " completed in [" << t0 << ", " << t0 + h
             << "] s: eta_v " << m.volumetricEfficiency << ", eta_hm " << m.hydromechanicalEfficiency
             << ", mean torque " << m.shaftTorque << " N.m, mean outlet flow " << m.outletVolumeFlow << " m3/s";
        context_.log(fmi2::LogLevel::ok, "logEvents", text.str());
      }
      if (after.restarts != before.restarts)
        context_.log(fmi2::LogLevel::ok, "logEvents",
                     "integrator restarted at t = " + md::formatReal(t0) + " s (inputs changed or ramped)");
    }
  }

  // The liquid's property table: the built-in correlations, or a CSV file that must lie in
  // the FMU's resources/ folder (a bare file name: no directories, so a parameter can never
  // reach outside the unpacked FMU).
  std::shared_ptr<const pump::LiquidPropertyTable> propertyTable(const std::string& name) {
    if (name.empty()) return nullptr;
    if (name.find_first_of("/\\") != std::string::npos || name == "." || name == "..")
      throw ModelError("variable 'fluid.propertyTable' = '" + name +
                       "': must be the bare name of a file in the FMU's resources/ folder");
    if (context_.resourceDirectory.empty())
      throw ModelError("variable 'fluid.propertyTable' = '" + name +
                       "': the FMU was instantiated without a resource location, so resources/ cannot be read");
    const std::filesystem::path path = std::filesystem::path(context_.resourceDirectory) / name;
    if (loadedTablePath_ == path && loadedTable_) return loadedTable_;
    try {
      loadedTable_ = pump::LiquidPropertyTable::fromCsvFile(path);
    } catch (const std::exception& e) {
      throw ModelError("variable 'fluid.propertyTable' = '" + name + "': " + e.what());
    }
    loadedTablePath_ = path;
    return loadedTable_;
  }

  // Properties outside the valid range of the correlations or the table: warn once per
  // bound crossed (the values are clamped there, as the README documents).
  // Judged on the accepted state only: Newton iterates and difference quotients may stray
  // outside the range without any consequence.
  void warnOutsidePropertyRange(const ValueStore& values) {
    // The flags alone (FluidModel::rangeFlagsAt): the bounds at() would report, without
    // evaluating 27 fluid states at every communication point.
    const pump::FluidModel& fluid = pump_->fluid();
    const pump::NetworkLayout& L = pump_->layout();
    unsigned flags = 0;
    for (int k = 0; k < L.volumeCount(); ++k) flags |= fluid.rangeFlagsAt(pump_->pressure(k), pump_->temperature(k));
    const pump::PumpInputs u = readInputs(values);
    // The port pressures: the inputs, or at the ends of transmission lines c + Zc m (the port
    // solve alone, not a network evaluation).
    const pump::PumpInputs ports =
        u.transmissionLines() ? pump_->portInputs({pump_->time(), pump_->shaftAngle(), u}, pump_->state()) : u;
    flags |= fluid.rangeFlagsAt(ports.inletPressure, u.inletTemperature);
    flags |= fluid.rangeFlagsAt(ports.outletPressure, u.outletTemperature);
    const unsigned fresh = flags & ~warnedRangeFlags_;
    if (fresh == 0) return;
    warnedRangeFlags_ |= fresh;
    if (context_.log)
      context_.log(fmi2::LogLevel::warning, "logStatusWarning",
                   "fluid properties outside their valid range at t = " + std::to_string(pump_->time()) +
                       " s: " + fluid.liquid().describeRangeFlags(fresh) + " (clamped to the range; warned once)");
  }

  pump::ExternalGearPumpParameters readParameters(const ValueStore& values) const {
    pump::ExternalGearPumpParameters p;
    for (const auto& b : reals_) b.field(p) = values.reals.at(b.variable.valueReference);
    for (const auto& b : integers_) b.field(p) = values.integers.at(b.variable.valueReference);
    for (const auto& b : booleans_) b.field(p) = values.booleans.at(b.variable.valueReference) != 0;
    p.gear.teeth2 = p.gear.teeth1;  // the pump's gears are equal
    p.gear.tipClearance = p.clearance.tip;
    return p;
  }

  pump::PumpInputs readInputs(const ValueStore& values) const {
    pump::PumpInputs u;
    for (const InputBinding& b : inputs_) b.field(u) = values.reals[b.variable.valueReference];
    return u;
  }

  pump::PumpInputRates readRates(const fmi2::InputDerivatives& d) const {
    pump::PumpInputRates r;
    for (const InputBinding& b : inputs_) b.rate(r) = d[b.variable.valueReference];
    return r;
  }

  // Geometry for calculated parameters in initialization mode, cached per parameter set.
  const pump::PumpGeometry& geometryOf(const pump::ExternalGearPumpParameters& p) {
    std::ostringstream key;
    key.precision(17);
    const pump::GearPairParameters& g = p.gear;
    key << g.teeth1 << ' ' << g.normalModule << ' ' << g.normalPressureAngle << ' ' << g.helixAngle << ' '
        << g.faceWidth << ' ' << g.profileShift1 << ' ' << g.profileShift2 << ' ' << g.addendumCoefficient << ' '
        << g.dedendumCoefficient << ' ' << g.centreDistance << ' ' << g.tipClearance << ' ' << g.casingSealStart
        << ' ' << g.casingSealEnd << ' ' << g.outletGrooveOffset << ' ' << g.inletGrooveOffset << ' '
        << g.grooveArea << ' ' << g.grooveTransition << ' ' << g.axialSlices << ' ' << g.tableSamples;
    if (!cachedGeometry_ || key.str() != cachedKey_) {
      try {
        cachedGeometry_ = pump::computePumpGeometry(g);
      } catch (const std::invalid_argument& e) {
        throw ModelError(std::string("invalid gear geometry: ") + e.what());
      }
      cachedKey_ = key.str();
    }
    return *cachedGeometry_;
  }

  void writeGeometry(ValueStore& values, const pump::PumpGeometry& geometry) const {
    for (const GeometryBinding& b : geometryRows_) values.reals[b.variable.valueReference] = b.value(geometry);
  }

  fmi2::ModelContext context_;
  md::ModelInfo info_;
  std::vector<RealParameterBinding> reals_;
  std::vector<IntegerParameterBinding> integers_;
  std::vector<BooleanParameterBinding> booleans_;
  std::vector<StringParameterBinding> strings_;
  std::vector<InputBinding> inputs_;
  std::vector<RealOutputBinding> realOutputs_;
  std::vector<IntegerOutputBinding> integerOutputs_;
  std::vector<StepMeanBinding> stepMeans_;
  std::vector<GeometryBinding> geometryRows_;
  unsigned shaftAngleVr_ = 0;
  unsigned toothSpaceAngleVr_ = 0;
  std::shared_ptr<const pump::LiquidPropertyTable> loadedTable_;
  std::filesystem::path loadedTablePath_;
  unsigned warnedRangeFlags_ = 0;
  std::unique_ptr<pump::ExternalGearPump> pump_;
  // The parameters the Initialization Mode pump was built from (calculateParameters).
  std::vector<double> initializationKey_;
  std::vector<std::string> initializationStrings_;
  bool pumpFromInitialization_ = false;  // pump_ is calculateParameters', not exitInitialization's
  std::optional<pump::PumpGeometry> cachedGeometry_;
  std::string cachedKey_;
};

}  // namespace

std::unique_ptr<fmi2::Model> createModel(const fmi2::ModelContext& context, PortCoupling coupling) {
  return std::make_unique<ExternalGearPumpModel>(context, coupling);
}

}  // namespace gp::models::egp
