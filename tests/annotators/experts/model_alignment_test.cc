// ModelAlignment (ICP of a point model onto a hypothesis's points) on the breakfast and
// chemistry-lab scenes (the shelf's packed products show one face only, which leaves ICP free to
// slide: not tested here), render
// seeds never used while building it, started from the true pose moved 3.5 cm and turned 17
// degrees about a random axis: the recovered pose must be within 1 cm and 5 degrees of the
// truth. The rotation error is taken up to the object's symmetries (RotationError_deg).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "engine/cas/annotations.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

constexpr double kOffset_m = 0.035;
constexpr double kOffset_deg = 17.0;

double Degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// Rotation error of X_CO against the truth, up to the object's symmetries: a box's half turns
// about its axes (and quarter turns about z when its footprint is square), a cylinder's turns
// about its axis (its axis's tilt alone).
double RotationError_deg(const Eigen::Isometry3d& X_CO, const Eigen::Isometry3d& truth,
                         bool cylinder, const Eigen::Vector3d& extent_m) {
  if (cylinder) {
    const double c = X_CO.linear().col(2).dot(truth.linear().col(2));
    return Degrees(std::acos(std::clamp(c, -1.0, 1.0)));
  }
  const bool square = std::abs(extent_m.x() - extent_m.y()) < 0.001;
  double best = 180.0;
  for (int quarter = 0; quarter < 4; quarter += square ? 1 : 2) {
    for (int flip = 0; flip < 2; ++flip) {
      const Eigen::Matrix3d turn =
          (Eigen::AngleAxisd(quarter * std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(flip * std::numbers::pi, Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      const Eigen::AngleAxisd d(truth.linear().transpose() * X_CO.linear() * turn);
      best = std::min(best, Degrees(std::abs(d.angle())));
    }
  }
  return best;
}

struct Case {
  std::string scene;
  std::vector<std::string> classes;
};

TEST(ModelAlignment, RecoversThePoseFrom35MillimetresAnd17DegreesOff) {
  const std::vector<Case> cases = {{"breakfast", {"CerealBox", "JuiceCarton", "Cup", "Bowl"}},
                                   {"chemistry-lab", {"PipetteTipBox", "TrashBox", "Bottle"}}};
  std::mt19937_64 random(4711);
  std::normal_distribution<double> normal;
  int checked = 0;
  for (const Case& c : cases) {
    for (uint64_t seed : {6101u, 6102u}) {
      auto cas = testing::RunExpertsOnTruth(c.scene, seed, c.classes, {});
      ASSERT_NE(cas, nullptr);
      const Eigen::Isometry3d X_CW = cas->frame().X_WC->inverse();
      for (Hypothesis& hyp : cas->hypotheses()) {
        const GroundTruthObject* truth = testing::TruthOf(*cas, testing::MajorityLabel(*cas, hyp));
        ASSERT_NE(truth, nullptr);
        if (hyp.pixels().size() < 400) continue;  // too little of it in view to pin a pose
        const Eigen::Isometry3d X_CO_true = X_CW * truth->X_WO;
        Eigen::Vector3d shift(normal(random), normal(random), normal(random));
        Eigen::Vector3d axis(normal(random), normal(random), normal(random));
        Pose start;
        start.source = "test: truth moved";
        start.X_CO = X_CO_true;
        start.X_CO.translation() += shift.normalized() * kOffset_m;
        start.X_CO.linear() =
            Eigen::AngleAxisd(kOffset_deg * std::numbers::pi / 180, axis.normalized()) *
            X_CO_true.linear();
        hyp.Add(std::move(start));
        Classification cls;
        cls.source = "test: truth";
        cls.class_name = truth->class_name;
        hyp.Add(std::move(cls));
      }
      testing::RunAnnotator(*cas, "ModelAlignment", {{"quarter_turns", false}});
      for (const Hypothesis& hyp : cas->hypotheses()) {
        const GroundTruthObject* truth = testing::TruthOf(*cas, testing::MajorityLabel(*cas, hyp));
        if (hyp.pixels().size() < 400) continue;
        const std::string what = c.scene + " seed " + std::to_string(seed) + " " +
                                 truth->class_name + " #" + std::to_string(truth->label);
        const Eigen::Isometry3d X_CO_true = X_CW * truth->X_WO;
        const Pose* aligned = nullptr;
        const Pose* start = nullptr;
        for (const Pose* p : hyp.annotations().GetAll<Pose>()) {
          (p->source == "ModelAlignment" ? aligned : start) = p;
        }
        ASSERT_NE(aligned, nullptr) << what << ": no alignment";
        const bool cylinder = truth->shape == "round";
        const double start_m = (start->X_CO.translation() - X_CO_true.translation()).norm();
        const double start_deg =
            RotationError_deg(start->X_CO, X_CO_true, cylinder, truth->extent_m);
        const double error_m = (aligned->X_CO.translation() - X_CO_true.translation()).norm();
        const double error_deg =
            RotationError_deg(aligned->X_CO, X_CO_true, cylinder, truth->extent_m);
        std::printf("%s: start %.1f mm %.1f deg -> %.1f mm %.2f deg (inliers %.2f)\n", what.c_str(),
                    start_m * 1000, start_deg, error_m * 1000, error_deg, aligned->confidence);
        EXPECT_GE(start_m, 0.03) << what;
        if (!cylinder) {
          EXPECT_GE(start_deg, 15.0) << what;
        }
        EXPECT_LT(error_m, 0.01) << what;
        EXPECT_LT(error_deg, 5.0) << what;
        ASSERT_TRUE(aligned->has_world);
        EXPECT_LT((aligned->X_WO.translation() - truth->X_WO.translation()).norm(), 0.01) << what;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 12);
}

// Started from Geometry's box (its centre is the visible part's, its x axis either of the
// footprint's sides), the quarter turns find the box's axes.
TEST(ModelAlignment, StartsFromTheGeometryBoxAndFindsItsTurn) {
  int checked = 0;
  for (uint64_t seed : {6201u, 6202u}) {
    auto cas =
        testing::RunExpertsOnTruth("breakfast", seed, {"CerealBox", "JuiceCarton"}, {"Geometry"});
    ASSERT_NE(cas, nullptr);
    for (Hypothesis& hyp : cas->hypotheses()) {
      Classification cls;
      cls.source = "test: truth";
      cls.class_name = testing::TruthOf(*cas, testing::MajorityLabel(*cas, hyp))->class_name;
      hyp.Add(std::move(cls));
    }
    testing::RunAnnotator(*cas, "ModelAlignment");
    const Eigen::Isometry3d X_CW = cas->frame().X_WC->inverse();
    for (const Hypothesis& hyp : cas->hypotheses()) {
      const GroundTruthObject* truth = testing::TruthOf(*cas, testing::MajorityLabel(*cas, hyp));
      const Pose* aligned = nullptr;
      for (const Pose* p : hyp.annotations().GetAll<Pose>()) {
        if (p->source == "ModelAlignment") aligned = p;
      }
      const Geometry* box = hyp.Get<Geometry>();
      ASSERT_NE(box, nullptr) << truth->class_name << " seed " << seed << ": no Geometry";
      ASSERT_NE(aligned, nullptr) << truth->class_name << " seed " << seed << ": box "
                                  << box->extent_m.transpose() << " for "
                                  << truth->extent_m.transpose();
      const Eigen::Isometry3d X_CO_true = X_CW * truth->X_WO;
      const double error_m = (aligned->X_CO.translation() - X_CO_true.translation()).norm();
      const double error_deg = RotationError_deg(aligned->X_CO, X_CO_true, false, truth->extent_m);
      std::printf("breakfast seed %lu %s from Geometry: %.1f mm %.2f deg\n",
                  static_cast<unsigned long>(seed), truth->class_name.c_str(), error_m * 1000,
                  error_deg);
      EXPECT_LT(error_m, 0.01) << truth->class_name;
      EXPECT_LT(error_deg, 5.0) << truth->class_name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
}

}  // namespace
}  // namespace sherlock
