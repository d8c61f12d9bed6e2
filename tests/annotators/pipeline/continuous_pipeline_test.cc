// The default continuous pipeline (config/pipelines/continuous.yaml) on the real sample frames:
// the RoboSherlock kitchen counter and the PCL mug scene.

#include <gtest/gtest.h>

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
  auto spec = LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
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
    if (s) std::printf(" shape %s box %.2f round %.2f", s->shape.c_str(), s->scores.at("box"), s->scores.at("round"));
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
    std::printf("  hull_W %.3f %.3f %.3f .. %.3f %.3f %.3f\n", lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
  }
  Print(cas);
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
}

}  // namespace
}  // namespace sherlock
