// Every circuit FMU through the FMI 2.0 C API, its built binary loaded with dlopen as a
// master would: a state taken mid-run and restored (in the same instance, and serialized
// into a fresh one) continues bitwise identically, with input ramps and changing inputs;
// a NaN input is refused with fmi2Error naming it; output derivatives are served. The
// traces hold the step means (m_flow_step) too.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "circuit/components/check_valve.hpp"
#include "circuit/components/hydraulic_volume.hpp"
#include "circuit/components/orifice.hpp"
#include "circuit/components/pressure_source.hpp"
#include "circuit/components/relief_valve.hpp"
#include "circuit/runtime/circuit_variables.hpp"
#include "fixture_fmu.hpp"
#include "fmi2Functions.h"

namespace gp::circuit::test {
namespace {

using gp::test::FixtureFmu;
using gp::test::LogSink;

struct Scenario {
  std::string id;
  ComponentType (*type)();
  // Inputs at the start, then per step (name, start value, rate over each step).
  std::vector<std::pair<std::string, double>> start;
  std::vector<std::pair<std::string, double>> ramps;
  std::string watched;  // an output that moves
  double step;
};

std::vector<Scenario> scenarios() {
  return {
      {"Orifice", orificeType, {{"inlet.p", 50e5}}, {{"inlet.p", 1e8}, {"outlet.T", 100.0}}, "m_flow", 1e-4},
      {"CheckValve", checkValveType, {{"inlet.p", 1.2e5}}, {{"inlet.p", 2e7}}, "m_flow", 1e-5},
      {"HydraulicVolume", hydraulicVolumeType,
       {{"inflow[1].m_flow", 0.05}, {"inflow[1].T", 340.0}}, {{"outflow[2].m_flow", 5.0}}, "p", 1e-3},
      {"PressureSource", pressureSourceType, {{"inflow[3].m_flow", 0.1}}, {{"p_set", 1e6}, {"outflow[1].m_flow", 2.0}},
       "m_net", 1e-3},
      {"ReliefValve", reliefValveType, {{"inlet.p", 99e5}}, {{"inlet.p", 1e9}}, "stroke", 1e-5},
  };
}

class CircuitFmu : public ::testing::TestWithParam<Scenario> {
 protected:
  CircuitFmu()
      : scenario(GetParam()), type(scenario.type()),
        stage(std::string(GP_FMU_OUTPUT_DIR) + "/" + scenario.id),
        fmu(stage + "/binaries/linux64/" + scenario.id + ".so"),
        guid(gp::test::guidOf(gp::test::readFile(stage + "/modelDescription.xml"))) {
    callbacks.logger = gp::test::recordingLogger;
    callbacks.allocateMemory = [](std::size_t n, std::size_t size) { return std::calloc(n, size); };
    callbacks.freeMemory = std::free;
    callbacks.componentEnvironment = &log;
  }
  ~CircuitFmu() override {
    for (fmi2Component c : instances) fmu.get<fmi2FreeInstanceTYPE>("fmi2FreeInstance")(c);
  }

  fmi2ValueReference vr(const std::string& name) const {
    return type.info.variables.at(type.info.indexOf(name).value()).valueReference;
  }

