#include "model_description/units.hpp"

#include <algorithm>
#include <numbers>

namespace gp::md {
namespace {

constexpr double kPi = std::numbers::pi;

// Display unit lists: namespace-scope constants, immutable (no mutable global state).
constexpr DisplayUnit kRadPerS[] = {{"rpm", 30.0 / kPi, 0.0}};
constexpr DisplayUnit kPa[] = {{"bar", 1e-5, 0.0}, {"MPa", 1e-6, 0.0}};
constexpr DisplayUnit kM3PerS[] = {{"L/min", 6e4, 0.0}, {"cm3/s", 1e6, 0.0}};
constexpr DisplayUnit kK[] = {{"degC", 1.0, -273.15}};
constexpr DisplayUnit kM2PerS[] = {{"cSt", 1e6, 0.0}};
constexpr DisplayUnit kM[] = {{"mm", 1e3, 0.0}, {"um", 1e6, 0.0}};
constexpr DisplayUnit kM2[] = {{"mm2", 1e6, 0.0}};
constexpr DisplayUnit kM3[] = {{"cm3", 1e6, 0.0}};
constexpr DisplayUnit kRad[] = {{"deg", 180.0 / kPi, 0.0}};
constexpr DisplayUnit kS[] = {{"ms", 1e3, 0.0}};
constexpr DisplayUnit kOne[] = {{"%", 100.0, 0.0}};
constexpr DisplayUnit kPaS[] = {{"mPa.s", 1e3, 0.0}};
constexpr DisplayUnit kW[] = {{"kW", 1e-3, 0.0}};
constexpr DisplayUnit kHz[] = {{"kHz", 1e-3, 0.0}};

constexpr UnitDefinition kUnits[] = {
    {"1", {}, kOne},
    {"s", {.s = 1}, kS},
    {"m", {.m = 1}, kM},
    {"m2", {.m = 2}, kM2},
    {"m3", {.m = 3}, kM3},
    {"rad", {.rad = 1}, kRad},
    {"rad/s", {.s = -1, .rad = 1}, kRadPerS},
    {"rad/s2", {.s = -2, .rad = 1}, {}},
    {"m/s", {.m = 1, .s = -1}, {}},
    {"1/s", {.s = -1}, {}},
    {"Hz", {.s = -1}, kHz},
    {"kg", {.kg = 1}, {}},
    {"kg/s", {.kg = 1, .s = -1}, {}},
    {"kg/(s.Pa)", {.m = 1, .s = 1}, {}},
    {"kg/m3", {.kg = 1, .m = -3}, {}},
    {"kg.m2", {.kg = 1, .m = 2}, {}},
    {"m3/s", {.m = 3, .s = -1}, kM3PerS},
    {"Pa", {.kg = 1, .m = -1, .s = -2}, kPa},
    {"1/Pa", {.kg = -1, .m = 1, .s = 2}, {}},
    {"Pa.s", {.kg = 1, .m = -1, .s = -1}, kPaS},
    // TLM characteristic impedance for mass flows, Zc = a / A (circuit contract).
    {"Pa.s/kg", {.m = -1, .s = -1}, {}},
    {"m2/s", {.m = 2, .s = -1}, kM2PerS},
    {"N", {.kg = 1, .m = 1, .s = -2}, {}},
    {"N/m", {.kg = 1, .s = -2}, {}},
    {"N.s/m", {.kg = 1, .s = -1}, {}},
    {"N.m", {.kg = 1, .m = 2, .s = -2}, {}},
    {"N.m/rad", {.kg = 1, .m = 2, .s = -2, .rad = -1}, {}},
    {"N.m.s/rad", {.kg = 1, .m = 2, .s = -1, .rad = -1}, {}},
    {"J", {.kg = 1, .m = 2, .s = -2}, {}},
    {"W", {.kg = 1, .m = 2, .s = -3}, kW},
    {"K", {.K = 1}, kK},
    {"1/K", {.K = -1}, {}},
    {"1/m2", {.m = -2}, {}},
    {"J/(kg.K)", {.m = 2, .s = -2, .K = -1}, {}},
    {"J/(kg.K2)", {.m = 2, .s = -2, .K = -2}, {}},
    {"W/K", {.kg = 1, .m = 2, .s = -3, .K = -1}, {}},
    {"W/(m.K)", {.kg = 1, .m = 1, .s = -3, .K = -1}, {}},
    {"W/(m2.K)", {.kg = 1, .s = -3, .K = -1}, {}},
};

}  // namespace

std::span<const UnitDefinition> knownUnits() { return kUnits; }

const UnitDefinition* findUnit(std::string_view name) {
  const auto it = std::find_if(std::begin(kUnits), std::end(kUnits),
                               [&](const UnitDefinition& u) { return u.name == name; });
  return it == std::end(kUnits) ? nullptr : &*it;
}

const DisplayUnit* findDisplayUnit(const UnitDefinition& unit, std::string_view name) {
  const auto it = std::find_if(unit.displayUnits.begin(), unit.displayUnits.end(),
                               [&](const DisplayUnit& d) { return d.name == name; });
  return it == unit.displayUnits.end() ? nullptr : &*it;
}

}  // namespace gp::md
