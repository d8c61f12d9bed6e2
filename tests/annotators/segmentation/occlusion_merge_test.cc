// The merge steps of the cluster extraction (annotators/segmentation/occlusion_merge.h) and the
// support-inlier test (support_inliers.h): pieces of different objects stay apart, pieces of a
// support are no object.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "annotators/evaluation/synthetic_evaluation.h"
#include "annotators/segmentation/support_inliers.h"
#include "tests/annotators/synthetic_tuning.h"

namespace sherlock {
namespace {

// Detergent bottles stand in rows one behind the other on the shelf's lowest floor, touching:
// between two of them the depth is continuous at a concave crease, and they agree in colour. On
// seed 105 the shoulders of four back-row bottles, seen past the front bottles' necks, were joined
// across those creases into one extra hypothesis at (-0.08 0.41 0.27). Their footprints lie a
// bottle's diameter apart; a bowl's inside and outside share one. No detergent fragment is an
// extra hypothesis there, every counted bottle is found and none is sized wrong.
TEST(OcclusionMerge, BottlesOneBehindTheOtherStayApart) {
  auto report = testing::OnSeeds({"supermarket-shelf"}, {105});
  ASSERT_TRUE(report.ok()) << report.status();
  for (const SyntheticExtraHypothesis& extra : report->extras) {
    EXPECT_EQ(extra.shows.rfind("detergent", 0), std::string::npos)
        << "extra hypothesis at " << extra.centroid_W.transpose() << ", " << extra.pixels
        << " px, shows " << extra.shows;
  }
  int detergents = 0;
  for (const SyntheticObjectResult& object : report->objects) {
    if (object.id.rfind("detergent", 0) != 0) continue;
    ++detergents;
    EXPECT_TRUE(object.found) << object.id << ": " << object.miss_reason;
    if (object.size_scored()) {
      EXPECT_EQ(object.size, object.want_size) << object.id;
    }
  }
  EXPECT_GE(detergents, 5);  // the front bottles of the facings in view
}

// A bottle's neck and cap, cut from its body by the depth jump at the shoulder, crown it even when
// the neck's lowest pixels lie 2.2 cm below the body's highest, on the shoulder's slope: on check
// seed 196 the front bottle of the shelf's first facing (detergent#0, 28 cm, its cap in view) came
// out 20 cm tall, "medium", with its neck a hypothesis of its own.
TEST(OcclusionMerge, ANeckBeginningOnTheShouldersSlopeCrownsItsBottle) {
  auto report = testing::OnSeeds({"supermarket-shelf"}, {196});
  ASSERT_TRUE(report.ok()) << report.status();
  const SyntheticObjectResult* bottle = nullptr;
  for (const SyntheticObjectResult& object : report->objects) {
    if (object.id == "detergent#0") bottle = &object;
  }
  ASSERT_NE(bottle, nullptr) << "detergent#0 is no longer counted on seed 196";
  ASSERT_TRUE(bottle->found) << bottle->miss_reason;
  ASSERT_TRUE(bottle->size_scored());
  EXPECT_EQ(bottle->size, "big");
}

// A part most of whose pixels are inliers of another support is that support's surface: the right
// end of shelf floor 1 (seeds 104 and 121), within the hull of floor 0 and 40 cm above it.
TEST(SupportInliers, APartMostlyOnAnotherSupportIsThatSupport) {
  std::vector<int8_t> inlier_of(10, -1);
  for (int i = 0; i < 6; ++i) inlier_of[i] = 1;  // six of ten pixels lie on support 1
  inlier_of[6] = 0;                              // one on support 0, the part's own
  std::vector<int32_t> part(10);
  for (int i = 0; i < 10; ++i) part[i] = i;
  EXPECT_TRUE(MostlyOnAnotherSupport(part, /*support=*/0, inlier_of));
  // On its own support's surface a part is judged by the other steps (a plate lies on the table).
  EXPECT_FALSE(MostlyOnAnotherSupport(part, /*support=*/1, inlier_of));
  // Half is not most.
  std::vector<int32_t> half = {0, 1, 2, 7, 8, 9};
  EXPECT_FALSE(MostlyOnAnotherSupport(half, /*support=*/0, inlier_of));
  EXPECT_FALSE(MostlyOnAnotherSupport({}, /*support=*/0, inlier_of));
}

}  // namespace
}  // namespace sherlock
