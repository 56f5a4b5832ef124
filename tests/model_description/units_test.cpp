#include "model_description/units.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace gp::md {
namespace {

TEST(Units, DisplayUnitsConvertWithFmi2Semantics) {
  // display = factor * value + offset
  const DisplayUnit* rpm = findDisplayUnit(*findUnit("rad/s"), "rpm");
  ASSERT_NE(rpm, nullptr);
  EXPECT_NEAR(toDisplay(*rpm, 2.0 * 3.141592653589793), 60.0, 1e-12);
  const DisplayUnit* degC = findDisplayUnit(*findUnit("K"), "degC");
  ASSERT_NE(degC, nullptr);
  EXPECT_NEAR(toDisplay(*degC, 273.15), 0.0, 1e-12);
  EXPECT_NEAR(fromDisplay(*degC, 40.0), 313.15, 1e-12);
  EXPECT_DOUBLE_EQ(toDisplay(*findDisplayUnit(*findUnit("Pa"), "bar"), 1e5), 1.0);
  EXPECT_NEAR(toDisplay(*findDisplayUnit(*findUnit("m3/s"), "L/min"), 1e-3), 60.0, 1e-12);
  EXPECT_NEAR(toDisplay(*findDisplayUnit(*findUnit("m"), "um"), 1e-6), 1.0, 1e-12);
  EXPECT_NEAR(toDisplay(*findDisplayUnit(*findUnit("m"), "mm"), 1e-3), 1.0, 1e-12);
  EXPECT_NEAR(toDisplay(*findDisplayUnit(*findUnit("m3"), "cm3"), 1e-6), 1.0, 1e-12);
  EXPECT_NEAR(toDisplay(*findDisplayUnit(*findUnit("rad"), "deg"), 3.141592653589793), 180.0,
              1e-12);
}

TEST(Units, BaseUnitExponents) {
  const BaseUnit pa = findUnit("Pa")->base;
  EXPECT_EQ(pa.kg, 1);
  EXPECT_EQ(pa.m, -1);
  EXPECT_EQ(pa.s, -2);
  const BaseUnit torque = findUnit("N.m")->base;
  EXPECT_EQ(torque.kg, 1);
  EXPECT_EQ(torque.m, 2);
  EXPECT_EQ(torque.s, -2);
  EXPECT_EQ(findUnit("rad/s")->base.rad, 1);
  EXPECT_EQ(findUnit("rad/s")->base.s, -1);
  EXPECT_EQ(findUnit("Pa.s")->base.s, -1);
  EXPECT_EQ(findUnit("W")->base.s, -3);
  EXPECT_EQ(findUnit("kg/m3")->base.m, -3);
  // The TLM impedance for mass flows: Pa.s/kg = m^-1 s^-1.
  EXPECT_EQ(findUnit("Pa.s/kg")->base.kg, 0);
  EXPECT_EQ(findUnit("Pa.s/kg")->base.m, -1);
  EXPECT_EQ(findUnit("Pa.s/kg")->base.s, -1);
}

TEST(Units, TheBriefsUnitsAreAllKnownAndUnique) {
  for (const char* name : {"rad/s", "Pa", "m3/s", "K", "m", "m3", "N.m", "kg/s", "W", "rad",
                           "s", "1", "kg/m3", "Pa.s", "m2", "N"})
    EXPECT_NE(findUnit(name), nullptr) << name;
  EXPECT_EQ(findUnit("furlong"), nullptr);
  std::set<std::string_view> names;
  for (const UnitDefinition& u : knownUnits()) {
    EXPECT_TRUE(names.insert(u.name).second) << "duplicate unit " << u.name;
    std::set<std::string_view> displays;
    for (const DisplayUnit& d : u.displayUnits) {
      EXPECT_TRUE(displays.insert(d.name).second) << u.name << " " << d.name;
      EXPECT_NE(d.factor, 0.0);
    }
  }
}

}  // namespace
}  // namespace gp::md
