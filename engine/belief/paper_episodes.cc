#include "engine/belief/paper_episodes.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "engine/belief/belief_state.h"
#include "engine/belief/world_snapshot.h"
#include "engine/cas/cas.h"
#include "engine/pipeline/executor.h"
#include "engine/scene/scene_yaml.h"
#include "engine/sources/episode_source.h"

namespace sherlock {
namespace {

// The counter: 1.6 x 0.7 m, top at 0.85 m, centred at (0, 0.3).
constexpr double kCounterHalfX = 0.8, kCounterY0 = -0.05, kCounterY1 = 0.65, kCounterTop = 0.85;
constexpr const char* kColors[] = {"red",    "green", "blue",    "yellow",
                                   "orange", "cyan",  "magenta", "brown"};

// The sideboard beside the counter's right end: 0.5 x 0.6 m, top at 0.75 m, centred at
// (1.1, 0.35). Kitchen things stand on it that no pick and place of the episode touches; the head
// sees it at the right end of every pan.
constexpr double kSideboardX = 1.1, kSideboardY = 0.35, kSideboardTop = 0.75;
constexpr double kSideboardHalfX = 0.25, kSideboardHalfY = 0.3;

// Where a belief object and a true object count as the same, metres (objects stand 0.16 m apart).
constexpr double kScoreRadius_m = 0.1;

// The scene objects that stand, at the end, in one of `options`' regions named `task_regions`:
// the objects of the task (all of them when no task regions are given).
std::vector<char> InTask(const Scene& scene, const BeliefStateOptions& options,
                         const std::vector<std::string>& task_regions) {
  std::vector<char> in_task(scene.objects.size(), task_regions.empty() ? 1 : 0);
  for (size_t t = 0; t < scene.objects.size(); ++t) {
    for (const MapRegion& region : options.regions) {
      const bool task =
          std::find(task_regions.begin(), task_regions.end(), region.name) != task_regions.end();
      if (task && region.Contains(scene.objects[t].X_WO.translation())) in_task[t] = 1;
    }
  }
  return in_task;
}

std::string At(const Eigen::Vector3d& p) {
  char text[64];
  std::snprintf(text, sizeof(text), "(%.2f, %.2f, %.2f)", p.x(), p.y(), p.z());
  return text;
}

// Ground truth enters only here, after the run. One to one: each true object is matched to at
// most one confirmed belief object and each belief object to at most one true object, nearest
// pairs first (a duplicate next to a true object is spurious, not a second hit).
// Objects outside the task's regions are no true objects of the episode: a belief object at one
// of them is spurious, and named so.
void ScoreAgainstTruth(const Scene& scene, const std::vector<char>& in_task,
                       const WorldSnapshot& snapshot, EpisodeOutcome* out) {
  const auto believed = snapshot.Confirmed();
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // (distance, true, believed)
  for (size_t t = 0; t < scene.objects.size(); ++t) {
    // Object poses are at their base; belief positions at the box centre: compare on the ground.
    const Eigen::Vector3d centre = scene.objects[t].X_WO.translation();
    for (size_t b = 0; b < believed.size(); ++b) {
      const Eigen::Vector3d d = believed[b]->position_W - centre;
      const double distance = Eigen::Vector2d(d.x(), d.y()).norm();
      if (distance < kScoreRadius_m) pairs.emplace_back(distance, t, b);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> true_used(scene.objects.size(), 0), believed_used(believed.size(), 0);
  std::vector<std::string> at_object(believed.size());  // an object outside the task's regions
  for (const auto& [distance, t, b] : pairs) {
    if (true_used[t] || believed_used[b]) continue;
    true_used[t] = believed_used[b] = 1;
    if (in_task[t]) {
      ++out->matched_one_to_one;
    } else {
      believed_used[b] = 0;
      at_object[b] = " (" + scene.objects[t].id + ", outside the task's regions)";
      ++out->outside_task_believed;
    }
  }
  for (size_t t = 0; t < scene.objects.size(); ++t) {
    if (!true_used[t] && in_task[t]) {
      out->lost.push_back(scene.objects[t].id + " at " + At(scene.objects[t].X_WO.translation()));
    }
  }
  for (size_t b = 0; b < believed.size(); ++b) {
    if (believed_used[b]) continue;
    out->spurious.push_back(believed[b]->id + " at " + At(believed[b]->position_W) + ", " +
                            std::to_string(believed[b]->observations) + " observations" +
                            at_object[b]);
  }
}

}  // namespace

const std::vector<PaperEpisodeSpec>& PaperEpisodes() {
  static const std::vector<PaperEpisodeSpec> episodes = {
      {9, 3, 15, 9}, {15, 4, 26, 20}, {20, 6, 49, 28}, {25, 10, 54, 31}};
  return episodes;
}

std::vector<MapRegion> PaperEpisodeRegions() {
  MapRegion counter;
  counter.name = "counter_top";
  counter.category = "CounterTop";
  counter.relation = "on";
  counter.min_W = {-kCounterHalfX, kCounterY0, kCounterTop - 0.02};
  counter.max_W = {kCounterHalfX, kCounterY1, kCounterTop + 0.22};  // a held object is above it
  MapRegion sideboard;
  sideboard.name = "sideboard_top";
  sideboard.category = "CounterTop";
  sideboard.relation = "on";
  sideboard.min_W = {kSideboardX - kSideboardHalfX, kSideboardY - kSideboardHalfY,
                     kSideboardTop - 0.02};
  sideboard.max_W = {kSideboardX + kSideboardHalfX, kSideboardY + kSideboardHalfY,
                     kSideboardTop + 0.4};
  return {counter, sideboard};
}

std::vector<std::string> PaperEpisodeTaskRegions() { return {"counter_top"}; }

Result<Scene> MakePaperEpisodeScene(const PaperEpisodeSpec& spec, uint64_t seed, double rate_hz) {
  std::mt19937 rng(static_cast<uint32_t>(seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Places on a grid over the counter with room to spare, so objects never touch; the free
  // places are where picked objects go.
  struct Place {
    double x, y;
    int row;  // 0 nearest the robot
  };
  std::vector<Place> places;
  const int columns = 9, rows = 4;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) places.push_back({-0.68 + c * 0.17, 0.05 + r * 0.16, r});
  }
  std::shuffle(places.begin(), places.end(), rng);
  const int needed = spec.objects + spec.tasks;
  if (needed > static_cast<int>(places.size())) {
    return InvalidArgument("paper episode: " + std::to_string(needed) + " places needed, " +
                           std::to_string(places.size()) + " on the counter");
  }
  // Objects are set out as people set a counter in front of a robot: the farther the row, the
  // taller the objects (each row 3 cm taller, 3 cm of spread), so every object shows its top
  // over those in front of it from the robot's head. With heights drawn at random a tall box
  // in front hid a lower one behind it from every view, an object no perceiver could count.
  auto height_in_row = [&](int row) { return 0.07 + 0.03 * row + 0.03 * unit(rng); };
  // A picked object goes to a free place in its own row (the nearest row when its row is full),
  // which keeps the rows' heights in order.
  std::vector<int> destination(spec.tasks, -1);
  {
    std::vector<char> taken(places.size(), 0);
    for (int i = 0; i < spec.objects; ++i) taken[i] = 1;
    for (int k = 0; k < spec.tasks; ++k) {
      const int row = places[k % spec.objects].row;
      int best = -1;
      for (size_t p = spec.objects; p < places.size(); ++p) {
        if (taken[p]) continue;
        if (best < 0 || std::abs(places[p].row - row) < std::abs(places[best].row - row)) {
          best = static_cast<int>(p);
        }
      }
      destination[k] = best;  // there are needed <= places.size() places, so one is free
      taken[best] = 1;
    }
  }
  // The head pans for 6 s plus 2 s per task, then rests 2 s over the counter while the robot
  // finishes: a still, unchanged stretch, what the static-scene filter skips.
  const double pans_s = 6.0 + 2.0 * spec.tasks;
  const double duration_s = pans_s + 2.0;
  std::ostringstream y;
  y << "name: paper-episode-" << spec.objects << "\nseed: " << seed << "\n"
    << "camera: {position: [0.0, -0.75, 1.6], look_at: [0.0, 0.3, 0.85]}\n"
    << "supports:\n  - {id: counter, kind: table, color: white, center: [0.0, 0.3],"
    << " size: [1.6, 0.7], height: 0.85}\n"
    << "  - {id: sideboard, kind: table, color: white, center: [" << kSideboardX << ", "
    << kSideboardY << "], size: [" << 2 * kSideboardHalfX << ", " << 2 * kSideboardHalfY
    << "], height: " << kSideboardTop << "}\nobjects:\n";
  for (int i = 0; i < spec.objects; ++i) {
    const char* color = kColors[(i + seed) % std::size(kColors)];
    const double w = 0.06 + 0.04 * unit(rng), d = 0.06 + 0.03 * unit(rng);
    const double h = height_in_row(places[i].row);
    if (i % 3 == 2) {
      y << "  - {id: o" << i << ", class: Can, kind: cylinder, color: " << color
        << ", diameter: " << d << ", height: " << h << ", at: [" << places[i].x << ", "
        << places[i].y << "]}\n";
    } else {
      y << "  - {id: o" << i << ", class: Box, kind: box, color: " << color << ", size: [" << w
        << ", " << d << ", " << h << "], at: [" << places[i].x << ", " << places[i].y
        << "], yaw_deg: " << static_cast<int>(unit(rng) * 40 - 20) << "}\n";
    }
  }
  // The kitchen beyond the task: a kettle, a toaster and a jar on the sideboard, in view at the
  // right end of the pans and outside the region of interest of every pick and place (source and
  // destination are the counter). Their colours follow the seed; a stream of their own keeps the
  // counter's layout what it was before they were added.
  const char* kitchen_colors[] = {kColors[(seed + 3) % std::size(kColors)],
                                  kColors[(seed + 5) % std::size(kColors)], "grey"};
  y << "  - {id: k0, class: Kettle, kind: cylinder, color: " << kitchen_colors[0]
    << ", diameter: 0.15, height: 0.22, at: [" << kSideboardX - 0.13 << ", 0.18], on: sideboard}\n"
    << "  - {id: k1, class: Toaster, kind: box, color: " << kitchen_colors[1]
    << ", size: [0.14, 0.22, 0.17], at: [" << kSideboardX + 0.07
    << ", 0.38], yaw_deg: 0, on: sideboard}\n"
    << "  - {id: k2, class: Jar, kind: cylinder, color: " << kitchen_colors[2]
    << ", diameter: 0.1, height: 0.14, at: [" << kSideboardX - 0.13 << ", 0.52], on: sideboard}\n";
  y << "episode:\n  rate_hz: " << rate_hz << "\n  duration_s: " << duration_s
    << "\n  exposure_s: 0.04\n  trajectory:\n";
  // The head pans between the counter's ends; every pan ends with a fast move (0.2 s).
  const double pan = 0.45;
  double t = 0.0;
  int side = 1;
  y << "    - {t: 0.0, position: [0.0, -0.75, 1.6], look_at: [0.0, 0.3, 0.85]}\n";
  while (t + 2.0 <= pans_s) {
    y << "    - {t: " << t + 1.8 << ", position: [0.0, -0.75, 1.6], look_at: [" << side * pan * 0.3
      << ", 0.3, 0.85]}\n";
    y << "    - {t: " << t + 2.0 << ", position: [0.0, -0.75, 1.6], look_at: [" << side * pan
      << ", 0.3, 0.85]}\n";
    t += 2.0;
    side = -side;
  }
  y << "  events:\n";
  for (int k = 0; k < spec.tasks; ++k) {
    const int object = k % spec.objects;
    const double at_s = 1.0 + 2.0 * k + 1.0;
    y << "    - {t: " << at_s << ", action: pick, object: o" << object << ", lift_m: 0.3}\n";
    y << "    - {t: " << at_s + 0.6 << ", action: move, object: o" << object << ", at: ["
      << places[destination[k]].x << ", " << places[destination[k]].y << "]}\n";
    // Set down on the counter at the new place (a move keeps the height; a negative lift lowers).
    y << "    - {t: " << at_s + 1.0 << ", action: pick, object: o" << object << ", lift_m: -0.3}\n";
  }
  return ParseSceneYaml(y.str(), "paper-episode-" + std::to_string(spec.objects));
}

namespace {

void TraceFrame(const Cas& cas, const UpdateReport& report, std::vector<std::string>* trace) {
  char line[160];
  std::snprintf(line, sizeof(line), "t=%.2f %s: %d observations, %d created, %d missed, %d gone",
                cas.frame().stamp_ns * 1e-9, FrameVerdictName(report.verdict), report.observations,
                report.created, report.missed, report.disappeared);
  trace->push_back(line);
  if (report.verdict != FrameVerdict::kUse) return;
  for (const Observation& obs : ObservationsOf(cas)) {
    std::string to = "- (outside the region)";
    for (const auto& [hypothesis, id] : report.assignments) {
      if (hypothesis == obs.hypothesis_id) to = id;
    }
    std::string words;
    for (const ExpertVote& vote : obs.votes) words += " " + vote.source + "=" + vote.value;
    trace->push_back("  " + At(obs.position_W) + " bottom " + std::to_string(obs.bottom_z_W) +
                     words + " -> " + to);
  }
}

}  // namespace

Result<EpisodeOutcome> RunEpisode(const Scene& scene, const Pipeline& pipeline,
                                  const BeliefStateOptions& options,
                                  const std::vector<std::string>& task_regions,
                                  std::vector<std::string>* trace) {
  auto opened = BeliefState::Open(options);
  if (!opened.ok()) return opened.status();
  BeliefState& belief = **opened;
  // The pick and place narrows the region of interest to its source and destination, as the
  // daemon does when a task starts.
  if (Status narrowed = belief.SetActiveRegions(task_regions); !narrowed.ok()) return narrowed;
  EpisodeSource source(scene);
  Executor executor;
  EpisodeOutcome outcome;
  for (;;) {
    auto frame = source.Next();
    if (!frame.ok()) {
      if (frame.status().code() == StatusCode::kOutOfRange) break;
      return frame.status();
    }
    // The pipeline and the consumers see the frame without its ground truth.
    auto blind = std::make_shared<Frame>(**frame);
    blind->ground_truth = nullptr;
    Cas cas(std::move(blind));
    FrameReport report = executor.Run(pipeline, cas);
    if (!report.ok()) return report.FirstError().WithContext(scene.name);
    ++outcome.frames;
    const UpdateReport update = belief.Update(cas);
    switch (update.verdict) {
      case FrameVerdict::kUse:
        ++outcome.frames_used;
        break;
      case FrameVerdict::kBlurred:
        ++outcome.frames_blurred;
        break;
      case FrameVerdict::kCameraMoving:
        ++outcome.frames_camera_moving;
        break;
      case FrameVerdict::kStaticScene:
        ++outcome.frames_static;
        break;
    }
    outcome.observations_outside_region += update.outside_region;
    if (trace != nullptr) TraceFrame(cas, update, trace);
  }
  const auto snapshot = belief.Snapshot();
  outcome.believed_objects = snapshot->CountConfirmed();
  const std::vector<char> in_task = InTask(source.scene(), options, task_regions);
  outcome.true_objects = static_cast<int>(std::count(in_task.begin(), in_task.end(), 1));
  ScoreAgainstTruth(source.scene(), in_task, *snapshot, &outcome);
  if (trace != nullptr) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      trace->push_back("truth " + scene.objects[i].id + " from " +
                       At(scene.objects[i].X_WO.translation()) + " to " +
                       At(source.scene().objects[i].X_WO.translation()));
    }
    for (const auto& object : snapshot->Confirmed()) {
      trace->push_back("belief " + object->id + " at " + At(object->position_W) + ", " +
                       std::to_string(object->observations) + " observations, seen " +
                       std::to_string(object->first_seen_ns * 1e-9) + "-" +
                       std::to_string(object->last_seen_ns * 1e-9) + " s" +
                       (object->disappeared ? ", disappeared" : ""));
    }
  }
  return outcome;
}

}  // namespace sherlock
