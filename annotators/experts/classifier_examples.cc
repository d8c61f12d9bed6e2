#include "annotators/experts/classifier_examples.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <random>

#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "engine/cas/views.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"
#include "engine/sources/pcd_file.h"

namespace sherlock::experts {
namespace {

Status Run(Cas& cas, const std::string& annotator) {
  auto built = BuiltinRegistry().Build(annotator, {});
  if (!built.ok()) return built.status();
  return (*built)->Process(cas, RunContext{});
}

// The support the region stands on: the plane its lowest point is closest above (up to 2 cm
// below, for noise), as a segmenter's Cluster would name it; -1 when none is below it. On a shelf
// the largest support is often not the one an object stands on, and Geometry measures the box
// from the support.
int SupportBelow(const std::vector<int32_t>& region, const OrganizedCloud& cloud,
                 const SupportPlanes* planes) {
  if (planes == nullptr) return -1;
  int support = -1;
  float best = std::numeric_limits<float>::max();
  for (size_t s = 0; s < planes->planes.size(); ++s) {
    float lowest = std::numeric_limits<float>::max();
    for (int32_t i : region) {
      const Eigen::Vector3f& p = cloud.points_C[i];
      if (OrganizedCloud::Valid(p)) lowest = std::min(lowest, planes->planes[s].HeightOf(p));
    }
    if (lowest > -0.02f && lowest < best) best = lowest, support = static_cast<int>(s);
  }
  return support;
}

// One hypothesis per ground-truth object (`label_of` gives its class from its label, "" to skip
// it) with enough labelled pixels with depth, on the support below it; then Color, Geometry and
// VfhDescriptor describe them.
Result<std::vector<LabelledExample>> TrueRegionExamples(
    std::shared_ptr<const Frame> frame, const std::function<std::string(uint16_t)>& label_of,
    const std::string& origin) {
  if (frame->ground_truth == nullptr) return FailedPrecondition(origin + ": no labels");
  Cas cas(frame);
  for (const char* step : {"DepthToCloud", "OrganizedNormals", "SupportPlanes"}) {
    if (Status s = Run(cas, step); !s.ok()) return s.WithContext(origin);
  }
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  const LabelImage& labels = frame->ground_truth->labels;
  std::map<uint16_t, std::vector<int32_t>> pixels;
  for (size_t i = 0; i < labels.size(); ++i) {
    const float depth = frame->depth_m.data()[i];
    if (labels.data()[i] != 0 && depth > 0.f && depth == depth) {
      pixels[labels.data()[i]].push_back(static_cast<int32_t>(i));
    }
  }
  std::vector<std::string> classes;
  for (auto& [label, region] : pixels) {
    const std::string cls = label_of(label);
    if (cls.empty() || static_cast<int>(region.size()) < kMinExamplePixels) continue;
    Cluster cluster;
    cluster.source = "ground truth";
    cluster.support_index = SupportBelow(region, *cloud, planes.get());
    Hypothesis& hyp = cas.AddHypothesis(std::move(region));
    hyp.Add(std::move(cluster));
    classes.push_back(cls);
  }
  for (const char* step : {"Color", "Geometry", "VfhDescriptor"}) {
    if (Status s = Run(cas, step); !s.ok()) return s.WithContext(origin);
  }
  std::vector<LabelledExample> out;
  for (size_t h = 0; h < cas.hypotheses().size(); ++h) {
    LabelledExample example = ExampleOf(cas.hypotheses()[h]);
    if (example.vfh.empty() || example.color.empty()) continue;
    example.label = classes[h];
    example.origin = origin + " " + classes[h];
    out.push_back(std::move(example));
  }
  return out;
}

}  // namespace

Result<std::vector<LabelledExample>> SceneExamples(const std::string& scene_name, uint64_t seed) {
  SHERLOCK_ASSIGN_OR_RETURN(Scene scene, LoadBuiltinScene(scene_name));
  // The camera moves with the seed, so training and test views differ in more than noise.
  std::mt19937_64 random(seed * 0x9e3779b97f4a7c15ULL + 17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  scene.camera_position_W +=
      Eigen::Vector3d(0.10 * unit(random), 0.05 * unit(random), 0.05 * unit(random));
  scene.camera_look_at_W += Eigen::Vector3d(0.10 * unit(random), 0.05 * unit(random), 0.0);
  auto frame =
      std::make_shared<const Frame>(SceneRenderer::Render(scene, scene.DefaultCameraPose(), seed));
  std::map<uint16_t, std::string> class_of;
  for (const SceneObject& o : scene.objects) class_of[o.label] = o.class_name;
  return TrueRegionExamples(
      frame,
      [&](uint16_t label) {
        auto it = class_of.find(label);
        return it == class_of.end() ? std::string() : it->second;
      },
      scene_name + " seed " + std::to_string(seed));
}

Result<std::vector<LabelledExample>> SceneExamples(const std::vector<std::string>& scenes,
                                                   uint64_t first_seed, int seeds) {
  std::vector<LabelledExample> out;
  for (int s = 0; s < seeds; ++s) {
    for (const std::string& scene : scenes) {
      SHERLOCK_ASSIGN_OR_RETURN(auto examples, SceneExamples(scene, first_seed + s));
      out.insert(out.end(), examples.begin(), examples.end());
    }
  }
  return out;
}

Result<std::vector<LabelledExample>> MosdExamples(const std::string& folder,
                                                  const std::vector<int>& indices) {
  std::vector<LabelledExample> out;
  for (int index : indices) {
    std::string cls;
    if (index >= 0 && index <= 24) cls = "Box";
    if (index >= 33 && index <= 44) cls = "Cylinder";
    if (cls.empty()) {
      return InvalidArgument("mOSD learn scene " + std::to_string(index) +
                             " has no single object category (boxes 0-24, cylindric 33-44)");
    }
    const std::string path = folder + "/learn" + std::to_string(index) + ".pcd";
    SHERLOCK_ASSIGN_OR_RETURN(Frame frame, LoadPcdFrame(path));
    // mOSD labels: 1-9 the table, 10 k + part for the k-th object's parts: an object is label/10.
    auto merged = std::make_shared<GroundTruth>(*frame.ground_truth);
    for (size_t i = 0; i < merged->labels.size(); ++i) {
      uint16_t& l = merged->labels.data()[i];
      l = l >= 20 ? static_cast<uint16_t>(l / 10) : 0;
    }
    frame.ground_truth = merged;
    SHERLOCK_ASSIGN_OR_RETURN(
        auto examples, TrueRegionExamples(
                           std::make_shared<const Frame>(std::move(frame)),
                           [&](uint16_t) { return cls; }, "mOSD learn" + std::to_string(index)));
    out.insert(out.end(), examples.begin(), examples.end());
  }
  return out;
}

}  // namespace sherlock::experts
