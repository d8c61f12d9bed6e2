#include "engine/pipeline/pipeline.h"

#include <gtest/gtest.h>

#include "test_annotators.h"

namespace sherlock {
namespace {

using testing::TestRegistry;

PipelineSpec Spec(std::vector<std::string> names) {
  PipelineSpec spec{"test", {}};
  for (auto& n : names) spec.steps.push_back({n, {}});
  return spec;
}

TEST(PipelineTest, MissingInputNamesBothAnnotatorsAndTheType) {
  auto p = Pipeline::Build(TestRegistry(), Spec({"Generator", "NeedsX", "MarkerX"}));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(p.status().message(),
            "pipeline 'test': annotator 'NeedsX' needs annotation 'TestMarkX' but no annotator "
            "before it produces it: 'MarkerX' produces it but comes after 'NeedsX'");
}

TEST(PipelineTest, MissingInputSuggestsTheRegisteredProducer) {
  auto p = Pipeline::Build(TestRegistry(), Spec({"Generator", "NeedsX"}));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().message(),
            "pipeline 'test': annotator 'NeedsX' needs annotation 'TestMarkX' but no annotator "
            "before it produces it: add 'MarkerX' before 'NeedsX'");
}

TEST(PipelineTest, UnknownAnnotatorAndParameterAreRejectedByName) {
  auto p = Pipeline::Build(TestRegistry(), Spec({"Generator", "Nope"}));
  EXPECT_EQ(p.status().message(), "pipeline 'test': unknown annotator 'Nope'");
  PipelineSpec spec = Spec({"Generator"});
  spec.steps[0].params["cuont"] = int64_t{2};
  p = Pipeline::Build(TestRegistry(), spec);
  EXPECT_EQ(p.status().message(),
            "pipeline 'test': annotator 'Generator' has no parameter 'cuont' (it takes: count)");
}

TEST(PipelineTest, DependenciesFollowDataAndTheHypothesisList) {
  auto p = Pipeline::Build(TestRegistry(),
                           Spec({"FrameLevel", "Generator", "MarkerX", "MarkerY", "NeedsX"}));
  ASSERT_TRUE(p.ok()) << p.status();
  const auto& s = p->steps();
  EXPECT_TRUE(s[0].depends_on.empty());                     // frame-level: independent
  EXPECT_TRUE(s[1].depends_on.empty());                     // generator: nothing before reads
  EXPECT_EQ(s[2].depends_on, (std::vector<int>{1}));        // reads the generator's hypotheses
  EXPECT_EQ(s[3].depends_on, (std::vector<int>{1}));        // independent of MarkerX
  EXPECT_EQ(s[4].depends_on, (std::vector<int>{1, 2, 3}));  // reads X, writes Y after MarkerY
}

}  // namespace
}  // namespace sherlock
