// The default continuous pipeline (config/pipelines/continuous.yaml) on the real sample frames:
// the RoboSherlock kitchen counter and the PCL mug scene.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/pipeline/executor.h"
#include "engine/sources/pcd_file.h"
#include "engine/sources/png_pair.h"

namespace sherlock {
namespace {

const std::string kData = SHERLOCK_DATA_DIR;

Pipeline ContinuousPipeline() {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  EXPECT_TRUE(spec.ok()) << spec.status();
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  EXPECT_TRUE(pipeline.ok()) << pipeline.status();
  return std::move(pipeline).value();
}

void Print(const Cas& cas) {
  for (const Hypothesis& h : cas.hypotheses()) {
    const Geometry* g = h.Get<Geometry>();
    const SemanticColor* c = h.Get<SemanticColor>();
    const Shape* s = h.Get<Shape>();
    const SemanticSize* z = h.Get<SemanticSize>();
    const Pose* p = h.Get<Pose>();
    const Location* l = h.Get<Location>();
    std::printf("hyp %d px %zu roi %d %d %d %d", h.id(), h.pixels().size(), h.roi().x, h.roi().y,
                h.roi().width, h.roi().height);
    if (g) std::printf(" extent %.3f %.3f %.3f", g->extent_m.x(), g->extent_m.y(), g->extent_m.z());
    if (c) std::printf(" colour %s (%.2f)", c->color.c_str(), c->shares.at(c->color));
    if (s)
      std::printf(" shape %s box %.2f round %.2f", s->shape.c_str(), s->scores.at("box"),
                  s->scores.at("round"));
    if (z) std::printf(" size %s", z->size.c_str());
    if (p && p->has_world) {
      std::printf(" at_W %.3f %.3f %.3f", p->X_WO.translation().x(), p->X_WO.translation().y(),
                  p->X_WO.translation().z());
    }
    if (l) std::printf(" on %s", l->region.c_str());
    std::printf("\n");
  }
}

TEST(ContinuousPipeline, RoboSherlockSample) {
  const std::string folder = kData + "/robosherlock-sample";
  ASSERT_TRUE(std::filesystem::exists(folder)) << "sample data missing: " << folder;
  auto frame = LoadRoboSherlockFolder(folder);
  ASSERT_TRUE(frame.ok()) << frame.status();
  ASSERT_TRUE(frame->X_WC.has_value());
  const Pipeline pipeline = ContinuousPipeline();
  Executor executor;
  Cas cas(std::make_shared<const Frame>(std::move(frame).value()));
  const FrameReport report = executor.Run(pipeline, cas);
  ASSERT_TRUE(report.ok()) << report.FirstError();
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  ASSERT_NE(planes, nullptr);
  ASSERT_FALSE(planes->planes.empty());
  const Eigen::Isometry3d X_WC = *cas.frame().X_WC;
  for (const auto& p : planes->planes) {
    const Eigen::Vector3d n_W = X_WC.rotation() * p.normal_C.cast<double>();
    const Eigen::Vector3d c_W = X_WC * p.centroid_C.cast<double>();
    std::printf("plane n_W %.3f %.3f %.3f centroid_W %.3f %.3f %.3f inliers %zu\n", n_W.x(),
                n_W.y(), n_W.z(), c_W.x(), c_W.y(), c_W.z(), p.inlier_pixels.size());
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& q : p.hull_uv_m) {
      const Eigen::Vector3f p_C = p.centroid_C + q.x() * p.axis_u_C + q.y() * p.axis_v_C;
      const Eigen::Vector3d p_W = X_WC * p_C.cast<double>();
      lo = lo.cwiseMin(p_W);
      hi = hi.cwiseMax(p_W);
    }
    std::printf("  hull_W %.3f %.3f %.3f .. %.3f %.3f %.3f\n", lo.x(), lo.y(), lo.z(), hi.x(),
                hi.y(), hi.z());
  }
  Print(cas);

  // The counter (z = 0.86 m in the map) is the largest support, not the drawer fronts.
  const SupportPlane& counter = planes->planes.front();
  const Eigen::Vector3d n_W = X_WC.rotation() * counter.normal_C.cast<double>();
  EXPECT_GT(n_W.z(), 0.99);
  EXPECT_NEAR((X_WC * counter.centroid_C.cast<double>()).z(), 0.86, 0.03);
  EXPECT_TRUE(planes->up_from_pose);

