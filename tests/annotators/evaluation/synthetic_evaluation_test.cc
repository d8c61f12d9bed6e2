// The scoring rules of the synthetic evaluation (annotators/evaluation/synthetic_evaluation.h):
// which objects' sizes can be told from the view at all.

#include "annotators/evaluation/synthetic_evaluation.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "tests/annotators/synthetic_tuning.h"

namespace sherlock {
namespace {

// The objects of `report` by "<scene>/<id>", on one seed.
std::map<std::string, const SyntheticObjectResult*> ById(const SyntheticReport& report,
                                                         uint64_t seed) {
  std::map<std::string, const SyntheticObjectResult*> out;
  for (const SyntheticObjectResult& o : report.objects) {
    if (o.seed == seed) out[o.scene + "/" + o.id] = &o;
  }
  return out;
}

// Tea boxes pushed flush one behind the other in a shelf row meet along seams the view does not
// show (one magenta top, no step in depth): the front box of a row of two or four is flush, and
// its size is not scored. The single box of the third facing, the cans (whose rims meet those
// behind them along a short stretch) and the bowl on the breakfast plate are not.
TEST(SyntheticEvaluation, AFlushRowHidesTheSizeOfItsFrontProduct) {
  auto report = testing::OnTuningSeeds({"supermarket-shelf", "breakfast"});
  ASSERT_TRUE(report.ok()) << report.status();
  const uint64_t seed = kSyntheticTuningSeeds[0];
  const auto objects = ById(*report, seed);
  for (const char* id : {"tea#0", "tea#1", "tea#2", "can#0", "can#5", "detergent#0"}) {
    ASSERT_EQ(objects.count(std::string("supermarket-shelf/") + id), 1u)
        << id << " is no longer counted on seed " << seed;
  }
  EXPECT_TRUE(objects.at("supermarket-shelf/tea#0")->flush);
  EXPECT_TRUE(objects.at("supermarket-shelf/tea#1")->flush);
  EXPECT_FALSE(objects.at("supermarket-shelf/tea#2")->flush);
  EXPECT_FALSE(objects.at("supermarket-shelf/can#0")->flush);
  EXPECT_FALSE(objects.at("supermarket-shelf/can#5")->flush);
  EXPECT_FALSE(objects.at("supermarket-shelf/detergent#0")->flush);
  int breakfast = 0;
  for (const auto& [key, o] : objects) {
    if (key.rfind("breakfast/", 0) != 0) continue;
    ++breakfast;
    EXPECT_FALSE(o->flush) << key;
  }
  EXPECT_GE(breakfast, 3);
  // A flush object's size is outside the share, and the report says how many there were.
  const auto* tea = objects.at("supermarket-shelf/tea#1");
  ASSERT_TRUE(tea->found);
  EXPECT_FALSE(tea->size_scored());
  EXPECT_FALSE(tea->size_ok());
  EXPECT_GE(report->flush_matched(), 2);
  EXPECT_NE(FormatSyntheticReport(*report, false).find("flush with another one"),
            std::string::npos);
}

// The details say what else a matched object's hypothesis holds, so that a wrong size names its
// cause: the front tea box of a row of four holds the boxes behind it.
TEST(SyntheticEvaluation, AWrongSizeSaysWhatElseItsHypothesisHolds) {
  auto report = testing::OnTuningSeeds({"supermarket-shelf"});
  ASSERT_TRUE(report.ok()) << report.status();
  const auto objects = ById(*report, kSyntheticTuningSeeds[0]);
  ASSERT_EQ(objects.count("supermarket-shelf/tea#1"), 1u);
  const auto* tea = objects.at("supermarket-shelf/tea#1");
  ASSERT_TRUE(tea->found);
  EXPECT_NE(tea->also_holds.find("tea#1/1"), std::string::npos) << tea->also_holds;
}

}  // namespace
}  // namespace sherlock
