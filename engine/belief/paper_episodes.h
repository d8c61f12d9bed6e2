#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/belief/belief_options.h"
#include "engine/scene/scene.h"

namespace sherlock {

class Pipeline;

/// One of the paper's pick-and-place episodes (its table of belief-state sizes), rebuilt as a
/// synthetic scene: `objects` on a counter, `tasks` pick-and-place moves, the camera panning
/// with fast head moves that blur frames.
struct PaperEpisodeSpec {
  int objects = 9;
  int tasks = 3;
  int robosherlock_filters_off = 15;  // what the paper reports
  int robosherlock_filters_on = 9;
};

/// Seeds of the episode scenes. Tuning (the belief state's options, the visibility test, the scene
/// layout) looked at seeds 1-101, 2001 and 3001; `sherlock fusion` learns on 1-8 and scores
/// 1001-1002. kPaperEpisodeHeldOutSeed and up were never looked at while tuning: the acceptance
/// table (`sherlock episodes`, paper_episodes_table_test) is run on them.
constexpr uint64_t kPaperEpisodeHeldOutSeed = 4001;

/// The paper's four: 9 / 15 / 20 / 25 objects, 3 / 4 / 6 / 10 tasks.
const std::vector<PaperEpisodeSpec>& PaperEpisodes();

/// The scene of `spec`, deterministic in `seed` (object colours, sizes, places and moves),
/// played at `rate_hz`.
Result<Scene> MakePaperEpisodeScene(const PaperEpisodeSpec& spec, uint64_t seed, double rate_hz);

/// The semantic map of the episode scenes: the counter top and the sideboard beside it.
std::vector<MapRegion> PaperEpisodeRegions();

/// The regions of the episodes' pick-and-place tasks (source and destination): the counter top.
/// The sideboard's kitchen things (a kettle, a toaster, a jar) are outside them: no true objects
/// of the episode, and what the region-of-interest filter keeps out of the belief state.
std::vector<std::string> PaperEpisodeTaskRegions();

/// What one run of an episode left in the belief state.
struct EpisodeOutcome {
  int true_objects = 0;      // scene objects in the task's regions at the end
  int believed_objects = 0;  // confirmed objects at the end
  int frames = 0;
  int frames_used = 0;
  /// Frames each filter dropped, and observations the region of interest dropped: the episode
  /// holds what every filter is for.
  int frames_blurred = 0;
  int frames_camera_moving = 0;
  int frames_static = 0;
  int observations_outside_region = 0;
  int ids_kept_through_moves = 0;  // moved objects whose belief object followed them
  /// True objects matched one to one to a confirmed belief object within 0.1 m of where the
  /// object finally is: the episode is exact when this equals both counts.
  int matched_one_to_one = 0;
  /// Scored after the run, one to one: true objects left without a confirmed belief object
  /// ("o3 at (x, y)"), and confirmed belief objects left without a true object ("obj-7 at (x, y),
  /// 12 observations"), duplicates of a matched object included.
  std::vector<std::string> lost;
  std::vector<std::string> spurious;
  /// Spurious belief objects that stand at an object outside the task's regions (counted in
  /// `spurious` too): what the region of interest keeps out.
  int outside_task_believed = 0;
};

/// Plays `scene` through `pipeline` (the continuous pipeline) into a fresh belief state with
/// `options`, its region of interest narrowed to `task_regions` (names of options.regions; empty:
/// every region). Ground truth is read only after the run, to score it: the true objects are the
/// scene's objects in `task_regions` at the end (all of them when it is empty). With `trace`, one
/// line per frame (time, verdict) and per observation (position, lowest point, votes, the object it
/// went to), then the true objects' first and last places: to find where a spurious object came
/// from.
Result<EpisodeOutcome> RunEpisode(const Scene& scene, const Pipeline& pipeline,
                                  const BeliefStateOptions& options,
                                  const std::vector<std::string>& task_regions,
                                  std::vector<std::string>* trace = nullptr);

}  // namespace sherlock