  // The juice carton, the cereal box and the plate with the bowl, by their world position on
  // the counter (measured in the frame), size and the README's colours and shapes.
  auto find = [&](double x, double y) -> const Hypothesis* {
    for (const Hypothesis& h : cas.hypotheses()) {
      const Pose* p = h.Get<Pose>();
      if (p != nullptr && p->has_world &&
          (p->X_WO.translation().head<2>() - Eigen::Vector2d(x, y)).norm() < 0.06) {
        return &h;
      }
    }
    return nullptr;
  };
  const Hypothesis* juice = find(1.60, 1.02);
  const Hypothesis* cereal = find(1.62, 0.88);
  const Hypothesis* plate = find(1.43, 0.83);
  ASSERT_NE(juice, nullptr);
  ASSERT_NE(cereal, nullptr);
  ASSERT_NE(plate, nullptr);
  EXPECT_EQ(cereal->Get<SemanticColor>()->color, "green");
  EXPECT_EQ(cereal->Get<Shape>()->shape, "box");
  EXPECT_NEAR(cereal->Get<Geometry>()->extent_m.z(), 0.225, 0.02);
  EXPECT_EQ(juice->Get<Shape>()->shape, "box");
  EXPECT_NEAR(juice->Get<Geometry>()->extent_m.z(), 0.25, 0.02);
  const auto& juice_shares = juice->Get<SemanticColor>()->shares;
  EXPECT_GT(juice_shares.at("black") + juice_shares.at("green") + juice_shares.at("white") +
                juice_shares.at("red"),
            0.6);  // dark green, white and red
  EXPECT_EQ(plate->Get<SemanticColor>()->color, "white");
  EXPECT_EQ(plate->Get<Shape>()->shape, "round");
  // The plate (27 cm) with the bowl and the spoon in it, which sticks out over the rim.
  EXPECT_GT(plate->Get<Geometry>()->extent_m.head<2>().maxCoeff(), 0.25);
  EXPECT_LT(plate->Get<Geometry>()->extent_m.head<2>().maxCoeff(), 0.36);
  for (const Hypothesis* h : {juice, cereal, plate}) {
    ASSERT_NE(h->Get<Location>(), nullptr);
    EXPECT_EQ(h->Get<Location>()->region, "counter_top");
    EXPECT_EQ(h->Get<Location>()->relation, "on");
  }
  // Frame facts.
  ASSERT_NE(cas.scene().Get<BlurScore>(), nullptr);
  EXPECT_GT(cas.scene().Get<BlurScore>()->laplacian_variance, 10.0);
  ASSERT_NE(cas.scene().Get<CameraMotion>(), nullptr);
  EXPECT_EQ(cas.scene().Get<CameraMotion>()->translation_m, 0.0);  // the first frame
}

// The knife lies flat on the counter: only the image-space segmenter, which the planner adds to
// the continuous pipeline for cutlery, finds it.
TEST(ContinuousPipeline, RoboSherlockKnifeWithFlatObjects) {
  auto frame = LoadRoboSherlockFolder(kData + "/robosherlock-sample");
  ASSERT_TRUE(frame.ok()) << frame.status();
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto at = std::find_if(spec->steps.begin(), spec->steps.end(),
                         [](const StepSpec& s) { return s.annotator == "OrganizedClusters"; });
  ASSERT_NE(at, spec->steps.end());
  spec->steps.insert(at + 1, StepSpec{"FlatObjects", {}});
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  Executor executor;
  Cas cas(std::make_shared<const Frame>(std::move(frame).value()));
  const FrameReport report = executor.Run(*pipeline, cas);
  ASSERT_TRUE(report.ok()) << report.FirstError();
  Print(cas);
  int knives = 0;
  for (const Hypothesis& h : cas.hypotheses()) {
    const Roi& r = h.roi();
    // The knife lies from about (400, 335) to (440, 270) in the image.
    const bool over_knife =
        r.x >= 380 && r.x + r.width <= 450 && r.y >= 260 && r.y + r.height <= 345;
    if (!over_knife || h.Get<Cluster>()->source != "FlatObjects") continue;
    ++knives;
    EXPECT_EQ(h.Get<SemanticColor>()->color, "blue");
    EXPECT_EQ(h.Get<Shape>()->shape, "flat");
    // Only the handle half (7 cm of the 18) is found yet; the blade is missed.
    EXPECT_GT(h.Get<Geometry>()->extent_m.head<2>().maxCoeff(), 0.06);
  }
  EXPECT_EQ(knives, 1);
}

TEST(ContinuousPipeline, PclMugScene) {
  const std::string path = kData + "/pcl/table_scene_mug_stereo_textured.pcd";
  ASSERT_TRUE(std::filesystem::exists(path)) << "sample data missing: " << path;
  auto frame = LoadPcdFrame(path);
  ASSERT_TRUE(frame.ok()) << frame.status();
  const Pipeline pipeline = ContinuousPipeline();
  Executor executor;
  Cas cas(std::make_shared<const Frame>(std::move(frame).value()));
  const FrameReport report = executor.Run(pipeline, cas);
  ASSERT_TRUE(report.ok()) << report.FirstError();
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  ASSERT_NE(planes, nullptr);
  ASSERT_FALSE(planes->planes.empty());
  for (const auto& p : planes->planes) {
    std::printf("plane n_C %.3f %.3f %.3f d %.3f inliers %zu\n", p.normal_C.x(), p.normal_C.y(),
                p.normal_C.z(), p.offset_m, p.inlier_pixels.size());
  }
  Print(cas);

  // The support is the table, not the larger wall: up in the camera frame points against y.
  EXPECT_LT(planes->planes.front().normal_C.y(), -0.7);
  ASSERT_EQ(cas.hypotheses().size(), 1u);
  const Hypothesis& mug = cas.hypotheses().front();
  EXPECT_NEAR(mug.Get<Geometry>()->extent_m.z(), 0.098, 0.02);
  EXPECT_EQ(mug.Get<Shape>()->shape, "round");
  EXPECT_EQ(mug.Get<Cluster>()->support_index, 0);
}

}  // namespace
}  // namespace sherlock
