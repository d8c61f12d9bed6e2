// Object parts on the built-in scenes (render seeds never used while building the experts):
// caps of bottles (CapDetector) and the handle of the breakfast cup (CupHandle), against the
// scene's ground truth, each on the object's true region after the cylinder fit.

#include <gtest/gtest.h>

#include <cstdio>

#include "engine/cas/annotations.h"
#include "engine/scene/builtin_scenes.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

constexpr uint64_t kSeeds[] = {7301, 7302, 7303};

// The part hypotheses CapDetector added, as (class, world centre).
std::vector<std::pair<std::string, Eigen::Vector3d>> Parts(const Cas& cas) {
  std::vector<std::pair<std::string, Eigen::Vector3d>> out;
  for (const Hypothesis& h : cas.hypotheses()) {
    const auto* d = h.Get<Detection>();
    const auto* pose = h.Get<Pose>();
    if (d == nullptr || d->source != "CapDetector" || pose == nullptr || !pose->has_world) continue;
    out.push_back({h.Get<Classification>()->class_name, pose->X_WO.translation()});
  }
  return out;
}

TEST(CapDetector, CapsOfTheChemistryLabBottles) {
  auto scene = LoadBuiltinScene("chemistry-lab");
  ASSERT_TRUE(scene.ok()) << scene.status();
  int bottles = 0, found = 0, extra = 0;
  double worst = 0;
  for (uint64_t seed : kSeeds) {
    auto cas = testing::RunExpertsOnTruth("chemistry-lab", seed, {"Bottle", "Tube"},
                                          {"SacModelFitter", "CapDetector"});
    ASSERT_NE(cas, nullptr);
    std::vector<bool> used;
    const auto parts = Parts(*cas);
    used.assign(parts.size(), false);
    for (const SceneObject& o : scene->objects) {
      if (o.kind != ObjectKind::kBottle) continue;
      ++bottles;
      // The cap: the top 12% of the bottle, half its radius.
      const Eigen::Vector3d cap_W = o.X_WO * Eigen::Vector3d(0, 0, 0.44 * o.extent_m.z());
      for (size_t k = 0; k < parts.size(); ++k) {
        const double d = (parts[k].second - cap_W).norm();
        if (used[k] || d > 0.02) continue;
        used[k] = true;
        ++found;
        worst = std::max(worst, d);
        EXPECT_EQ(parts[k].first, "Cap") << o.id;
        break;
      }
    }
    for (bool u : used) extra += !u;
  }
  std::printf("caps: %d bottles, %d caps found, %d parts elsewhere, worst %.1f mm\n", bottles,
              found, extra, worst * 1000);
  ASSERT_GT(bottles, 0);
  EXPECT_EQ(found, bottles);
  EXPECT_EQ(extra, 0) << "a tube (one colour, one radius) has no cap";
}

TEST(CupHandle, TheBreakfastCupsHandle) {
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  const SceneObject* cup = scene->FindObject("cup");
  ASSERT_NE(cup, nullptr);
  // The handle block: on the cup's +x side, 1 cm outside its wall (engine/scene/scene.cc).
  const double r = cup->extent_m.x() / 2, hz = cup->extent_m.z() / 2;
  const Eigen::Vector3d handle_W = cup->X_WO * Eigen::Vector3d(r + 0.01, 0, 0.05 * hz);
  int found = 0, by_handle_detector = 0;
  double worst = 0;
  for (uint64_t seed : kSeeds) {
    auto cas = testing::RunExpertsOnTruth("breakfast", seed, {"Cup"},
                                          {"SacModelFitter", "CupHandle", "HandleDetector"});
    ASSERT_NE(cas, nullptr);
    const Eigen::Isometry3d& X_WC = *cas->frame().X_WC;
    for (const Hypothesis& h : cas->hypotheses()) {
      const auto* grasp = h.Get<GraspPoints>();
      if (grasp == nullptr || grasp->points_C.empty()) continue;
      const double d = (X_WC * grasp->points_C[0] - handle_W).norm();
      if (grasp->source == "HandleDetector") {
        by_handle_detector += d < 0.03;
        continue;
      }
      ASSERT_EQ(grasp->on, "handle");
      EXPECT_LT(d, 0.015) << "seed " << seed;
      // Approached towards the cup's axis, horizontally.
      const Eigen::Vector3d approach_W = X_WC.linear() * grasp->approach_C[0];
      EXPECT_LT(std::abs(approach_W.z()), 0.2);
      EXPECT_GT(approach_W.dot((cup->X_WO.translation() - handle_W).normalized()), 0.8);
      ++found;
      worst = std::max(worst, d);
    }
  }
  std::printf("cup handle: found on %d of %zu renders (worst %.1f mm); HandleDetector: %d\n", found,
              std::size(kSeeds), worst * 1000, by_handle_detector);
  EXPECT_EQ(found, static_cast<int>(std::size(kSeeds)));
}

}  // namespace
}  // namespace sherlock
