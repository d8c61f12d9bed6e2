// sherlock-evaluate (`sherlock evaluate`): runs a pipeline on the labelled mOSD learn scenes and
// prints object recall, precision and the share of exact object counts per category, for the even
// (tuning) and odd (held-out) scenes separately.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "annotators/evaluation/mosd_evaluation.h"
#include "annotators/register.h"
#include "engine/cas/annotations.h"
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
  bool verbose = false;
  app.add_flag("--per-scene", per_scene, "also print each scene's counts");
  app.add_flag("--verbose", verbose, "with --per-scene: planes, labelled objects, hypotheses");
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
  auto inspect = [&](const MosdSceneResult& r, const Cas& cas) {
    if (!per_scene) return;
    std::printf("learn%-3d %-10s objects %2d hyps %2d matched %2d\n", r.index, r.category.c_str(),
                r.counts.truth, r.counts.hypotheses, r.counts.matched);
    if (!verbose) return;
    if (const auto planes = cas.View<SupportPlanes>(kPlanesView)) {
      std::printf("  up %+.2f %+.2f %+.2f%s\n", planes->up_C.x(), planes->up_C.y(),
                  planes->up_C.z(), planes->up_from_pose ? " (pose)" : "");
      for (const auto& p : planes->planes) {
        std::printf("  plane n %+.2f %+.2f %+.2f d %+.3f inliers %zu\n", p.normal_C.x(),
                    p.normal_C.y(), p.normal_C.z(), p.offset_m, p.inlier_pixels.size());
      }
    }
    for (const LabelledObject& o : MosdObjects(cas.frame())) {
      std::printf("  truth %d at %+.3f %+.3f %+.3f (%zu px)\n", o.object_id, o.centroid_C.x(),
                  o.centroid_C.y(), o.centroid_C.z(), o.pixel_count);
    }
    for (const Hypothesis& h : cas.hypotheses()) {
      const Cluster* c = h.Get<Cluster>();
      if (c == nullptr) continue;
      std::printf("  hyp %d at %+.3f %+.3f %+.3f (%zu px) roi %d %d %d %d\n", h.id(),
                  c->centroid_C.x(), c->centroid_C.y(), c->centroid_C.z(), h.pixels().size(),
                  h.roi().x, h.roi().y, h.roi().width, h.roi().height);
    }
  };
  auto results = EvaluateMosd(folder, *pipeline, executor, scenes, inspect);
  if (!results.ok()) {
    std::fprintf(stderr, "sherlock evaluate: %s\n", results.status().ToString().c_str());
    return 1;
  }
  std::printf("pipeline '%s' on %zu mOSD scenes in %s (match: centroids within %.0f cm)\n",
              pipeline->name().c_str(), results->size(), folder.c_str(),
              kMosdMatchDistance_m * 100);
  std::printf("%s", FormatMosdReport(*results).c_str());
  return 0;
}
