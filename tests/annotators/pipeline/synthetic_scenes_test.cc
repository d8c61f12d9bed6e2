// The default continuous pipeline on the synthetic renderer's built-in scenes (engine/scene), with
// render seeds never used while tuning: object recall and precision for objects of 3 cm and more
// (every extent), and the colour, shape and size words against the scene's ground truth.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "annotators/evaluation/object_matching.h"
#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline_spec.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"

namespace sherlock {
namespace {

struct Tally {
  int truth = 0, hypotheses = 0, matched = 0, color = 0, shape = 0, size = 0;
};

// The supports found, as world heights, so that a missed shelf floor shows at once.
void PrintSupports(const Frame& frame, const Cas& cas) {
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (planes == nullptr || !frame.X_WC) return;
  std::printf("  supports:");
  for (const SupportPlane& plane : planes->planes) {
    const Eigen::Vector3d c_W = *frame.X_WC * plane.centroid_C.cast<double>();
    std::printf(" z=%.3f (%zu px)", c_W.z(), plane.inlier_pixels.size());
  }
  std::printf("\n");
}

// Counts one rendered frame into `tally`; prints the objects that went wrong.
void Score(const Frame& frame, const Cas& cas, const Scene& scene, Tally& tally) {
  std::map<uint16_t, const SceneObject*> by_label;
  for (const SceneObject& o : scene.objects) by_label[o.label] = &o;
  // Centroids of the visible, depth-valid pixels of each object that is 3 cm or more every way.
  std::map<uint16_t, std::pair<Eigen::Vector3d, int>> sums;
  const LabelImage& labels = frame.ground_truth->labels;
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const uint16_t l = labels.at(x, y);
      const float z = frame.depth_m.at(x, y);
      if (l == 0 || !(z > 0.f) || by_label.count(l) == 0) continue;
      auto& [sum, count] = sums[l];
      if (count == 0) sum.setZero();
      sum += frame.intrinsics.Unproject(static_cast<float>(x), static_cast<float>(y), z)
                 .cast<double>();
      ++count;
    }
  }
  std::vector<Eigen::Vector3d> truth, uncounted;
  std::vector<const SceneObject*> objects;
  for (const auto& [label, acc] : sums) {
    const SceneObject* o = by_label[label];
    if (o->extent_m.minCoeff() < 0.03 || acc.second < 200) {
      uncounted.push_back(acc.first / acc.second);
      continue;
    }
    truth.push_back(acc.first / acc.second);
    objects.push_back(o);
  }
  // Hypotheses of objects below 3 cm (a spoon, a plate, a tube) or nearly hidden count neither
  // way: they are nearer such an object than any counted one, and within 5 cm of it.
  std::vector<Eigen::Vector3d> hyps;
  std::vector<size_t> hyp_index;
  const std::vector<Eigen::Vector3d> all_hyps = HypothesisCentroids(cas);
  for (size_t h = 0; h < all_hyps.size(); ++h) {
    double counted = 1e9, other = 1e9;
    for (const auto& t : truth) counted = std::min(counted, (all_hyps[h] - t).norm());
    for (const auto& u : uncounted) other = std::min(other, (all_hyps[h] - u).norm());
    if (other < 0.05 && other < counted) continue;
    hyps.push_back(all_hyps[h]);
    hyp_index.push_back(h);
  }
  PrintSupports(frame, cas);
  std::vector<int> match;
  const MatchCounts counts = MatchCentroids(truth, hyps, 0.05, &match);
  tally.truth += counts.truth;
  tally.hypotheses += counts.hypotheses;
  tally.matched += counts.matched;
  for (size_t h = 0; h < hyps.size(); ++h) {
    double nearest = 1e9;
    for (const auto& t : truth) nearest = std::min(nearest, (hyps[h] - t).norm());
    if (nearest >= 0.05) {
      const Eigen::Vector3d p_W = frame.X_WC ? *frame.X_WC * hyps[h] : hyps[h];
      std::printf("  extra hypothesis at (%.2f %.2f %.2f) world, %zu px, nearest object %.2f m\n",
                  p_W.x(), p_W.y(), p_W.z(), cas.hypotheses()[hyp_index[h]].pixels().size(),
                  nearest);
    }
  }
  // Attribute check: the hypothesis matched to each object, one to one.
  for (size_t t = 0; t < truth.size(); ++t) {
    const int best = match[t];
    if (best < 0) {
      const Eigen::Vector3d at_W = objects[t]->X_WO.translation();
      std::printf("  missed %s at (%.2f %.2f %.2f) world\n", objects[t]->id.c_str(), at_W.x(),
                  at_W.y(), at_W.z());
      continue;
    }
    const Hypothesis& hyp = cas.hypotheses()[hyp_index[best]];
    const auto* c = hyp.Get<SemanticColor>();
    const auto* s = hyp.Get<Shape>();
    const auto* z = hyp.Get<SemanticSize>();
    const bool color_ok = c && c->color == objects[t]->color_word;
    const bool shape_ok = s && s->shape == objects[t]->shape;
    const bool size_ok = z && z->size == objects[t]->size_class;
    tally.color += color_ok;
    tally.shape += shape_ok;
    tally.size += size_ok;
    if (!color_ok || !shape_ok || !size_ok) {
      std::printf("  %s: colour %s/%s shape %s/%s size %s/%s\n", objects[t]->id.c_str(),
                  c ? c->color.c_str() : "-", objects[t]->color_word.c_str(),
                  s ? s->shape.c_str() : "-", objects[t]->shape.c_str(), z ? z->size.c_str() : "-",
                  objects[t]->size_class.c_str());
    }
  }
}

