// sherlock-evaluate (`sherlock evaluate`): runs a pipeline on the labelled mOSD learn scenes and
// prints object recall, precision and the share of exact object counts per category, for the even
// (tuning) and odd (held-out) scenes separately.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "annotators/evaluation/mosd_evaluation.h"
#include "annotators/register.h"
#include "server/common/paths.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Evaluate a pipeline's object hypotheses against the mOSD human labels"};
  app.name("sherlock evaluate");
  std::string pipeline_name = "continuous";
  std::string folder = DataDir() + "/mosd-learn";
  bool per_scene = false;
  std::vector<int> scenes;
  app.add_option("--pipeline", pipeline_name, "pipeline name in config/pipelines, or a file")
      ->capture_default_str();
  app.add_option("--data", folder, "folder with learn0.pcd .. learn44.pcd")->capture_default_str();
  app.add_option("--scenes", scenes, "scene numbers (default: all 45)")->check(CLI::Range(0, 44));
  app.add_flag("--per-scene", per_scene, "also print each scene's counts");
  CLI11_PARSE(app, argc, argv);
  if (scenes.empty()) {
    for (int i = 0; i <= 44; ++i) scenes.push_back(i);
  }

  auto spec = LoadPipelineSpec(PipelinePath(pipeline_name));
  if (!spec.ok()) {
    std::fprintf(stderr, "sherlock evaluate: %s\n", spec.status().ToString().c_str());
    return 2;
  }
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) {
    std::fprintf(stderr, "sherlock evaluate: %s\n", pipeline.status().ToString().c_str());
    return 2;
  }
  Executor executor;
  auto results = EvaluateMosd(folder, *pipeline, executor, scenes);
  if (!results.ok()) {
    std::fprintf(stderr, "sherlock evaluate: %s\n", results.status().ToString().c_str());
    return 1;
  }
  std::printf("pipeline '%s' on %zu mOSD scenes in %s (match: centroids within %.0f cm)\n",
              pipeline->name().c_str(), results->size(), folder.c_str(),
              kMosdMatchDistance_m * 100);
  if (per_scene) {
    for (const auto& r : *results) {
      std::printf("learn%-3d %-10s objects %2d hyps %2d matched %2d\n", r.index, r.category.c_str(),
                  r.counts.truth, r.counts.hypotheses, r.counts.matched);
    }
  }
  std::printf("%s", FormatMosdReport(*results).c_str());
  return 0;
}
