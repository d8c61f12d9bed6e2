// Annotation fusion on real pipeline output: the paper's episodes of seeds never used to learn the
// shipped reliabilities (config/reliabilities.yaml: seeds 1-8), through the continuous pipeline
// plus the second colour and shape experts. CI's reduced run of `sherlock fusion`.

#include <gtest/gtest.h>

#include "annotators/register.h"
#include "engine/belief/fusion_evaluation.h"
#include "engine/belief/paper_episodes.h"
#include "engine/pipeline/pipeline.h"
#include "engine/pipeline/pipeline_spec.h"

namespace sherlock {
namespace {

TEST(FusionOnEpisodes, FusedAttributesAreAtLeastAsAccurateAsTheBestSingleExpert) {
  auto reliabilities =
      ExpertReliabilities::Load(std::string(SHERLOCK_SOURCE_DIR) + "/config/reliabilities.yaml");
  ASSERT_TRUE(reliabilities.ok()) << reliabilities.status();
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  spec->steps.push_back({"ColorPrototype", {}});
  spec->steps.push_back({"FootprintShape", {}});
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  FusionScorer scorer(*reliabilities);
  for (uint64_t seed : {1001, 1002}) {
    auto scene = MakePaperEpisodeScene(PaperEpisodes()[seed % 4], seed, 1.0);
    ASSERT_TRUE(scene.ok()) << scene.status();
    auto used = ForEachLabelledFrame(*scene, *pipeline,
                                     [&](const std::vector<LabelledVotes>& v) { scorer.Add(v); });
    ASSERT_TRUE(used.ok()) << used.status();
    EXPECT_GT(*used, 3);
    scorer.EndScene();
  }
  const std::string table = FormatFusionScores(scorer.scores());
  for (const char* type : {"SemanticColor", "Shape"}) {
    ASSERT_TRUE(scorer.scores().count(type)) << table;
    const TypeScore& score = scorer.scores().at(type);
    ASSERT_GE(score.single_per_object.size(), 2u) << type << ": two experts\n" << table;
    EXPECT_GE(score.fused_per_object.total, 15) << table;
    for (const auto& [source, tally] : score.single_per_object) {
      EXPECT_GE(score.fused_per_object.accuracy(), tally.accuracy())
          << type << " fused vs " << source << "\n"
          << table;
    }
  }
}

}  // namespace
}  // namespace sherlock
