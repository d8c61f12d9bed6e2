// sherlock-fusion (`sherlock fusion`): learns the experts' reliabilities from synthetic ground
// truth and prints how well the fused annotations do against every single expert.
//
//   sherlock fusion --learn config/reliabilities.yaml     # learn on the learning seeds
//   sherlock fusion --reliabilities config/reliabilities.yaml   # score on held-out seeds
//
// Scenes are the paper's pick-and-place episodes (engine/belief/paper_episodes.h) at a low frame
// rate, the episode of seed s being PaperEpisodes()[s % 4]. The pipeline is the continuous one
// plus, when it lacks them, the second colour and shape experts. Ground truth is used only to
// label the experts' votes, never by the pipeline.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "annotators/register.h"
#include "engine/belief/fusion_evaluation.h"
#include "engine/belief/paper_episodes.h"
#include "engine/pipeline/pipeline.h"
#include "engine/pipeline/pipeline_spec.h"
#include "server/common/paths.h"

namespace {

// The experts fused besides those of the continuous pipeline.
constexpr const char* kExtraExperts[] = {"ColorPrototype", "FootprintShape"};

int Fail(const sherlock::Status& status) {
  std::fprintf(stderr, "sherlock fusion: %s\n", status.ToString().c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Learn the experts' reliabilities; score fused annotations against single experts"};
  app.name("sherlock fusion");
  std::string learn_path, reliabilities_path, pipeline_name = "continuous";
  uint64_t first_seed = 0;
  int seed_count = 8;
  double rate_hz = 1.0;
  auto* learn = app.add_option("--learn", learn_path, "learn and write the reliabilities YAML");
  app.add_option("--reliabilities", reliabilities_path, "reliabilities YAML to score with")
      ->excludes(learn);
  app.add_option("--pipeline", pipeline_name, "pipeline name in config/pipelines, or a file")
      ->capture_default_str();
  app.add_option("--first-seed", first_seed,
                 "first scene seed (default: 1 to learn, 1001 to score; keep them apart)");
  app.add_option("--seeds", seed_count, "number of consecutive seeds")->capture_default_str();
  app.add_option("--rate", rate_hz, "frame rate of the episodes, Hz")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const bool learning = !learn_path.empty();
  if (!learning && reliabilities_path.empty()) {
    std::fprintf(stderr, "sherlock fusion: give --learn FILE or --reliabilities FILE\n");
    return 2;
  }
  if (first_seed == 0) first_seed = learning ? 1 : 1001;

  auto spec = LoadPipelineSpec(PipelinePath(pipeline_name));
  if (!spec.ok()) return Fail(spec.status());
  for (const char* expert : kExtraExperts) {
    bool present = false;
    for (const StepSpec& step : spec->steps) present = present || step.annotator == expert;
    if (!present) spec->steps.push_back({expert, {}});
  }
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) return Fail(pipeline.status());

  ExpertReliabilities reliabilities;
  if (!learning) {
    auto loaded = ExpertReliabilities::Load(reliabilities_path);
    if (!loaded.ok()) return Fail(loaded.status());
    reliabilities = std::move(*loaded);
  }
  FusionScorer scorer(reliabilities);
  int frames = 0;
  for (uint64_t seed = first_seed; seed < first_seed + static_cast<uint64_t>(seed_count); ++seed) {
    const PaperEpisodeSpec& episode = PaperEpisodes()[seed % PaperEpisodes().size()];
    auto scene = MakePaperEpisodeScene(episode, seed, rate_hz);
    if (!scene.ok()) return Fail(scene.status());
    auto used = ForEachLabelledFrame(*scene, *pipeline, [&](const std::vector<LabelledVotes>& v) {
      if (learning) {
        LearnFrom(v, &reliabilities);
      } else {
        scorer.Add(v);
      }
    });
    if (!used.ok()) return Fail(used.status());
    scorer.EndScene();
    frames += *used;
    std::fprintf(stderr, "seed %llu (%d objects): %d frames used\n",
                 static_cast<unsigned long long>(seed), episode.objects, *used);
  }
  if (learning) {
    if (Status saved = reliabilities.Save(learn_path); !saved.ok()) return Fail(saved);
    std::printf("learned from %d frames of seeds %llu-%llu; wrote %s\n", frames,
                static_cast<unsigned long long>(first_seed),
                static_cast<unsigned long long>(first_seed + seed_count - 1), learn_path.c_str());
    for (const std::string type : {"SemanticColor", "Shape"}) {
      for (const std::string& source : reliabilities.Sources(type)) {
        std::printf("  %-14s %-16s accuracy %.3f\n", type.c_str(), source.c_str(),
                    reliabilities.Accuracy(type, source));
      }
    }
    return 0;
  }
  std::printf("seeds %llu-%llu, %d frames, reliabilities %s\n",
              static_cast<unsigned long long>(first_seed),
              static_cast<unsigned long long>(first_seed + seed_count - 1), frames,
              reliabilities_path.c_str());
  std::printf("%s", FormatFusionScores(scorer.scores()).c_str());
  // Exit status: 0 when, for every type, the fused value is at least as accurate as the best
  // single expert per object (what the belief state holds).
  bool holds = true;
  for (const auto& [type, score] : scorer.scores()) {
    double best = 0.0;
    for (const auto& [source, tally] : score.single_per_object)
      best = std::max(best, tally.accuracy());
    holds = holds && score.fused_per_object.accuracy() >= best;
  }
  std::printf("fused >= best single expert per object: %s\n", holds ? "yes" : "no");
  return holds ? 0 : 1;
}