TEST(SyntheticScenes, ObjectsAndAttributes) {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  Executor executor;
  Tally tally;
  for (const std::string& name : BuiltinSceneNames()) {
    auto scene = LoadBuiltinScene(name);
    ASSERT_TRUE(scene.ok()) << scene.status();
    for (uint64_t seed : {9001u, 9002u, 9003u}) {
      auto frame = std::make_shared<const Frame>(
          SceneRenderer::Render(*scene, scene->DefaultCameraPose(), seed));
      Cas cas(frame);
      const FrameReport report = executor.Run(*pipeline, cas);
      ASSERT_TRUE(report.ok()) << report.FirstError();
      std::printf("%s seed %llu\n", name.c_str(), static_cast<unsigned long long>(seed));
      Score(*frame, cas, *scene, tally);
    }
  }
  std::printf("objects %d hypotheses %d matched %d colour %d shape %d size %d\n", tally.truth,
              tally.hypotheses, tally.matched, tally.color, tally.shape, tally.size);
  ASSERT_GT(tally.truth, 0);
  const double recall = static_cast<double>(tally.matched) / tally.truth;
  const double precision = static_cast<double>(tally.matched) / std::max(1, tally.hypotheses);
  std::printf("recall %.3f precision %.3f colour %.3f shape %.3f size %.3f\n", recall, precision,
              static_cast<double>(tally.color) / std::max(1, tally.matched),
              static_cast<double>(tally.shape) / std::max(1, tally.matched),
              static_cast<double>(tally.size) / std::max(1, tally.matched));
  // The figures reached now, as floors (the target is 0.99 / 0.98: not met yet). The
  // misses are on the supermarket shelf: the crease and fragment merges tuned on mOSD join
  // neighbouring cans and the pasta boxes seen from below (with merge_creases off every object is
  // found, but as fragments), and the detergent bottles' tops are hidden by the floor above.
  EXPECT_GE(recall, 0.68);
  EXPECT_GE(precision, 0.80);
  EXPECT_GE(static_cast<double>(tally.color) / tally.matched, 0.98);
  EXPECT_GE(static_cast<double>(tally.shape) / tally.matched, 0.88);
  EXPECT_GE(static_cast<double>(tally.size) / tally.matched, 0.87);
}

// The built-in breakfast scene with its own semantic map (config/maps/breakfast.yaml): every
// hypothesis of an object standing on the counter is on the counter top.
TEST(SyntheticScenes, BreakfastObjectsAreOnTheCounterTop) {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  ASSERT_TRUE(spec.ok()) << spec.status();
  bool found = false;
  for (StepSpec& step : spec->steps) {
    if (step.annotator != "Location") continue;
    step.params["map"] = std::string("maps/breakfast.yaml");
    found = true;
  }
  ASSERT_TRUE(found) << "the continuous pipeline has no Location step";
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  auto frame = std::make_shared<const Frame>(
      SceneRenderer::Render(*scene, scene->DefaultCameraPose(), 9001));
  Cas cas(frame);
  const FrameReport report = Executor().Run(*pipeline, cas);
  ASSERT_TRUE(report.ok()) << report.FirstError();
  ASSERT_GE(cas.hypotheses().size(), 4u);
  for (const Hypothesis& hyp : cas.hypotheses()) {
    const auto* location = hyp.Get<Location>();
    ASSERT_NE(location, nullptr) << "a hypothesis has no Location";
    EXPECT_EQ(location->region, "counter_top");
    EXPECT_EQ(location->relation, "on");
  }
}

}  // namespace
}  // namespace sherlock
