#include "engine/query/units.h"

#include <array>
#include <numbers>

namespace sherlock::query {
namespace {

constexpr std::array<UnitInfo, 13> kUnits = {{
    {"m", Dimension::kLength, 1.0},
    {"cm", Dimension::kLength, 1e-2},
    {"mm", Dimension::kLength, 1e-3},
    {"l", Dimension::kVolume, 1e-3},
    {"ml", Dimension::kVolume, 1e-6},
    {"cl", Dimension::kVolume, 1e-5},
    {"dl", Dimension::kVolume, 1e-4},
    {"kg", Dimension::kMass, 1.0},
    {"g", Dimension::kMass, 1e-3},
    {"deg", Dimension::kAngle, std::numbers::pi / 180.0},
    {"rad", Dimension::kAngle, 1.0},
    {"s", Dimension::kTime, 1.0},
    {"ms", Dimension::kTime, 1e-3},
}};

constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kAliases = {{
    {"L", "l"},
    {"mL", "ml"},
    {"cL", "cl"},
    {"dL", "dl"},
}};

}  // namespace

const UnitInfo* FindUnit(std::string_view symbol) {
  for (const auto& [alias, canonical] : kAliases) {
    if (symbol == alias) symbol = canonical;
  }
  for (const UnitInfo& unit : kUnits) {
    if (unit.symbol == symbol) return &unit;
  }
  return nullptr;
}

std::string_view KnownUnits() { return "m, cm, mm, l, ml, cl, dl, kg, g, deg, rad, s, ms"; }

Dimension DimensionOf(const Number& number) {
  const UnitInfo* unit = FindUnit(number.unit);
  return unit == nullptr ? Dimension::kNone : unit->dimension;
}

double InBaseUnit(const Number& number) {
  const UnitInfo* unit = FindUnit(number.unit);
  return unit == nullptr ? number.value : number.value * unit->to_base;
}

}  // namespace sherlock::query
