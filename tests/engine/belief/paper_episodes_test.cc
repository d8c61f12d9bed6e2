#include "engine/belief/paper_episodes.h"

#include <gtest/gtest.h>

#include "annotators/register.h"
#include "engine/pipeline/pipeline.h"
#include "engine/pipeline/pipeline_spec.h"

namespace sherlock {
namespace {

// The 9-object episode at 2 Hz, filters on, on the held-out seed (paper_episodes.h), through the
// default continuous pipeline: the part of paper_episodes_table_test that the ASan stage runs
// (the whole table is release_only: see CMakeLists.txt).
TEST(PaperEpisodes, NineObjectsAtAReducedRateGiveTheTrueObjectsWithFilters) {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  auto scene = MakePaperEpisodeScene(PaperEpisodes()[0], kPaperEpisodeHeldOutSeed, 2.0);
  ASSERT_TRUE(scene.ok()) << scene.status();
  BeliefStateOptions on;
  on.regions = PaperEpisodeRegions();
  auto with_filters = RunEpisode(*scene, *pipeline, on, PaperEpisodeTaskRegions());
  ASSERT_TRUE(with_filters.ok()) << with_filters.status();
  EXPECT_EQ(with_filters->true_objects, 9);
  EXPECT_EQ(with_filters->believed_objects, 9);
  EXPECT_EQ(with_filters->matched_one_to_one, 9);  // the right objects, not just their number
  EXPECT_LT(with_filters->frames_used, with_filters->frames);  // blurred frames were dropped
}

}  // namespace
}  // namespace sherlock
