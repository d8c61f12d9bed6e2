#include "engine/belief/belief_options.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace sherlock {
namespace {

TEST(BeliefOptions, EmptySectionKeepsDefaults) {
  auto options = ParseBeliefStateOptions(YAML::Load("{}"), "test: belief");
  ASSERT_TRUE(options.ok()) << options.status();
  EXPECT_DOUBLE_EQ(options->identity.gate_radius_m, 0.12);
  EXPECT_TRUE(options->filters.blur);
}

TEST(BeliefOptions, ReadsEveryKindOfKey) {
  auto options = ParseBeliefStateOptions(YAML::Load(R"(
identity: {gate_radius_m: 0.2, confirm_after: 5}
filters: {blur: false, min_blur_score: 12.5}
regions:
  - {name: counter, min: [0, 0, 0.8], max: [1, 1, 1.2]}
persist_dir: /tmp/x
)"),
                                         "test: belief");
  ASSERT_TRUE(options.ok()) << options.status();
  EXPECT_DOUBLE_EQ(options->identity.gate_radius_m, 0.2);
  EXPECT_EQ(options->identity.confirm_after, 5);
  EXPECT_FALSE(options->filters.blur);
  EXPECT_DOUBLE_EQ(options->filters.min_blur_score, 12.5);
  ASSERT_EQ(options->regions.size(), 1u);
  EXPECT_EQ(options->regions[0].name, "counter");
  EXPECT_TRUE(options->regions[0].Contains({0.5, 0.5, 1.0}));
  EXPECT_EQ(options->persist_dir, "/tmp/x");
}

TEST(BeliefOptions, ErrorsNameTheKey) {
  auto unknown = ParseBeliefStateOptions(YAML::Load("filters: {blurr: true}"), "cfg: belief");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().message(),
            "cfg: belief.filters.blurr: unknown key (known: blur, camera_motion, "
            "max_rotation_rad_per_s, max_translation_m_per_s, min_blur_score, region_of_interest, "
            "static_changed_share, static_depth_change_m, static_scene)");
  auto bad = ParseBeliefStateOptions(YAML::Load("identity: {gate_radius_m: far}"), "cfg: belief");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(),
            "cfg: belief.identity.gate_radius_m: cannot read 'far' as a number");
  auto region = ParseBeliefStateOptions(
      YAML::Load("regions: [{name: a, min: [0, 0], max: [1, 1, 1]}]"), "cfg: belief");
  ASSERT_FALSE(region.ok());
  EXPECT_EQ(region.status().message(), "cfg: belief.regions[0].min: expected [x, y, z] in metres");
}

TEST(BeliefOptions, TheShippedConfigParses) {
  auto options = LoadBeliefStateOptions(std::string(SHERLOCK_SOURCE_DIR) + "/config/belief.yaml");
  ASSERT_TRUE(options.ok()) << options.status();
}

}  // namespace
}  // namespace sherlock
