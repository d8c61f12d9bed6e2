// Cost of each task-specific expert (annotators/experts) per hypothesis, on the built-in
// breakfast scene (the shelf experts: the supermarket shelf) after the continuous pipeline, next
// to the continuous pipeline's Geometry annotator on the same hypotheses as a same-run baseline:
//   experts_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Each benchmark reports s_per_hypothesis (annotators: hypotheses it annotated or examined;
// generators: hypotheses it made).

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <memory>

#include "annotators/experts/classifier_examples.h"
#include "annotators/experts/classifier_model.h"
#include "annotators/register.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"

namespace sherlock {
namespace {

// A built-in scene after the continuous pipeline (and the cylinder fit the opening needs).
const Cas* PrepareScene(const char* name) {
  auto scene = LoadBuiltinScene(name);
  auto spec =
      LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
  if (!scene.ok() || !spec.ok()) std::abort();
  spec->steps.push_back({"SacModelFitter", {}});
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) std::abort();
  auto frame = std::make_shared<const Frame>(
      SceneRenderer::Render(*scene, scene->DefaultCameraPose(), 4401));
  auto* out = new Cas(frame);
  Executor executor;
  if (!executor.Run(*pipeline, *out).ok()) std::abort();
  return out;
}

const Cas& Prepared() {
  static const Cas* cas = PrepareScene("breakfast");
  return *cas;
}

// The supermarket shelf, for the shelf experts.
const Cas& PreparedShelf() {
  static const Cas* cas = PrepareScene("supermarket-shelf");
  return *cas;
}

void BM_Expert(benchmark::State& state, const char* name, bool generator,
               const Cas& (*prepare)() = Prepared,
               const std::map<std::string, ParameterValue>& params = {}) {
  const Cas& prepared = prepare();
  auto annotator = BuiltinRegistry().Build(name, params);
  if (!annotator.ok()) {
    state.SkipWithError(annotator.status().ToString().c_str());
    return;
  }
  size_t per_run = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Cas cas(prepared);
    const size_t before = cas.hypotheses().size();
    state.ResumeTiming();
    const Status status = (*annotator)->Process(cas, RunContext{});
    benchmark::DoNotOptimize(status);
    per_run = generator ? cas.hypotheses().size() - before : before;
  }
  state.counters["hypotheses"] = static_cast<double>(per_run);
  // CPU seconds per hypothesis (printed with an SI prefix: 26m is 26 ms).
  state.counters["s_per_hypothesis"] = benchmark::Counter(
      static_cast<double>(per_run),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The breakfast hypotheses with their VFH descriptors, the Classifier's input.
const Cas& PreparedDescribed() {
  static const Cas* cas = [] {
    auto* out = new Cas(Prepared());
    auto vfh = BuiltinRegistry().Build("VfhDescriptor");
    if (!vfh.ok() || !(*vfh)->Process(*out, RunContext{}).ok()) std::abort();
    return out;
  }();
  return *cas;
}

// A random-forest model trained on the built-in scenes at seeds 1-4 (the bench's frame is seed
// 4401), written to a temporary file for the Classifier's model_file.
const std::string& ModelFile() {
  static const std::string* path = [] {
    auto examples = experts::SceneExamples(BuiltinSceneNames(), 1, 4);
    if (!examples.ok()) std::abort();
    auto model = experts::TrainedClassifier::Train(experts::ClassifierKind::kRandomForest,
                                                   experts::FeatureSet::kVfhColor, *examples);
    auto* p = new std::string("/tmp/experts_bench_rf_" + std::to_string(::getpid()) + ".yml");
    if (!model.ok() || !model->Save(*p).ok()) std::abort();
    return p;
  }();
  return *path;
}

void BM_Classifier(benchmark::State& state) {
  BM_Expert(state, "Classifier", false, PreparedDescribed, {{"model_file", ModelFile()}});
}

BENCHMARK_CAPTURE(BM_Expert, Geometry_baseline, "Geometry", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, SacModelFitter, "SacModelFitter", false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, ContainerOpening, "ContainerOpening", false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, BoxGraspPoints, "BoxGraspPoints", false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, HandleDetector, "HandleDetector", true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, TransparentObjects, "TransparentObjects", true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, VfhDescriptor, "VfhDescriptor", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, OrbKeypoints, "OrbKeypoints", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, SiftKeypoints, "SiftKeypoints", false)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Classifier)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, ModelAlignment, "ModelAlignment", false)
    ->Unit(benchmark::kMicrosecond);
// Object parts on the breakfast hypotheses with a cylinder fit (hypotheses examined).
BENCHMARK_CAPTURE(BM_Expert, CupHandle, "CupHandle", false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, CapDetector, "CapDetector", false)->Unit(benchmark::kMicrosecond);
// The shelf experts on the supermarket shelf: per floor, separator, label or product counted.
BENCHMARK_CAPTURE(BM_Expert, Geometry_baseline_shelf, "Geometry", false, PreparedShelf)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, ShelfFloors, "ShelfFloors", true, PreparedShelf)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, ShelfSeparators, "ShelfSeparators", true, PreparedShelf)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Expert, ShelfLabelStrips, "ShelfLabelStrips", true, PreparedShelf)
    ->Unit(benchmark::kMicrosecond);
// The facing of can#6 (three cans deep).
BENCHMARK_CAPTURE(BM_Expert, FacingCount, "FacingCount", true, PreparedShelf,
                  {{"facing_x", -0.07},
                   {"facing_y", 0.1},
                   {"facing_z", 0.9},
                   {"width_m", 0.072},
                   {"product_width_m", 0.066},
                   {"product_depth_m", 0.066},
                   {"product_height_m", 0.12},
                   {"product_class", std::string("AN1003")}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sherlock

BENCHMARK_MAIN();
