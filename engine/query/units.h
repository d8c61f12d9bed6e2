#pragma once

#include <optional>
#include <string_view>

#include "engine/query/ast.h"

namespace sherlock::query {

/// What a unit measures. Numbers compare only within one dimension.
enum class Dimension { kNone, kLength, kVolume, kMass, kAngle, kTime };

/// A unit a number may carry. Base units: m, m^3, kg, rad, s.
struct UnitInfo {
  std::string_view symbol;  // canonical spelling
  Dimension dimension;
  double to_base;  // factor from this unit to the base unit of its dimension
};

/// The unit spelled `symbol`: m, cm, mm, l, ml, cl, dl, kg, g, deg, rad, s, ms, or one of the
/// aliases L, mL, cL, dL (returned under their canonical lower-case symbol). nullptr if unknown.
const UnitInfo* FindUnit(std::string_view symbol);

/// The canonical unit symbols, comma-separated, for error messages.
std::string_view KnownUnits();

/// The dimension of `number` (kNone when it has no unit).
Dimension DimensionOf(const Number& number);

/// `number` in the base unit of its dimension (its plain value when it has no unit).
double InBaseUnit(const Number& number);

}  // namespace sherlock::query
