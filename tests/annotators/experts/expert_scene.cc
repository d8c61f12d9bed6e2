#include "tests/annotators/experts/expert_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"

namespace sherlock::testing {

PipelineSpec ContinuousPlus(const std::vector<std::string>& extra) {
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  EXPECT_TRUE(spec.ok()) << spec.status();
  PipelineSpec out = spec.ok() ? *spec : PipelineSpec{};
  out.name = "continuous+experts";
  for (const std::string& name : extra) out.steps.push_back({name, {}});
  return out;
}

std::unique_ptr<Cas> RunOnScene(const std::string& name, uint64_t seed, const PipelineSpec& spec,
                                Scene* scene_out) {
  auto scene = LoadBuiltinScene(name);
  EXPECT_TRUE(scene.ok()) << scene.status();
  if (!scene.ok()) return nullptr;
  auto pipeline = Pipeline::Build(BuiltinRegistry(), spec);
  EXPECT_TRUE(pipeline.ok()) << pipeline.status();
  if (!pipeline.ok()) return nullptr;
  auto frame = std::make_shared<const Frame>(
      SceneRenderer::Render(*scene, scene->DefaultCameraPose(), seed));
  auto cas = std::make_unique<Cas>(frame);
  Executor executor;
  const FrameReport report = executor.Run(*pipeline, *cas);
  EXPECT_TRUE(report.ok()) << report.FirstError();
  if (!report.ok()) return nullptr;
  if (scene_out != nullptr) *scene_out = *scene;
  return cas;
}

void RunAnnotator(Cas& cas, const std::string& annotator,
                  const std::map<std::string, ParameterValue>& params) {
  auto built = BuiltinRegistry().Build(annotator, params);
  ASSERT_TRUE(built.ok()) << built.status();
  const Status status = (*built)->Process(cas, RunContext{});
  ASSERT_TRUE(status.ok()) << annotator << ": " << status;
}

std::unique_ptr<Cas> RunExpertsOnTruth(const std::string& name, uint64_t seed,
                                       const std::vector<std::string>& classes,
                                       const std::vector<std::string>& experts) {
  auto scene = LoadBuiltinScene(name);
  EXPECT_TRUE(scene.ok()) << scene.status();
  if (!scene.ok()) return nullptr;
  auto frame = std::make_shared<const Frame>(
      SceneRenderer::Render(*scene, scene->DefaultCameraPose(), seed));
  auto cas = std::make_unique<Cas>(frame);
  for (const char* pre : {"DepthToCloud", "OrganizedNormals", "SupportPlanes"}) {
    RunAnnotator(*cas, pre);
  }
  const GroundTruth& truth = *frame->ground_truth;
  for (const GroundTruthObject& o : truth.objects) {
    if (std::find(classes.begin(), classes.end(), o.class_name) == classes.end()) continue;
    std::vector<int32_t> pixels;
    for (size_t i = 0; i < truth.labels.size(); ++i) {
      if (truth.labels.data()[i] == o.label && frame->depth_m.data()[i] > 0.f) {
        pixels.push_back(static_cast<int32_t>(i));
      }
    }
    if (pixels.size() < 50) continue;
    // Its support: the plane just below its lowest point.
    int support = -1;
    if (auto planes = cas->View<SupportPlanes>(kPlanesView)) {
      const auto cloud = cas->View<OrganizedCloud>(kCloudView);
      float best = 1e9f;
      for (size_t s = 0; s < planes->planes.size(); ++s) {
        float lowest = 1e9f;
        for (int32_t i : pixels)
          lowest = std::min(lowest, planes->planes[s].HeightOf(cloud->points_C[i]));
        if (lowest > -0.02f && lowest < best) best = lowest, support = static_cast<int>(s);
      }
    }
    Hypothesis& hyp = cas->AddHypothesis(std::move(pixels));
    Cluster cluster;
    cluster.source = "ground truth";
    cluster.support_index = support;
    hyp.Add(std::move(cluster));
  }
  for (const std::string& expert : experts) RunAnnotator(*cas, expert);
  return cas;
}

uint16_t MajorityLabel(const Cas& cas, const Hypothesis& hyp) {
  if (!cas.frame().ground_truth) return 0;
  std::map<uint16_t, int> counts;
  for (int32_t i : hyp.pixels()) ++counts[cas.frame().ground_truth->labels.data()[i]];
  uint16_t best = 0;
  int best_count = 0;
  for (const auto& [label, count] : counts) {
    if (label != 0 && count > best_count) best = label, best_count = count;
  }
  return best;
}

const GroundTruthObject* TruthOf(const Cas& cas, uint16_t label) {
  if (!cas.frame().ground_truth) return nullptr;
  for (const GroundTruthObject& o : cas.frame().ground_truth->objects) {
    if (o.label == label) return &o;
  }
  return nullptr;
}

const Hypothesis* HypothesisOfClass(const Cas& cas, const std::string& class_name,
                                    const GroundTruthObject** truth) {
  if (!cas.frame().ground_truth) return nullptr;
  const GroundTruthObject* object = nullptr;
  for (const GroundTruthObject& o : cas.frame().ground_truth->objects) {
    if (o.class_name == class_name) {
      object = &o;
      break;
    }
  }
  if (object == nullptr) return nullptr;
  const Hypothesis* best = nullptr;
  int best_count = 0;
  for (const Hypothesis& hyp : cas.hypotheses()) {
    int count = 0;
    for (int32_t i : hyp.pixels())
      count += cas.frame().ground_truth->labels.data()[i] == object->label;
    if (count > best_count) best = &hyp, best_count = count;
  }
  if (truth != nullptr) *truth = object;
  return best;
}

}  // namespace sherlock::testing
