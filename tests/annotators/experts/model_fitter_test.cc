// SacModelFitter and ContainerOpening on the built-in scenes, render seeds never used while
// building them (the experts were written against seed 1 only): the cylinders of the cup, the
// bottles and the cans, their heights and volumes, and the openings at their tops (a
// bottle's cap is half its body's radius, a cup's rim is the cup's). Boxes get no cylinder. The
// chemistry lab's tubes (1.6 cm across) are below what the sensor model's noise lets it fit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/cas/annotations.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

using testing::ContinuousPlus;
using testing::MajorityLabel;
using testing::RunExpertsOnTruth;
using testing::RunOnScene;
using testing::TruthOf;

struct Expected {
  std::string scene;
  std::string class_name;
  double opening_share;  // opening radius / body radius
};

void CheckCylinder(const Cas& cas, const Hypothesis& hyp, const GroundTruthObject& truth,
                   double opening_share, const std::string& what) {
  const ModelFit* fit = hyp.Get<ModelFit>();
  ASSERT_NE(fit, nullptr) << what << ": no fit";
  const double radius = truth.extent_m.x() / 2, height = truth.extent_m.z();
  const Opening* opening = hyp.Get<Opening>();
  std::printf("%s: %s r %.4f (%.4f) h %.4f (%.4f) share %.2f opening %.4f (%.4f)\n", what.c_str(),
              fit->model.c_str(), fit->radius_m, radius, fit->height_m, height, fit->inlier_ratio,
              opening ? opening->radius_m : -1.0, radius * opening_share);
  EXPECT_EQ(fit->model, "cylinder") << what;
  // Seen from one side, a narrow can shows little of its arc: radii come out up to 17% short.
  EXPECT_NEAR(fit->radius_m, radius, 0.2 * radius) << what;
  EXPECT_NEAR(fit->height_m, height, 0.1 * height) << what;
  const double volume = std::numbers::pi * radius * radius * height;
  EXPECT_NEAR(fit->volume_m3, volume, 0.35 * volume) << what;
  // The axis stands upright on the support: the world z axis in the camera frame.
  const Eigen::Vector3d up_C = cas.frame().X_WC->linear().transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_GT(fit->axis_C.dot(up_C), 0.97) << what;
  if (opening_share <= 0) return;
  ASSERT_NE(opening, nullptr) << what << ": no opening";
  EXPECT_NEAR(opening->radius_m, radius * opening_share, 0.2 * radius * opening_share) << what;
  // The opening is at the top of the object, on its axis.
  const Eigen::Vector3d top_W = truth.X_WO * Eigen::Vector3d(0, 0, height / 2);
  const Eigen::Vector3d opening_W = *cas.frame().X_WC * opening->center_C;
  EXPECT_LT((opening_W - top_W).norm(), 0.015)
      << what << ": " << opening_W.transpose() << " vs " << top_W.transpose();
}

TEST(SacModelFitter, CylindersOnTrueRegions) {
  const std::vector<Expected> expected = {{"breakfast", "Cup", 1.0},
                                          {"chemistry-lab", "Bottle", 0.5},
                                          {"supermarket-shelf", "Can", 0.0}};
  std::map<std::string, int> checked;
  int short_cans = 0;
  for (const Expected& e : expected) {
    for (uint64_t seed : {4101u, 4102u}) {
      auto cas =
          RunExpertsOnTruth(e.scene, seed, {e.class_name}, {"SacModelFitter", "ContainerOpening"});
      ASSERT_NE(cas, nullptr);
      for (const Hypothesis& hyp : cas->hypotheses()) {
        const GroundTruthObject* truth = TruthOf(*cas, MajorityLabel(*cas, hyp));
        ASSERT_NE(truth, nullptr);
        // Only objects seen well enough to fit: 150 pixels, and 80% of the outline they would
        // show unhidden. A can behind another in a shelf row shows a strip of its top
        // (FacingCount's business), one beside a separator a narrow strip of its side, whose arc is
        // too short for a radius: both are out of this test's scope.
        if (hyp.pixels().size() < 150) continue;
        const Eigen::Vector3d center_C = cas->frame().X_WC->inverse() * truth->X_WO.translation();
        const double outline_px = truth->extent_m.x() * truth->extent_m.z() *
                                  cas->frame().intrinsics.fx * cas->frame().intrinsics.fy /
                                  (center_C.z() * center_C.z());
        if (hyp.pixels().size() < 0.8 * outline_px) continue;
        // Known defect, left for the fitter's owner: on the shelf with separators one can per
        // frame (#52; cause not yet looked at) comes out 0.017-0.023 m instead of 0.033 m.
        // Counted here, and bounded below, instead of hiding it by a looser tolerance for all.
        const ModelFit* fit = hyp.Get<ModelFit>();
        if (e.class_name == "Can" && fit != nullptr &&
            std::abs(fit->radius_m - truth->extent_m.x() / 2) > 0.1 * truth->extent_m.x()) {
          std::printf("known short radius: seed %llu Can #%d r %.4f\n",
                      static_cast<unsigned long long>(seed), truth->label, fit->radius_m);
          ++short_cans;
          continue;
        }
        CheckCylinder(*cas, hyp, *truth, e.opening_share,
                      e.scene + " seed " + std::to_string(seed) + " " + e.class_name + " #" +
                          std::to_string(truth->label));
        ++checked[e.class_name];
      }
    }
  }
  EXPECT_EQ(checked["Cup"], 2);
  EXPECT_EQ(checked["Bottle"], 4);
  EXPECT_GE(checked["Can"], 8);
  EXPECT_LE(short_cans, 2);  // at most one per seed
}

TEST(SacModelFitter, BoxesAreNotCylinders) {
  int boxes = 0;
  for (uint64_t seed : {4101u, 4102u}) {
    auto cas =
        RunExpertsOnTruth("breakfast", seed, {"CerealBox", "JuiceCarton"}, {"SacModelFitter"});
    ASSERT_NE(cas, nullptr);
    for (const Hypothesis& hyp : cas->hypotheses()) {
      ++boxes;
      const ModelFit* fit = hyp.Get<ModelFit>();
      EXPECT_EQ(fit, nullptr) << "a box fitted as " << fit->model << " r " << fit->radius_m
                              << " share " << fit->inlier_ratio;
    }
  }
  EXPECT_EQ(boxes, 4);
}

// End to end: the continuous pipeline's own hypothesis of the cup, then the experts.
TEST(SacModelFitter, CupThroughTheContinuousPipeline) {
  const PipelineSpec spec = ContinuousPlus({"SacModelFitter", "ContainerOpening"});
  for (uint64_t seed : {4103u, 4104u}) {
    auto cas = RunOnScene("breakfast", seed, spec);
    ASSERT_NE(cas, nullptr);
    const GroundTruthObject* cup = nullptr;
    const Hypothesis* hyp = testing::HypothesisOfClass(*cas, "Cup", &cup);
    ASSERT_NE(hyp, nullptr);
    CheckCylinder(*cas, *hyp, *cup, 1.0, "breakfast seed " + std::to_string(seed) + " cup");
  }
}

}  // namespace
}  // namespace sherlock
