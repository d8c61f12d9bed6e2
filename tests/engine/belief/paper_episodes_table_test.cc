#include <gtest/gtest.h>

#include <cstdlib>

#include "annotators/register.h"
#include "engine/belief/paper_episodes.h"
#include "engine/pipeline/pipeline.h"
#include "engine/pipeline/pipeline_spec.h"

namespace sherlock {
namespace {

// CI's run of the whole `sherlock episodes` table at a reduced frame rate (2 Hz; the command runs
// 10 Hz, the daemon's rate) through the default continuous pipeline: the acceptance,
// episode by episode, on the held-out seed kPaperEpisodeHeldOutSeed (paper_episodes.h lists the
// tuning seeds). "Exactly the true objects" is scored one to one by place, not as a count: a lost
// object and a duplicate must not cancel out. SHERLOCK_EPISODE_RATE_HZ=10 runs it at the robot's
// rate (about five times as long: some 10 CPU minutes in the release build).
class PaperEpisodeTable : public testing::TestWithParam<int> {};

double EpisodeRateHz() {
  const char* rate = std::getenv("SHERLOCK_EPISODE_RATE_HZ");
  return rate != nullptr ? std::atof(rate) : 2.0;
}

TEST_P(PaperEpisodeTable, FiltersOnGiveTheTrueCountAndOffFewerSpuriousThanRoboSherlock) {
  const PaperEpisodeSpec& episode = PaperEpisodes()[GetParam()];
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  const double rate_hz = EpisodeRateHz();
  ASSERT_GT(rate_hz, 0.0) << "SHERLOCK_EPISODE_RATE_HZ must be a positive number of Hz";
  auto scene = MakePaperEpisodeScene(episode, kPaperEpisodeHeldOutSeed, rate_hz);
  ASSERT_TRUE(scene.ok()) << scene.status();
  BeliefStateOptions on;
  on.regions = PaperEpisodeRegions();
  BeliefStateOptions off = on;
  off.filters.blur = off.filters.camera_motion = off.filters.static_scene = false;
  off.filters.region_of_interest = false;

  auto with_on = RunEpisode(*scene, *pipeline, on, PaperEpisodeTaskRegions());
  ASSERT_TRUE(with_on.ok()) << with_on.status();
  EXPECT_EQ(with_on->true_objects, episode.objects);
  EXPECT_EQ(with_on->believed_objects, episode.objects);
  EXPECT_EQ(with_on->matched_one_to_one, episode.objects);
  EXPECT_TRUE(with_on->lost.empty()) << with_on->lost.front();
  EXPECT_TRUE(with_on->spurious.empty()) << with_on->spurious.front();
  // The episode holds what each filter is for: blurred frames of the fast head moves, frames of
  // the turning head, the still rest at the end, and the kitchen things on the sideboard beside
  // the pick and place's region.
  EXPECT_GT(with_on->frames_blurred + with_on->frames_camera_moving, 0);
  EXPECT_GT(with_on->frames_static, 0);
  EXPECT_GT(with_on->observations_outside_region, 0);

  auto with_off = RunEpisode(*scene, *pipeline, off, PaperEpisodeTaskRegions());
  ASSERT_TRUE(with_off.ok()) << with_off.status();
  // Spurious: believed beyond the true objects (one to one by place, so a lost object does not
  // hide one). More than none, fewer than RoboSherlock's.
  const int spurious = static_cast<int>(with_off->spurious.size());
  EXPECT_GT(spurious, 0);
  EXPECT_LT(spurious, episode.robosherlock_filters_off - episode.objects);
  EXPECT_EQ(with_off->believed_objects, with_off->matched_one_to_one + spurious);
  EXPECT_EQ(with_off->frames_used, with_off->frames);  // nothing filtered
  EXPECT_EQ(with_off->observations_outside_region, 0);
}

INSTANTIATE_TEST_SUITE_P(FourEpisodes, PaperEpisodeTable, testing::Values(0, 1, 2, 3),
                         [](const testing::TestParamInfo<int>& param_info) {
                           return std::to_string(PaperEpisodes()[param_info.param].objects) +
                                  "Objects";
                         });

}  // namespace
}  // namespace sherlock
