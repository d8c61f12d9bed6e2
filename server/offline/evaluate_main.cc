// sherlock-evaluate (`sherlock evaluate`): runs a pipeline on the labelled mOSD learn scenes and
// prints object recall, precision and the share of exact object counts per category, for the even
// (tuning) and odd (held-out) scenes separately. With --synthetic it renders the built-in scenes
// instead and prints recall, precision and the colour, shape and size words against the
// renderer's ground truth (held-out seeds by default; --details names every miss and its cause).

#include <CLI/CLI.hpp>
#include <cstdio>

#include "annotators/evaluation/mosd_evaluation.h"
#include "annotators/evaluation/synthetic_evaluation.h"
#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/scene/builtin_scenes.h"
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
  app.add_flag(
      "--verbose", verbose,
      "with --per-scene: planes, labelled objects, hypotheses; with --synthetic: supports");
  bool synthetic = false, details = false;
  std::vector<uint64_t> seeds(std::begin(kSyntheticHeldOutSeeds), std::end(kSyntheticHeldOutSeeds));
  std::vector<std::string> scene_names = BuiltinSceneNames();
  app.add_flag("--synthetic", synthetic,
               "evaluate on the built-in synthetic scenes instead of the mOSD labels");
  app.add_option("--seeds", seeds, "with --synthetic: render seeds (default: the held-out ones)");
  app.add_option("--scene", scene_names, "with --synthetic: built-in scene names (default: all)");
  app.add_flag("--details", details, "with --synthetic: every miss with its cause, every extra");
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
  if (synthetic) {
    auto supports = [&](const std::string& name, uint64_t seed, const Cas& cas) {
      const auto planes = cas.View<SupportPlanes>(kPlanesView);
      if (!verbose || planes == nullptr || !cas.frame().X_WC) return;
      std::printf("%s seed %llu supports:", name.c_str(), static_cast<unsigned long long>(seed));
      for (const SupportPlane& plane : planes->planes) {
        const Eigen::Vector3d c_W = *cas.frame().X_WC * plane.centroid_C.cast<double>();
        std::printf(" z=%.3f (%zu px)", c_W.z(), plane.inlier_pixels.size());
      }
      std::printf("\n");
    };
    auto report = EvaluateSynthetic(*pipeline, executor, scene_names, seeds, {}, supports);
    if (!report.ok()) {
      std::fprintf(stderr, "sherlock evaluate: %s\n", report.status().ToString().c_str());
      return 1;
    }
    std::printf("pipeline '%s' on the synthetic scenes, seeds", pipeline->name().c_str());
    for (uint64_t seed : seeds) std::printf(" %llu", static_cast<unsigned long long>(seed));
    std::printf(
        " (objects of 3 cm and more, 200 px and half of them visible; centroids within 5 cm)\n%s",
        FormatSyntheticReport(*report, details).c_str());
    return 0;
  }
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
