// The breakfast counter's drawers in its semantic map (config/maps/breakfast.yaml: drawer_1 to
// drawer_3, left to right as the robot facing the counter sees them) and the handles
// HandleDetector finds: Location puts each on the drawer it sticks out of, though a handle has no
// Geometry box (nothing of it stands above a support) and so is placed at its Cluster's centroid.
// Render seeds 7201-7210, never used to build either. None of HandleDetector's hypotheses may be
// other than a handle of the ground truth (the counter top's front edge once was, on some seeds).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "engine/cas/annotations.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

// The continuous pipeline with HandleDetector after the 3D clusters and the breakfast map for
// Location, which the plan sorts after the detector (as the daemon's planned pipeline has them).
PipelineSpec HandlesThenLocation() {
  PipelineSpec spec = testing::ContinuousPlus({});
  auto at = std::find_if(spec.steps.begin(), spec.steps.end(),
                         [](const StepSpec& s) { return s.annotator == "OrganizedClusters"; });
  EXPECT_NE(at, spec.steps.end());
  if (at != spec.steps.end()) spec.steps.insert(at + 1, StepSpec{"HandleDetector", {}});
  bool located = false;
  for (StepSpec& step : spec.steps) {
    if (step.annotator != "Location") continue;
    step.params["map"] = std::string("maps/breakfast.yaml");
    located = true;
  }
  EXPECT_TRUE(located) << "the continuous pipeline has no Location step";
  return spec;
}

TEST(DrawerHandles, EachHandleIsOnItsDrawerNumberedLeftToRight) {
  const PipelineSpec spec = HandlesThenLocation();
  int located = 0, seeds = 0, not_handles = 0;
  for (uint64_t seed = 7201; seed <= 7210; ++seed) {
    Scene scene;
    auto cas = testing::RunOnScene("breakfast", seed, spec, &scene);
    ASSERT_NE(cas, nullptr);
    ++seeds;
    std::vector<Eigen::Vector3d> handles_W;
    for (const SceneFurniture& f : scene.furniture) {
      if (f.class_name == "Handle") handles_W.push_back(f.X_WF.translation());
    }
    ASSERT_EQ(handles_W.size(), 3u);
    std::sort(handles_W.begin(), handles_W.end(),
              [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() < b.x(); });
    ASSERT_TRUE(cas->frame().X_WC.has_value());
    std::vector<int> found(3, 0);
    for (const Hypothesis& h : cas->hypotheses()) {
      const Cluster* cluster = h.Get<Cluster>();
      if (cluster == nullptr || cluster->source != "HandleDetector") continue;
      const Eigen::Vector3d p_W = *cas->frame().X_WC * cluster->centroid_C;
      size_t nearest = 0;
      for (size_t k = 1; k < handles_W.size(); ++k) {
        if ((p_W - handles_W[k]).norm() < (p_W - handles_W[nearest]).norm()) nearest = k;
      }
      if ((p_W - handles_W[nearest]).norm() > 0.04) {
        ++not_handles;
        continue;
      }
      const Location* location = h.Get<Location>();
      ASSERT_NE(location, nullptr) << "seed " << seed << ": handle " << nearest + 1 << " unplaced";
      EXPECT_EQ(location->region, "drawer_" + std::to_string(nearest + 1)) << "seed " << seed;
      EXPECT_EQ(location->category, "Drawer") << "seed " << seed;
      ++found[nearest];
      ++located;
    }
    for (size_t k = 0; k < found.size(); ++k) {
      EXPECT_EQ(found[k], 1) << "seed " << seed << ": handle of drawer_" << k + 1;
    }
  }
  std::printf(
      "breakfast seeds 7201-7210: %d handles on their drawers (of %d), %d hypotheses of "
      "HandleDetector that are no handle\n",
      located, 3 * seeds, not_handles);
  EXPECT_EQ(not_handles, 0) << "the counter top's front edge or another surface taken for a handle";
}

}  // namespace
}  // namespace sherlock
