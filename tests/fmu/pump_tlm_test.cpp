// ExternalGearPumpTLM: the pump with transmission-line ports. Its port pressures are not
// inputs but follow from each line's characteristic p = c + Zc m (m the mass flow into the
// line), solved with the port flow at every evaluation (pump/connections/ports.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pump_fmu.hpp"

namespace {

using pumptest::PumpInstance;

constexpr double kOutletWave = 95e5;  // Pa
// A 10 mm bore hose of mineral oil: a = 1300 m/s, A = 7.85e-5 m2, Zc = a / A.
constexpr double kHoseImpedance = 1300.0 / 7.853981633974483e-5;  // Pa s/kg

TEST(PumpTlm, WithoutImpedanceItIsBitwiseThePressurePump) {
  PumpInstance pressure("pressure");
  PumpInstance tlm("tlm", pumptest::tlmPumpFmu());
  pressure.initialize({{"inlet.p", 1.5e5}, {"outlet.p", 80e5}});
  tlm.initialize({{"inlet.c", 1.5e5}, {"outlet.c", 80e5}, {"inlet.Zc", 0.0}, {"outlet.Zc", 0.0}});
  pressure.advance(0.01);
  tlm.advance(0.01);
  for (const char* name : {"outlet.m_flow", "inlet.m_flow", "shaft.torque", "outletChamber.p", "toothSpace.p",
                           "losses.tipLeakage", "outlet.T_out"})
    EXPECT_EQ(tlm.get(name), pressure.get(name)) << name;
  EXPECT_EQ(tlm.get("outlet.p"), 80e5);
  EXPECT_EQ(tlm.get("inlet.p"), 1.5e5);
}

TEST(PumpTlm, PortPressuresLieOnTheLinesCharacteristics) {
  PumpInstance tlm("tlm", pumptest::tlmPumpFmu());
  const double inletImpedance = 0.2 * kHoseImpedance;  // a wider suction hose
  tlm.initialize({{"inlet.c", 2e5}, {"outlet.c", kOutletWave}, {"inlet.Zc", inletImpedance},
                  {"outlet.Zc", kHoseImpedance}});
  tlm.advance(0.004);
  for (int k = 0; k < 20; ++k) {
    tlm.advance(0.004 + 1e-4 * (k + 1));
    const double mOut = tlm.get("outlet.m_flow");  // out of the pump: into the outlet line
    const double mIn = tlm.get("inlet.m_flow");    // into the pump: out of the inlet line
    ASSERT_GT(mOut, 0.01);
    // The line raises the outlet pressure by Zc m above its wave variable (some bar here),
    // to the Newton tolerance of the port solve (1e-9 of the pressure).
    EXPECT_NEAR(tlm.get("outlet.p"), kOutletWave + kHoseImpedance * mOut, 1e-8 * kOutletWave);
    EXPECT_NEAR(tlm.get("inlet.p"), 2e5 - inletImpedance * mIn, 1e-8 * kOutletWave);
    EXPECT_GT(kHoseImpedance * mOut, 1e5);
  }
}

// The port flow must take the line pressure into account: a TLM pump at (c, Zc) delivers
// what the pressure pump delivers at the pressure the TLM pump reports, over the same
// revolution (the outlet pressure's own ripple is the only difference, a few per mille).
TEST(PumpTlm, DeliversWhatThePressurePumpDeliversAtItsMeanPortPressure) {
  PumpInstance tlm("tlm", pumptest::tlmPumpFmu());
  tlm.initialize({{"inlet.c", 1e5}, {"outlet.c", kOutletWave}, {"inlet.Zc", 0.0}, {"outlet.Zc", kHoseImpedance}});
  const double revolution = 2.0 * 3.141592653589793 / 209.43951023931953;
  tlm.advance(0.02);
  double pSum = 0, mSum = 0;
  const long n = std::lround(revolution / PumpInstance::kStep);
  for (long k = 1; k <= n; ++k) {
    tlm.advance(0.02 + static_cast<double>(k) * PumpInstance::kStep);
    pSum += tlm.get("outlet.p");
    mSum += tlm.get("outlet.m_flow");
  }
  const double pMean = pSum / static_cast<double>(n), mMean = mSum / static_cast<double>(n);
  PumpInstance pressure("pressure");
  pressure.initialize({{"inlet.p", 1e5}, {"outlet.p", pMean}});
  pressure.advance(0.02);
  double mPressure = 0;
  for (long k = 1; k <= n; ++k) {
    pressure.advance(0.02 + static_cast<double>(k) * PumpInstance::kStep);
    mPressure += pressure.get("outlet.m_flow");
  }
  mPressure /= static_cast<double>(n);
  EXPECT_GT(pMean - kOutletWave, 1e5);  // the line's pressure rise is real
  EXPECT_NEAR(mMean / mPressure, 1.0, 2e-3);
}

TEST(PumpTlm, NegativeImpedanceIsRefusedNamingTheVariable) {
  PumpInstance tlm("tlm", pumptest::tlmPumpFmu());
  tlm.slave().setupExperiment(std::nullopt, 0.0, std::nullopt);
  const auto& v = tlm.variable("outlet.Zc");
  const fmi2ValueReference vr = v.valueReference;
  const double bad = -1.0;
  EXPECT_THROW(tlm.slave().setReal({&vr, 1}, {&bad, 1}), std::exception);
  EXPECT_NE(tlm.log.find("outlet.Zc"), std::string::npos) << tlm.log;
}

}  // namespace
