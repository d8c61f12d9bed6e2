// Supports and support assignment on the built-in synthetic scenes (engine/scene), tuning seeds
// only.

#include <gtest/gtest.h>

#include <iterator>
#include <map>

#include "annotators/evaluation/synthetic_evaluation.h"
#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline_spec.h"
#include "engine/scene/builtin_scenes.h"
#include "tests/annotators/synthetic_tuning.h"

namespace sherlock {
namespace {

using testing::ContinuousPipeline;

constexpr double kTopFloor_m = 1.30;  // the scene's `floors` (1.28 to 1.30: boards are 2 cm thick)

// The shelf's top floor (z 1.30) is above the camera (z 1.1), so only its underside and front edge
// are seen, and the products on it are seen above that edge. The pasta boxes on the top floor stood
// on the floor below (z 0.9), 40 cm under their lowest point: pasta#0, of which the camera sees the
// lowest 3 cm above the top floor's front edge, came out 0.43 m tall and "big". The top floor is a
// support (its underside raised to the board's top, seen as the top of its front face), and what is
// seen above it, over it, stands on it.
TEST(SyntheticSupports, ProductsOnAFloorAboveTheCameraStandOnIt) {
  auto scene = LoadBuiltinScene("supermarket-shelf");
  ASSERT_TRUE(scene.ok()) << scene.status();
  uint16_t pasta = 0;
  for (const SceneObject& o : scene->objects) {
    if (o.id == "pasta#0") pasta = o.label;
  }
  ASSERT_NE(pasta, 0) << "no pasta#0 in the scene";
  int frames = 0;
  auto inspect = [&](const std::string&, uint64_t seed, const Cas& cas) {
    ++frames;
    const auto planes = cas.View<SupportPlanes>(kPlanesView);
    ASSERT_NE(planes, nullptr);
    ASSERT_TRUE(cas.frame().X_WC.has_value());
    const Eigen::Isometry3f X_WC = cas.frame().X_WC->cast<float>();
    // The hypothesis holding most of pasta#0's pixels.
    const LabelImage& labels = cas.frame().ground_truth->labels;
    const Hypothesis* best = nullptr;
    size_t best_held = 0;
    for (const Hypothesis& hyp : cas.hypotheses()) {
      size_t held = 0;
      for (int32_t i : hyp.pixels()) held += labels.data()[i] == pasta ? 1 : 0;
      if (held > best_held) best_held = held, best = &hyp;
    }
    ASSERT_NE(best, nullptr) << "seed " << seed << ": pasta#0 is in no hypothesis";
    const auto* cluster = best->Get<Cluster>();
    ASSERT_NE(cluster, nullptr);
    ASSERT_GE(cluster->support_index, 0);
    ASSERT_LT(static_cast<size_t>(cluster->support_index), planes->planes.size());
    const SupportPlane& support = planes->planes[cluster->support_index];
    // The support's level where pasta#0 stands, in the world (its normal is up there).
    const Eigen::Vector3f c_C = cluster->centroid_C.cast<float>();
    const Eigen::Vector3f on_support_C = c_C - support.HeightOf(c_C) * support.normal_C;
    EXPECT_NEAR((X_WC * on_support_C).z(), kTopFloor_m, 0.01)
        << "seed " << seed << ": pasta#0 stands on the wrong support";
    const auto* geometry = best->Get<Geometry>();
    ASSERT_NE(geometry, nullptr);
    // 3 cm of it are in view (the frame's top edge cuts it off); it measured 0.43 m before.
    EXPECT_LT(geometry->height_above_support_m, 0.05) << "seed " << seed;
  };
  auto report = testing::OnTuningSeeds({"supermarket-shelf"}, inspect);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(frames, 3);
}

// The breakfast counter's drawer handles (tops at z 0.75, 2 cm deep, 12 cm wide) are no support.
// Their tops and the strip of the drawer fronts 3.5 cm behind them, within the inlier distance of
// the handles' plane, had a hull of 0.041 m^2 (min_area_m2 0.04) on seed 103 (and 110, 9002, where
// the fronts' strip above it came out as two "furniture" hypotheses); the handles' tops alone
// cover 0.010. Only the counter top is in view as a support.
TEST(SyntheticSupports, DrawerHandlesAreNoSupport) {
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  int frames = 0;
  auto inspect = [&](const std::string&, uint64_t seed, const Cas& cas) {
    ++frames;
    const auto planes = cas.View<SupportPlanes>(kPlanesView);
    ASSERT_NE(planes, nullptr);
    ASSERT_TRUE(cas.frame().X_WC.has_value());
    const Eigen::Isometry3f X_WC = cas.frame().X_WC->cast<float>();
    ASSERT_GE(planes->planes.size(), 1u);
    for (const SupportPlane& plane : planes->planes) {
      EXPECT_NEAR((X_WC * plane.centroid_C).z(), 0.85, 0.02)
          << "seed " << seed << ": a support of " << plane.inlier_pixels.size()
          << " px that is not the counter top";
    }
  };
  auto report = testing::OnTuningSeeds({"breakfast"}, inspect);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(frames, 3);
}

}  // namespace
}  // namespace sherlock
