// OrganizedClusters on the supermarket shelf: what of the shelf itself it must not take for an
// object (the back panel between the products, the separators between the facings). Seeds from
// the extended tuning set (101-140).

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "annotators/evaluation/synthetic_evaluation.h"
#include "tests/annotators/synthetic_tuning.h"

namespace sherlock {
namespace {

Result<SyntheticReport> OnShelf(const std::vector<uint64_t>& seeds) {
  return testing::OnSeeds({"supermarket-shelf"}, seeds);
}

// Expects the front bottle of each named detergent facing counted and found on every seed.
void ExpectBottlesFound(const SyntheticReport& report, const std::vector<std::string>& ids,
                        size_t seeds) {
  for (const std::string& id : ids) {
    size_t counted = 0;
    for (const SyntheticObjectResult& o : report.objects) {
      if (o.id != id) continue;
      ++counted;
      EXPECT_TRUE(o.found) << "seed " << o.seed << ": " << id << " " << o.miss_reason;
    }
    EXPECT_EQ(counted, seeds) << id << " is not counted on every seed";
  }
}

// The shelf's back panel (its front face at y 0.49) seen between the detergent bottles of the
// lowest floor (z 0.1), up to where the floor above hides it (z 0.3): a plate about 20 cm tall
// whose outline is all depth jumps (the bottles beside it, the floor above's front edge) and the
// floor, so nothing of it runs on into furniture. It came out as a hypothesis ("background") on
// these seeds: between detergent#1 and #2 (x -0.24) on 106, between #0 and #1 (x -0.35) on 105,
// between #2 and #3 (x -0.01, with some of the floor in front of it) on 113. It is one vertical
// plane standing where what is seen of the floor ends; the bottles beside it, pushed to the back
// too, are round and stand in front of that.
TEST(OrganizedClusters, TheShelfsBackPanelBetweenBottlesIsNoObject) {
  const std::vector<uint64_t> seeds = {105, 106, 113};
  auto report = OnShelf(seeds);
  ASSERT_TRUE(report.ok()) << report.status();
  for (const SyntheticExtraHypothesis& extra : report->extras) {
    const Eigen::Vector3d& c = extra.centroid_W;
    EXPECT_FALSE(c.y() > 0.43 && c.z() < 0.3)
        << "seed " << extra.seed << ": a hypothesis at (" << c.transpose() << "), " << extra.pixels
        << " px, shows " << extra.shows << " at the back of the lowest floor";
  }
  ExpectBottlesFound(*report, {"detergent#0", "detergent#1", "detergent#2", "detergent#3"},
                     seeds.size());
}

// Separators (grey plates 1 cm wide, 5 cm tall, from the floor's front edge to its back) seen
// along their length on the lowest floor: on 112 (x 0.22) one separator with a blob of 69 px off
// it (a tenth of the part, but no plate) came out as a hypothesis ("furniture").
TEST(OrganizedClusters, SeparatorsOnTheLowestFloorAreNoObjects) {
  const std::vector<uint64_t> seeds = {112};
  auto report = OnShelf(seeds);
  ASSERT_TRUE(report.ok()) << report.status();
  for (const SyntheticExtraHypothesis& extra : report->extras) {
    const Eigen::Vector3d& c = extra.centroid_W;
    EXPECT_FALSE(extra.shows == "furniture" && c.z() < 0.16)
        << "seed " << extra.seed << ": a hypothesis at (" << c.transpose() << "), " << extra.pixels
        << " px, low on the lowest floor";
  }
  ExpectBottlesFound(*report, {"detergent#4", "detergent#5"}, seeds.size());
}

// The right end of shelf floor 1 (z 0.5), cut off from the rest of the floor's candidates by the
// products and separators on it, lies within the hull of floor 0 and 40 cm above it, under
// max_height_m: it stood as a "furniture" hypothesis at (0.45 0.18 0.50) on seeds 104 and 121,
// though nearly all of its pixels are floor 1's inliers (MostlyOnAnotherSupport). The cereal boxes
// standing on that floor are still found.
TEST(OrganizedClusters, AnotherSupportsSurfaceIsNoObject) {
  const std::vector<uint64_t> seeds = {104, 121};
  auto report = OnShelf(seeds);
  ASSERT_TRUE(report.ok()) << report.status();
  for (const SyntheticExtraHypothesis& extra : report->extras) {
    const Eigen::Vector3d& c = extra.centroid_W;
    EXPECT_FALSE(std::abs(c.z() - 0.5) < 0.03)
        << "seed " << extra.seed << ": a hypothesis at (" << c.transpose() << "), " << extra.pixels
        << " px, shows " << extra.shows << " at the level of floor 1";
  }
  ExpectBottlesFound(*report, {"cereal#0", "cereal#1", "cereal#2", "cereal#3", "cereal#4"},
                     seeds.size());
}

}  // namespace
}  // namespace sherlock