  fmi2Component started() {
    const std::string resources = "file://" + stage + "/resources";
    fmi2Component c = fmu.get<fmi2InstantiateTYPE>("fmi2Instantiate")(
        "c", fmi2CoSimulation, guid.c_str(), resources.c_str(), &callbacks, fmi2False, fmi2False);
    EXPECT_NE(c, nullptr) << log.all();
    instances.push_back(c);
    EXPECT_EQ(fmu.get<fmi2SetupExperimentTYPE>("fmi2SetupExperiment")(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
              fmi2OK);
    EXPECT_EQ(fmu.get<fmi2EnterInitializationModeTYPE>("fmi2EnterInitializationMode")(c), fmi2OK);
    for (const auto& [name, value] : scenario.start) EXPECT_EQ(set(c, name, value), fmi2OK) << name << log.all();
    EXPECT_EQ(fmu.get<fmi2ExitInitializationModeTYPE>("fmi2ExitInitializationMode")(c), fmi2OK) << log.all();
    return c;
  }

  fmi2Status set(fmi2Component c, const std::string& name, double value) {
    const fmi2ValueReference ref = vr(name);
    return fmu.get<fmi2SetRealTYPE>("fmi2SetReal")(c, &ref, 1, &value);
  }
  double get(fmi2Component c, const std::string& name) {
    const fmi2ValueReference ref = vr(name);
    double value = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(fmu.get<fmi2GetRealTYPE>("fmi2GetReal")(c, &ref, 1, &value), fmi2OK) << log.all();
    return value;
  }

  // n steps from t: every step ramps the scenario's inputs, every third also sets the
  // watched-side inputs anew (a jump); returns every Real output after each step.
  std::vector<double> run(fmi2Component c, double& t, int n) {
    std::vector<double> trace;
    const auto setDerivatives = fmu.get<fmi2SetRealInputDerivativesTYPE>("fmi2SetRealInputDerivatives");
    for (int i = 0; i < n; ++i) {
      for (const auto& [name, rate] : scenario.ramps) {
        const fmi2ValueReference ref = vr(name);
        const fmi2Integer order = 1;
        const double r = (i % 4 == 3) ? 0.0 : rate;  // some held steps (CVODES keeps its history)
        EXPECT_EQ(setDerivatives(c, &ref, 1, &order, &r), fmi2OK) << log.all();
      }
      if (i % 3 == 2) {
        for (const auto& [name, value] : scenario.start) EXPECT_EQ(set(c, name, value), fmi2OK);
      }
      EXPECT_EQ(fmu.get<fmi2DoStepTYPE>("fmi2DoStep")(c, t, scenario.step, fmi2True), fmi2OK) << log.all();
      t += scenario.step;
      for (const std::string& name : type.outputs) trace.push_back(get(c, name));
      for (const std::string& name : type.stepMeans) trace.push_back(get(c, stepMeanName(name)));
    }
    return trace;
  }

  Scenario scenario;
  ComponentType type;
  std::string stage;
  FixtureFmu fmu;
  std::string guid;
  LogSink log;
  fmi2CallbackFunctions callbacks{};
  std::vector<fmi2Component> instances;
};

TEST_P(CircuitFmu, RestoredStateContinuesBitwise) {
  fmi2Component c = started();
  double t = 0.0;
  run(c, t, 7);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmu.get<fmi2GetFMUstateTYPE>("fmi2GetFMUstate")(c, &state), fmi2OK) << log.all();
  const double tState = t;
  const std::vector<double> first = run(c, t, 12);
  // The watched output moved: the comparison is of a live trajectory.
  EXPECT_NE(first.front(), first.back());
  // Back in the same instance.
  ASSERT_EQ(fmu.get<fmi2SetFMUstateTYPE>("fmi2SetFMUstate")(c, state), fmi2OK) << log.all();
  double t2 = tState;
  const std::vector<double> again = run(c, t2, 12);
  ASSERT_EQ(again.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(again[k], first[k]) << k;
  // Serialized, into a fresh instance.
  std::size_t size = 0;
  ASSERT_EQ(fmu.get<fmi2SerializedFMUstateSizeTYPE>("fmi2SerializedFMUstateSize")(c, state, &size), fmi2OK);
  std::vector<char> bytes(size);
  ASSERT_EQ(fmu.get<fmi2SerializeFMUstateTYPE>("fmi2SerializeFMUstate")(c, state, bytes.data(), size), fmi2OK);
  fmi2Component fresh = fmu.get<fmi2InstantiateTYPE>("fmi2Instantiate")(
      "fresh", fmi2CoSimulation, guid.c_str(), ("file://" + stage + "/resources").c_str(), &callbacks, fmi2False,
      fmi2False);
  ASSERT_NE(fresh, nullptr);
  instances.push_back(fresh);
  fmi2FMUstate copy = nullptr;
  ASSERT_EQ(fmu.get<fmi2DeSerializeFMUstateTYPE>("fmi2DeSerializeFMUstate")(fresh, bytes.data(), size, &copy), fmi2OK)
      << log.all();
  ASSERT_EQ(fmu.get<fmi2SetFMUstateTYPE>("fmi2SetFMUstate")(fresh, copy), fmi2OK) << log.all();
  double t3 = tState;
  const std::vector<double> restored = run(fresh, t3, 12);
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(restored[k], first[k]) << k;
  fmu.get<fmi2FreeFMUstateTYPE>("fmi2FreeFMUstate")(c, &state);
  fmu.get<fmi2FreeFMUstateTYPE>("fmi2FreeFMUstate")(fresh, &copy);
}

TEST_P(CircuitFmu, RefusesANaNInputNamingIt) {
  fmi2Component c = started();
  const std::string input = type.inputs.front();
  EXPECT_EQ(set(c, input, std::numeric_limits<double>::quiet_NaN()), fmi2Error);
  EXPECT_TRUE(log.contains(input, fmi2Error)) << log.all();
}

TEST_P(CircuitFmu, ServesOutputDerivativesAlongTheRamps) {
  fmi2Component c = started();
  double t = 0.0;
  run(c, t, 3);
  const auto setDerivatives = fmu.get<fmi2SetRealInputDerivativesTYPE>("fmi2SetRealInputDerivatives");
  for (const auto& [name, rate] : scenario.ramps) {
    const fmi2ValueReference ref = vr(name);
    const fmi2Integer order = 1;
    ASSERT_EQ(setDerivatives(c, &ref, 1, &order, &rate), fmi2OK);
  }
  const fmi2ValueReference ref = vr(scenario.watched);
  const fmi2Integer order = 1;
  double derivative = 0.0;
  ASSERT_EQ(fmu.get<fmi2GetRealOutputDerivativesTYPE>("fmi2GetRealOutputDerivatives")(c, &ref, 1, &order, &derivative),
            fmi2OK)
      << log.all();
  // Against the chord of a step short enough that the curvature is below 1e-3 of the slope.
  const double before = get(c, scenario.watched);
  const double h = scenario.step * 1e-4;
  ASSERT_EQ(fmu.get<fmi2DoStepTYPE>("fmi2DoStep")(c, t, h, fmi2True), fmi2OK) << log.all();
  const double chord = (get(c, scenario.watched) - before) / h;
  EXPECT_NEAR(derivative / chord, 1.0, 1e-3) << derivative << " vs " << chord;
}

INSTANTIATE_TEST_SUITE_P(Built, CircuitFmu, ::testing::ValuesIn(scenarios()),
                         [](const ::testing::TestParamInfo<Scenario>& p) { return p.param.id; });

}  // namespace
}  // namespace gp::circuit::test
