// The continuous pipeline on the labelled mOSD learn scenes: keeps the figures `sherlock evaluate`
// prints from sliding back. Thresholds are the figures the code reaches now, rounded down.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "annotators/evaluation/mosd_evaluation.h"
#include "annotators/register.h"

namespace sherlock {
namespace {

const std::string kFolder = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn";

std::vector<MosdSceneResult> RunAll() {
  EXPECT_TRUE(std::filesystem::exists(kFolder + "/learn0.pcd"))
      << "mOSD data missing: expected " << kFolder << "/learn0..44.pcd (see ../shared/data)";
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  EXPECT_TRUE(spec.ok()) << spec.status();
  if (!spec.ok()) return {};
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  EXPECT_TRUE(pipeline.ok()) << pipeline.status();
  if (!pipeline.ok()) return {};
  Executor executor;
  std::vector<int> scenes;
  for (int i = 0; i <= 44; ++i) scenes.push_back(i);
  // SHERLOCK_MOSD_VERBOSE=1 prints each scene's labelled objects and hypotheses.
  const bool verbose = std::getenv("SHERLOCK_MOSD_VERBOSE") != nullptr;
  auto inspect = [&](const MosdSceneResult& r, const Cas& cas) {
    if (!verbose) return;
    std::printf("learn%d %s objects %d hyps %d matched %d\n", r.index, r.category.c_str(),
                r.counts.truth, r.counts.hypotheses, r.counts.matched);
    for (const LabelledObject& o : MosdObjects(cas.frame())) {
      std::printf("  truth %d at %+.3f %+.3f %+.3f (%zu px)\n", o.object_id, o.centroid_C.x(),
                  o.centroid_C.y(), o.centroid_C.z(), o.pixel_count);
    }
    const auto centroids = HypothesisCentroids(cas);
    for (size_t i = 0; i < centroids.size(); ++i) {
      const Hypothesis& h = cas.hypotheses()[i];
      std::printf("  hyp at %+.3f %+.3f %+.3f (%zu px) roi %d %d %d %d\n", centroids[i].x(),
                  centroids[i].y(), centroids[i].z(), h.pixels().size(), h.roi().x, h.roi().y,
                  h.roi().width, h.roi().height);
    }
  };
  auto results = EvaluateMosd(kFolder, *pipeline, executor, scenes, inspect);
  EXPECT_TRUE(results.ok()) << results.status();
  if (!results.ok()) return {};
  std::printf("%s", FormatMosdReport(*results).c_str());
  return *results;
}

const MosdSummary& Find(const std::vector<std::pair<std::string, MosdSummary>>& s,
                        const std::string& category) {
  for (const auto& [name, summary] : s) {
    if (name == category) return summary;
  }
  static const MosdSummary none;
  return none;
}

// Figures reached when the parameters were frozen (odd scenes: recall 0.964, precision 0.964;
// boxes 0.944/1.0, stacked 1.0/1.0, occluded 1.0/1.0, cylindric 0.95/0.905), as floors; raised in
// session 7 to 0.982/1.0 overall and cylindric 0.95/1.0.
TEST(MosdSegmentation, FiguresDoNotSlideBack) {
  const auto results = RunAll();
  ASSERT_EQ(results.size(), 45u);
  struct Floor {
    const char* category;
    double recall, precision;
  };
  const auto odd = SummarizeMosd(results, [](int i) { return i % 2 == 1; });
  for (const Floor& f :
       {Floor{"all", 0.98, 0.99}, Floor{"boxes", 0.94, 1.0}, Floor{"stacked", 1.0, 1.0},
        Floor{"occluded", 1.0, 1.0}, Floor{"cylindric", 0.95, 0.99}}) {
    const MosdSummary& s = Find(odd, f.category);
    EXPECT_GE(s.counts.recall(), f.recall) << "odd scenes, " << f.category;
    EXPECT_GE(s.counts.precision(), f.precision) << "odd scenes, " << f.category;
  }
  EXPECT_GE(Find(odd, "all").exact_share(), 0.95);
  const auto even = SummarizeMosd(results, [](int i) { return i % 2 == 0; });
  // Session 7 (parts joined at a crease take the union's footprint): even recall 0.964 -> 0.946
  // (learn8's two boxes side by side are one), precision 0.947 -> 0.981; odd precision 0.965 ->
  // 1.000 and exact counts 0.864 -> 0.955.
  EXPECT_GE(Find(even, "all").counts.recall(), 0.94);
  EXPECT_GE(Find(even, "all").counts.precision(), 0.98);
}

TEST(MosdCategory, FollowsTheDatasetsNumbering) {
  EXPECT_EQ(MosdCategory(0), "boxes");
  EXPECT_EQ(MosdCategory(16), "boxes");
  EXPECT_EQ(MosdCategory(17), "stacked");
  EXPECT_EQ(MosdCategory(25), "occluded");
  EXPECT_EQ(MosdCategory(33), "cylindric");
  EXPECT_EQ(MosdCategory(45), "");
}

TEST(MatchCentroids, IsOneToOneWithinTheDistance) {
  const std::vector<Eigen::Vector3d> truth{{0, 0, 1}, {0.2, 0, 1}};
  const std::vector<Eigen::Vector3d> hyps{{0.01, 0, 1}, {0.02, 0, 1}, {0.5, 0, 1}};
  const MatchCounts c = MatchCentroids(truth, hyps, 0.05);
  EXPECT_EQ(c.truth, 2);
  EXPECT_EQ(c.hypotheses, 3);
  EXPECT_EQ(c.matched, 1);  // both near hypotheses compete for the first object
  EXPECT_DOUBLE_EQ(c.recall(), 0.5);
}

}  // namespace
}  // namespace sherlock
