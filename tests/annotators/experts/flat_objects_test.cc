// FlatObjects on the breakfast scene, rendered with seeds never used while building it. The knife
// lies flat, 1.2 cm high: OrganizedClusters joins its top (the pixels above 8 mm, a tiny
// fragment) to the plate beside it, and SupportPlanes' 1.2 cm inlier distance leaves only half to
// three quarters of its pixels on the counter. Measured before the fix on seeds 6101-6120: no
// hypothesis of the knife on any of them. The spoon (1.5 cm) is a 3D cluster of its own. The
// segmenter runs where the planner puts it, after the 3D clusters and before the annotators that
// describe the hypotheses.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "engine/cas/annotations.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

using testing::MajorityLabel;
using testing::TruthOf;

// The continuous pipeline with FlatObjects right after OrganizedClusters.
PipelineSpec WithFlatObjects() {
  PipelineSpec spec = testing::ContinuousPlus({});
  auto at = std::find_if(spec.steps.begin(), spec.steps.end(),
                         [](const StepSpec& s) { return s.annotator == "OrganizedClusters"; });
  EXPECT_NE(at, spec.steps.end());
  if (at != spec.steps.end()) spec.steps.insert(at + 1, StepSpec{"FlatObjects", {}});
  return spec;
}

// The hypotheses (of any generator) that cover mostly the object of class `class_name`.
std::vector<const Hypothesis*> HypothesesOf(const Cas& cas, const std::string& class_name) {
  std::vector<const Hypothesis*> out;
  for (const Hypothesis& h : cas.hypotheses()) {
    const GroundTruthObject* truth = TruthOf(cas, MajorityLabel(cas, h));
    if (truth != nullptr && truth->class_name == class_name) out.push_back(&h);
  }
  return out;
}

TEST(FlatObjects, TheKnifeAndTheSpoonAreOneHypothesisEachOnEverySeedOfTheBreakfastScene) {
  const PipelineSpec spec = WithFlatObjects();
  int knives = 0, spoons = 0, knives_by_flat = 0, spoons_by_flat = 0, seeds = 0;
  for (uint64_t seed = 6101; seed <= 6120; ++seed) {
    auto cas = testing::RunOnScene("breakfast", seed, spec);
    ASSERT_NE(cas, nullptr);
    ++seeds;
    for (const char* cls : {"Knife", "Spoon"}) {
      const auto found = HypothesesOf(*cas, cls);
      // One hypothesis for the whole object: it is blue and flat, and most of its 18 (16) cm.
      ASSERT_LE(found.size(), 1u) << cls << " in pieces, seed " << seed;
      if (found.empty()) {
        ADD_FAILURE() << "no hypothesis of the " << cls << ", seed " << seed;
        continue;
      }
      const Hypothesis& h = *found.front();
      EXPECT_EQ(h.Get<SemanticColor>()->color, "blue") << cls << ", seed " << seed;
      EXPECT_EQ(h.Get<Shape>()->shape, "flat") << cls << ", seed " << seed;
      EXPECT_GT(h.Get<Geometry>()->extent_m.head<2>().maxCoeff(), 0.12) << cls << ", seed " << seed;
      const bool flat_objects = h.Get<Cluster>()->source == "FlatObjects";
      (std::string(cls) == "Knife" ? knives : spoons) += 1;
      (std::string(cls) == "Knife" ? knives_by_flat : spoons_by_flat) += flat_objects ? 1 : 0;
    }
  }
  std::printf(
      "breakfast, %d seeds: knife found %d (by FlatObjects %d), spoon found %d (by FlatObjects "
      "%d)\n",
      seeds, knives, knives_by_flat, spoons, spoons_by_flat);
  EXPECT_EQ(knives_by_flat, seeds) << "the knife is FlatObjects' to find, not the 3D clusters'";
}

}  // namespace
}  // namespace sherlock
