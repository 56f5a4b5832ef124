// The SI units an FMU of this project may use, with their FMI 2.0 <BaseUnit> exponents and
// the display units offered to people (rpm, bar, L/min, degC, ...). One immutable table,
// so every FMU spells and converts units the same way.
#pragma once

#include <span>
#include <string_view>

namespace gp::md {

// FMI 2.0 <BaseUnit>: value_in_SI_base_units = factor * value_in_unit + offset.
struct BaseUnit {
  int kg = 0;
  int m = 0;
  int s = 0;
  int A = 0;
  int K = 0;
  int mol = 0;
  int cd = 0;
  int rad = 0;
  double factor = 1.0;
  double offset = 0.0;
};

// FMI 2.0 <DisplayUnit>: display_value = factor * value_in_unit + offset.
struct DisplayUnit {
  std::string_view name;
  double factor = 1.0;
  double offset = 0.0;
};

struct UnitDefinition {
  std::string_view name;
  BaseUnit base;
  std::span<const DisplayUnit> displayUnits;
};

// Every known unit, in a fixed order (the order of <UnitDefinitions>).
std::span<const UnitDefinition> knownUnits();
// nullptr when the name is not a known unit.
const UnitDefinition* findUnit(std::string_view name);
// nullptr when the unit offers no display unit of that name.
const DisplayUnit* findDisplayUnit(const UnitDefinition& unit, std::string_view name);

constexpr double toDisplay(const DisplayUnit& d, double value) {
  return d.factor * value + d.offset;
}
constexpr double fromDisplay(const DisplayUnit& d, double displayValue) {
  return (displayValue - d.offset) / d.factor;
}

}  // namespace gp::md
