// Cost of each task-specific expert (annotators/experts) per hypothesis, on the built-in
// breakfast scene after the continuous pipeline, next to the continuous pipeline's Geometry
// annotator on the same hypotheses as a same-run baseline:
//   experts_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Each benchmark reports s_per_hypothesis (annotators: hypotheses it annotated or examined;
// generators: hypotheses it made).

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "annotators/register.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"

namespace sherlock {
namespace {

// The breakfast scene after the continuous pipeline (and the cylinder fit the opening needs).
const Cas& Prepared() {
  static const Cas* cas = [] {
    auto scene = LoadBuiltinScene("breakfast");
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
  }();
  return *cas;
}

void BM_Expert(benchmark::State& state, const char* name, bool generator) {
  const Cas& prepared = Prepared();
  auto annotator = BuiltinRegistry().Build(name);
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

}  // namespace
}  // namespace sherlock

BENCHMARK_MAIN();
