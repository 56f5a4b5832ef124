// Logging switches, and the functions of capabilities this FMU does not declare.
#include <algorithm>

#include "fmi2_test_base.hpp"

namespace gp::test {
namespace {

TEST_F(Fmi2Test, ErrorsAreLoggedWithLoggingOff) {
  const fmi2Component c = make("quiet", nullptr, /*loggingOn=*/false);
  ASSERT_EQ(enterInit(c), fmi2OK);
  EXPECT_TRUE(log.entries.empty()) << "no OK messages when logging is off: " << log.all();
  EXPECT_EQ(enterInit(c), fmi2Error);
  ASSERT_EQ(log.entries.size(), 1u);
  EXPECT_EQ(log.entries[0].status, fmi2Error);
  EXPECT_EQ(log.entries[0].category, "logStatusError");
  EXPECT_EQ(log.entries[0].instance, "quiet");
}

TEST_F(Fmi2Test, MessagesAreNotFormatStrings) {
  const fmi2Component c = make("x");
  const double bad = 5e6;  // out of range: the message contains the value, not a format
  const fmi2ValueReference ref = vr::u;
  EXPECT_EQ(setReal(c, &ref, 1, &bad), fmi2Error);
  EXPECT_TRUE(log.contains("5e+06", fmi2Error)) << log.all();
  EXPECT_EQ(make("%s%s%n", nullptr, false, "%s%n"), nullptr);
  EXPECT_TRUE(log.contains("%s%n", fmi2Error)) << log.all();
}

TEST_F(Fmi2Test, DebugLoggingByCategory) {
  const fmi2Component c = make("loud", nullptr, false);
  const fmi2String calls[] = {"logCalls"};
  ASSERT_EQ(setDebugLogging(c, fmi2True, 1, calls), fmi2OK);
  ASSERT_EQ(enterInit(c), fmi2OK);
  EXPECT_TRUE(log.contains("fmi2EnterInitializationMode", fmi2OK)) << log.all();
  const fmi2String model[] = {"logModel"};
  ASSERT_EQ(setDebugLogging(c, fmi2True, 1, model), fmi2OK);
  ASSERT_EQ(exitInit(c), fmi2OK);
  EXPECT_TRUE(log.contains("initialized at t=0", fmi2OK)) << log.all();
  const fmi2String unknown[] = {"logNoSuchThing"};
  EXPECT_EQ(setDebugLogging(c, fmi2True, 1, unknown), fmi2Error);
  EXPECT_TRUE(log.contains("unknown log category 'logNoSuchThing'", fmi2Error));
  ASSERT_EQ(setDebugLogging(c, fmi2False, 0, nullptr), fmi2OK);
  log.entries.clear();
  ASSERT_EQ(doStep(c, 0.0, 0.1, fmi2True), fmi2OK);
  EXPECT_TRUE(log.entries.empty()) << log.all();
}

TEST_F(Fmi2Test, ModelExchangeFunctionsAreAbsent) {
  // A co-simulation-only FMU: a master looking for model exchange finds nothing to call.
  EXPECT_EQ(fmu.raw("fmi2EnterEventMode"), nullptr);
  EXPECT_EQ(fmu.raw("fmi2GetDerivatives"), nullptr);
}

TEST_F(Fmi2Test, UndeclaredCapabilitiesAreErrors) {
  const fmi2Component c = ready();
  fmi2FMUstate state = nullptr;
  EXPECT_EQ(fmu.get<fmi2GetFMUstateTYPE>("fmi2GetFMUstate")(c, &state), fmi2Error);
  EXPECT_TRUE(log.contains("fmi2GetFMUstate: not supported", fmi2Error)) << log.all();
  EXPECT_EQ(fmu.get<fmi2SetFMUstateTYPE>("fmi2SetFMUstate")(c, state), fmi2Error);
  EXPECT_EQ(fmu.get<fmi2FreeFMUstateTYPE>("fmi2FreeFMUstate")(c, &state), fmi2OK);
  size_t size = 0;
  EXPECT_EQ(fmu.get<fmi2SerializedFMUstateSizeTYPE>("fmi2SerializedFMUstateSize")(c, state, &size),
            fmi2Error);
  EXPECT_EQ(fmu.get<fmi2CancelStepTYPE>("fmi2CancelStep")(c), fmi2Error);
  const fmi2Integer order = 1;
  const double derivative = 0.0;
  EXPECT_EQ(fmu.get<fmi2SetRealInputDerivativesTYPE>("fmi2SetRealInputDerivatives")(
                c, &vr::u, 1, &order, &derivative),
            fmi2Error);
  double out = 0.0;
  EXPECT_EQ(fmu.get<fmi2GetRealOutputDerivativesTYPE>("fmi2GetRealOutputDerivatives")(
                c, &vr::y, 1, &order, &out),
            fmi2Error);
  EXPECT_EQ(fmu.get<fmi2GetDirectionalDerivativeTYPE>("fmi2GetDirectionalDerivative")(
                c, &vr::y, 1, &vr::u, 1, &derivative, &out),
            fmi2Error);
  EXPECT_EQ(doStep(c, 0.0, 0.1, fmi2True), fmi2OK);
}

}  // namespace
}  // namespace gp::test
