// A count's region, (pose (x y z [qx qy qz qw])) and (width w): lengths in any length unit,
// plain numbers as metres; a number of another kind (a volume, a mass, an angle) is refused by
// name, as is a unit on the quaternion (issue 9).

#include "kb/planning/count_region.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/query/parser.h"

namespace sherlock::kb {
namespace {

using ::testing::HasSubstr;

Result<std::optional<CountRegion>> RegionOf(const std::string& attributes) {
  auto q = query::Parse("(count (an object (type 'AN1001') " + attributes + "))");
  EXPECT_TRUE(q.ok()) << q.status();
  if (!q.ok()) return q.status();
  return CountRegionOf(*std::get<query::TaskQuery>(q->body).target);
}

TEST(CountRegion, LengthsInAnyLengthUnit) {
  auto region = RegionOf("(pose (20cm 0.5 1100mm)) (width 30cm)");
  ASSERT_TRUE(region.ok()) << region.status();
  ASSERT_TRUE(region->has_value());
  EXPECT_DOUBLE_EQ((*region)->x, 0.2);
  EXPECT_DOUBLE_EQ((*region)->y, 0.5);
  EXPECT_DOUBLE_EQ((*region)->z, 1.1);
  EXPECT_DOUBLE_EQ((*region)->width_m, 0.3);
  auto paper = RegionOf("(pose (0.2 0.5 1.1 0 0 0 1)) (width 0.3)");
  ASSERT_TRUE(paper.ok()) << paper.status();
  EXPECT_DOUBLE_EQ((*paper)->width_m, 0.3);
}

TEST(CountRegion, AWidthThatIsNoLengthIsRefused) {
  auto volume = RegionOf("(pose (0.2 0.5 1.1)) (width 2l)");
  ASSERT_FALSE(volume.ok());
  EXPECT_EQ(volume.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(volume.status().message(), HasSubstr("(width w) is a length; l is not one"));
  EXPECT_FALSE(RegionOf("(pose (0.2 0.5 1.1)) (width 300g)").ok());
}

TEST(CountRegion, APositionThatIsNoLengthIsRefused) {
  auto angle = RegionOf("(pose (0.2 0.5 90deg)) (width 0.3)");
  ASSERT_FALSE(angle.ok());
  EXPECT_THAT(angle.status().message(),
              HasSubstr("a position number of (pose ...) cannot be in deg"));
  auto quaternion = RegionOf("(pose (0.2 0.5 1.1 0 0 0 1m)) (width 0.3)");
  ASSERT_FALSE(quaternion.ok());
  EXPECT_THAT(quaternion.status().message(), HasSubstr("qx qy qz qw are plain numbers"));
}

}  // namespace
}  // namespace sherlock::kb
