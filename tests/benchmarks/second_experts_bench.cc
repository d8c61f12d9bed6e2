// Cost per frame of the second colour and shape experts (ColorPrototype, FootprintShape) that
// the belief state fuses with Color and Shape, next to those two as same-run baselines, on a
// frame of the paper's 25-object episode (held-out seed 3001) after the continuous pipeline:
//   second_experts_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// CPU time of the annotator's Process on one frame (all its hypotheses); the counter
// `hypotheses` says how many the frame had.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>

#include "annotators/register.h"
#include "engine/belief/paper_episodes.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline.h"
#include "engine/sources/episode_source.h"

namespace sherlock {
namespace {

// The first frame of the 25-object episode after the continuous pipeline.
const Cas& Prepared() {
  static const Cas* cas = [] {
    auto scene = MakePaperEpisodeScene(PaperEpisodes()[3], 3001, 2.0);
    auto spec =
        LoadPipelineSpec(std::string(SHERLOCK_SOURCE_DIR) + "/config/pipelines/continuous.yaml");
    if (!scene.ok() || !spec.ok()) std::abort();
    auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
    if (!pipeline.ok()) std::abort();
    EpisodeSource source(*scene);
    auto frame = source.Next();
    if (!frame.ok()) std::abort();
    auto* out = new Cas(*frame);
    Executor executor;
    if (!executor.Run(*pipeline, *out).ok()) std::abort();
    return out;
  }();
  return *cas;
}

void BM_ExpertPerFrame(benchmark::State& state, const char* name) {
  const Cas& prepared = Prepared();
  auto annotator = BuiltinRegistry().Build(name);
  if (!annotator.ok()) {
    state.SkipWithError(annotator.status().ToString().c_str());
    return;
  }
  for (auto _ : state) {
    state.PauseTiming();
    Cas cas(prepared);
    state.ResumeTiming();
    const Status status = (*annotator)->Process(cas, RunContext{});
    benchmark::DoNotOptimize(status);
  }
  state.counters["hypotheses"] = static_cast<double>(prepared.hypotheses().size());
}

BENCHMARK_CAPTURE(BM_ExpertPerFrame, Color_baseline, "Color")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExpertPerFrame, ColorPrototype, "ColorPrototype")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExpertPerFrame, Shape_baseline, "Shape")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExpertPerFrame, FootprintShape, "FootprintShape")
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace sherlock

BENCHMARK_MAIN();
