// sherlock-episodes (`sherlock episodes`): the paper's table of pick-and-place episodes (9, 15,
// 20 and 25 objects; 3, 4, 6 and 10 tasks; the camera panning with fast, blurring head moves),
// rebuilt as synthetic episodes and run renderer -> continuous pipeline -> belief state with the
// frame filters off and on. Prints the objects in the belief state next to RoboSherlock's.
// Ground truth is used only to count the true objects after each run.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "annotators/register.h"
#include "engine/belief/paper_episodes.h"
#include "engine/pipeline/pipeline.h"
#include "server/common/paths.h"

int main(int argc, char** argv) {
  using namespace sherlock;
  CLI::App app{"Rebuild the paper's pick-and-place episodes table for Sherlock"};
  app.name("sherlock episodes");
  std::string pipeline_name = "continuous";
  // Tuning looked at seeds 1-101, 2001 and 3001; kPaperEpisodeHeldOutSeed (4001) and up are held
  // out (paper_episodes.h).
  uint64_t seed = kPaperEpisodeHeldOutSeed;
  double rate_hz = 10.0;
  app.add_option("--pipeline", pipeline_name, "pipeline name in config/pipelines, or a file")
      ->capture_default_str();
  app.add_option("--seed", seed,
                 "scene seed (1-101, 2001 and 3001 were used for tuning; 4001 and up are held out)")
      ->capture_default_str();
  app.add_option("--rate", rate_hz, "frame rate in Hz")->capture_default_str();
  bool explain = false;
  app.add_flag("--explain", explain,
               "after each run, name the true objects missing from the belief state and the "
               "spurious belief objects (scored against ground truth after the run)");
  std::string trace_path;
  app.add_option("--trace", trace_path,
                 "write every frame's observations and the objects they went to, both runs, to "
                 "this file (with the true objects' places, after the run)");
  int only = 0;
  app.add_option("--only", only, "run only the episode with this many objects (9, 15, 20, 25)");
  CLI11_PARSE(app, argc, argv);

  auto spec = LoadPipelineSpec(PipelinePath(pipeline_name));
  if (!spec.ok()) {
    std::fprintf(stderr, "sherlock episodes: %s\n", spec.status().ToString().c_str());
    return 2;
  }
  auto pipeline = Pipeline::Build(BuiltinRegistry(), *spec);
  if (!pipeline.ok()) {
    std::fprintf(stderr, "sherlock episodes: %s\n", pipeline.status().ToString().c_str());
    return 2;
  }
  std::printf("%-8s %-6s %-6s | %-13s %-13s | %-13s %-13s %-10s\n", "objects", "tasks", "frames",
              "RS filters off", "RS filters on", "filters off", "filters on", "on: 1-to-1");
  int exact = 0;
  int episodes = 0;
  for (const PaperEpisodeSpec& episode : PaperEpisodes()) {
    if (only != 0 && episode.objects != only) continue;
    ++episodes;
    auto scene = MakePaperEpisodeScene(episode, seed, rate_hz);
    if (!scene.ok()) {
      std::fprintf(stderr, "sherlock episodes: %s\n", scene.status().ToString().c_str());
      return 2;
    }
    BeliefStateOptions on;
    on.regions = PaperEpisodeRegions();
    BeliefStateOptions off = on;
    off.filters.blur = off.filters.camera_motion = off.filters.static_scene = false;
    off.filters.region_of_interest = false;
    std::vector<std::string> trace_off, trace_on;
    const bool tracing = !trace_path.empty();
    auto with_off = RunEpisode(*scene, *pipeline, off, PaperEpisodeTaskRegions(),
                               tracing ? &trace_off : nullptr);
    auto with_on =
        RunEpisode(*scene, *pipeline, on, PaperEpisodeTaskRegions(), tracing ? &trace_on : nullptr);
    if (!with_off.ok() || !with_on.ok()) {
      std::fprintf(stderr, "sherlock episodes: %s\n",
                   (with_off.ok() ? with_on.status() : with_off.status()).ToString().c_str());
      return 1;
    }
    if (tracing) {
      std::FILE* file = std::fopen(trace_path.c_str(), episodes == 1 ? "w" : "a");
      if (file == nullptr) {
        std::fprintf(stderr, "sherlock episodes: %s: cannot write\n", trace_path.c_str());
        return 2;
      }
      for (const auto* lines : {&trace_off, &trace_on}) {
        std::fprintf(file, "== %d objects, filters %s\n", episode.objects,
                     lines == &trace_off ? "off" : "on");
        for (const std::string& line : *lines) std::fprintf(file, "%s\n", line.c_str());
      }
      std::fclose(file);
    }
    if (explain) {
      for (const auto* run : {&*with_off, &*with_on}) {
        const char* which = run == &*with_off ? "off" : "on";
        for (const std::string& lost : run->lost)
          std::printf("  filters %s: lost %s\n", which, lost.c_str());
        for (const std::string& extra : run->spurious) {
          std::printf("  filters %s: spurious %s\n", which, extra.c_str());
        }
      }
    }
    // Exact means the right objects, not just the right number: every true object matched one to
    // one to a belief object and no belief object left over.
    exact += with_on->matched_one_to_one == with_on->true_objects &&
             with_on->believed_objects == with_on->true_objects;
    std::printf(
        "%-8d %-6d %-6d | %-13d %-13d | %-13d %-13d %-10d (on: %d of %d frames used, %d blurred, "
        "%d moving, %d static, %d observations outside the region; off: %zu spurious, %d of them "
        "things beside the task)\n",
        episode.objects, episode.tasks, with_on->frames, episode.robosherlock_filters_off,
        episode.robosherlock_filters_on, with_off->believed_objects, with_on->believed_objects,
        with_on->matched_one_to_one, with_on->frames_used, with_on->frames, with_on->frames_blurred,
        with_on->frames_camera_moving, with_on->frames_static, with_on->observations_outside_region,
        with_off->spurious.size(), with_off->outside_task_believed);
    std::fflush(stdout);
  }
  std::printf("filters on: exactly the true objects (one to one) in %d of %d episodes\n", exact,
              episodes);
  return exact == episodes ? 0 : 1;
}
