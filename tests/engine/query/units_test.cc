#include "engine/query/units.h"

#include <gtest/gtest.h>

namespace sherlock::query {
namespace {

TEST(UnitsTest, KnownUnitsAndAliases) {
  ASSERT_NE(FindUnit("cm"), nullptr);
  EXPECT_EQ(FindUnit("cm")->dimension, Dimension::kLength);
  EXPECT_EQ(FindUnit("L")->symbol, "l");
  EXPECT_EQ(FindUnit("mL")->symbol, "ml");
  EXPECT_EQ(FindUnit("deg")->dimension, Dimension::kAngle);
  EXPECT_EQ(FindUnit("xyz"), nullptr);
  EXPECT_EQ(FindUnit(""), nullptr);
  EXPECT_EQ(FindUnit("M"), nullptr);  // units are case-sensitive, but for the litre's L
}

TEST(UnitsTest, EveryListedUnitIsFound) {
  std::string_view list = KnownUnits();
  while (!list.empty()) {
    const std::size_t comma = list.find(", ");
    const std::string_view symbol = list.substr(0, comma);
    ASSERT_NE(FindUnit(symbol), nullptr) << symbol;
    EXPECT_EQ(FindUnit(symbol)->symbol, symbol);
    list = comma == std::string_view::npos ? std::string_view() : list.substr(comma + 2);
  }
}

TEST(UnitsTest, BaseUnits) {
  EXPECT_DOUBLE_EQ(InBaseUnit({5, "cm"}), 0.05);
  EXPECT_DOUBLE_EQ(InBaseUnit({2, "l"}), 0.002);
  EXPECT_DOUBLE_EQ(InBaseUnit({500, "ml"}), 0.0005);
  EXPECT_DOUBLE_EQ(InBaseUnit({180, "deg"}), 3.141592653589793);
  EXPECT_DOUBLE_EQ(InBaseUnit({250, "g"}), 0.25);
  EXPECT_DOUBLE_EQ(InBaseUnit({7, ""}), 7);
  EXPECT_EQ(DimensionOf({7, ""}), Dimension::kNone);
  EXPECT_EQ(DimensionOf({7, "ms"}), Dimension::kTime);
  EXPECT_EQ(DimensionOf({7, "dl"}), Dimension::kVolume);
}

}  // namespace
}  // namespace sherlock::query
