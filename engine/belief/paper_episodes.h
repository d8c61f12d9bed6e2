#pragma once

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

/// The paper's four: 9 / 15 / 20 / 25 objects, 3 / 4 / 6 / 10 tasks.
const std::vector<PaperEpisodeSpec>& PaperEpisodes();

/// The scene of `spec`, deterministic in `seed` (object colours, sizes, places and moves),
/// played at `rate_hz`.
Result<Scene> MakePaperEpisodeScene(const PaperEpisodeSpec& spec, uint64_t seed, double rate_hz);

/// The semantic map of the episode scenes: the counter top.
std::vector<MapRegion> PaperEpisodeRegions();

/// What one run of an episode left in the belief state.
struct EpisodeOutcome {
  int true_objects = 0;
  int believed_objects = 0;  // confirmed objects at the end
  int frames = 0;
  int frames_used = 0;
  int ids_kept_through_moves = 0;  // moved objects whose belief object followed them
  /// Scored after the run against where the objects finally are: true objects with no confirmed
  /// belief object within 0.1 m ("o3 at (x, y)"), and confirmed belief objects with no true object
  /// there ("obj-7 at (x, y), 12 observations").
  std::vector<std::string> lost;
  std::vector<std::string> spurious;
};

/// Plays `scene` through `pipeline` (the continuous pipeline) into a fresh belief state with
/// `options`. Ground truth is read only after the run, to score it. With `trace`, one line per
/// frame (time, verdict) and per observation (position, lowest point, votes, the object it went
/// to), then the true objects' first and last places: to find where a spurious object came from.
Result<EpisodeOutcome> RunEpisode(const Scene& scene, const Pipeline& pipeline,
                                  const BeliefStateOptions& options,
                                  std::vector<std::string>* trace = nullptr);

}  // namespace sherlock
