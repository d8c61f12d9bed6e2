#pragma once

#include <functional>
#include <memory>

#include "engine/annotator/registry.h"
#include "engine/belief/belief_state.h"
#include "engine/pipeline/executor.h"
#include "kb/matching/matcher.h"
#include "kb/planning/planner.h"
#include "server/daemon/belief_candidates.h"
#include "server/daemon/plan_cache.h"
#include "server/daemon/task_registry.h"
#include "server/service/query_handler.h"

namespace sherlock {

/// The latest analysed frame and which belief-state object each of its hypotheses became.
struct LatestAnalysis {
  std::shared_ptr<const Cas> cas;
  std::vector<std::pair<int, std::string>> assignments;  // hypothesis id -> object id
};

/// What the handler reads. Everything outlives the handler.
struct PerceptionContext {
  std::function<LatestAnalysis()> latest;
  /// Read through snapshots; the one write is inspect's AddInspected (queued for the loop).
  BeliefState* belief = nullptr;
  const kb::Planner* planner = nullptr;
  const kb::Matcher* matcher = nullptr;
  const Registry* registry = nullptr;
  const PipelineSpec* continuous = nullptr;
  Executor* executor = nullptr;  // runs planned pipelines, never the loop's executor
  /// Waits up to `timeout` for a frame newer than `seen` to reach the belief state; returns the
  /// number of the newest frame so far.
  std::function<uint64_t(uint64_t seen, std::chrono::milliseconds timeout)> wait_for_frame;
  TaskRegistry* tasks = nullptr;
  /// Makes the continuous loop run `pipeline` from its next frame on; null: its own again.
  std::function<void(std::shared_ptr<const Pipeline> pipeline)> swap_pipeline;
  /// How fresh the belief state is now; every answer carries it. Null: not stamped.
  std::function<AnswerFreshness()> freshness;
  /// Plans kept for repeated detects and counts (PlanCache); 0 plans every query.
  size_t plan_cache_entries = PlanCache::kDefaultCapacity;
};

/// The matches of a description, ranked by confidence, and where they came from.
struct FoundObjects {
  SnapshotCandidates::Candidates candidates;  // never null
  std::vector<kb::ObjectMatch> ranked;
  std::string source;       // "belief state" or "planned pipeline (N annotators)"
  std::string explanation;  // why nothing matched, when nothing did
};

/// Answers queries from what the daemon perceives.
/// - Every query is parsed first: syntax errors come back with line and column.
/// - detect: planned against the continuous pipeline. When the continuous pipeline perceives
///   everything asked for, the belief state's snapshot answers at once. Otherwise the planned
///   experts run on a copy of the latest Cas (RunPlanned), here on the query pool (never on the
///   loop's thread), and its hypotheses are matched; those that coincide with a belief-state object
///   (within 5 cm) answer with its id.
/// - inspect: the experts the planner picks for the keywords, from the object's fused class and
///   shape (a cylindrical container's :volume the cylinder fitter, its :opening the circle fit at
///   its top, a cup's :grasp-points its handle, :keypoints ORB, :sift SIFT, :class the
///   classifier), run like a detect's experts on a copy of the latest Cas that keeps only the
///   object's hypothesis (the one the belief state assigned to it, else the nearest within
///   6 cm); they answer what they measured, the belief state the rest. A keyword whose
///   expert found nothing answers "none" at confidence 0. What they measured is added to the
///   object in the belief state (AddInspected: kept through moves and restarts, on the world
///   topic as "inspected.<keyword>"); an object out of view is answered from it when every
///   keyword was measured before, saying when.
/// - count: the objects a detect of the target finds (within a region when the target has
///   (pose x y z) and (width w)), then a final answer "N counted". A product whose size the
///   knowledge base gives, in a region (a facing: pose of its front on the floor, its width), is
///   counted by volume instead: the planner's count pipeline (the counting expert the knowledge
///   base names, FacingCount, and what it reads) on the latest frame, hidden products included.
/// - track: after every frame, the pose of one object (given by (id #uid), else the best match of
///   the target when it is first seen) until (command stop), the client goes away or the daemon
///   stops. A task holds a query worker while it runs (TaskRegistry has the limits).
/// - scan: the continuous loop runs the pipeline planned for the target (the continuous one plus
///   the experts the target needs) until (command stop) or the client goes away; each object
///   that comes to match in the belief state (which fuses the frames) is sent once. One scan at
///   a time: a second is refused (FailedPrecondition) naming the first.
/// detect and count reuse the plan made for the same text while what the planner read of the
/// belief state is unchanged (PlanCache).
/// Answers are ranked by confidence; an empty answer says why nothing matched. Every answer
/// carries the freshness of the perception behind it (stale when the sensor stalled or ended).
/// Thread-safety: Handle() runs concurrently on the query pool; it only reads snapshots.
class PerceptionHandler final : public QueryHandler {
 public:
  explicit PerceptionHandler(PerceptionContext context)
      : context_(std::move(context)), plans_(context_.plan_cache_entries) {}
  void Handle(const IncomingQuery& query, AnswerSink& sink) override;

 private:
  void Detect(const std::string& text, const query::Query& query,
              const query::Description& description, AnswerSink& sink);
  void Inspect(const query::InspectQuery& inspect, AnswerSink& sink);
  void Count(const std::string& text, const query::TaskQuery& task, AnswerSink& sink);
  /// A count the planner made by volume (a product of known size in a facing): its pipeline on
  /// the latest frame; every hypothesis of its counting expert is one product, hidden ones too.
  void CountByVolume(const kb::Plan& plan, AnswerSink& sink);
  void Track(const IncomingQuery& incoming, const query::Description& target, AnswerSink& sink);
  void Scan(const IncomingQuery& incoming, const query::Description& target, AnswerSink& sink);
  void Task(const IncomingQuery& incoming, const query::TaskQuery& task, AnswerSink& sink);
  /// The plan of `query` (whose text is `text`) against `believed`, from plans_ when made before.
  PlanCache::Entry PlanOf(const std::string& text, const query::Query& query,
                          const std::vector<kb::CandidateObject>& believed);
  /// Plans `query` against the belief state, then FindPlanned.
  Result<FoundObjects> Find(const std::string& text, const query::Query& query,
                            const query::Description& description);
  /// The matches of `description` among `believed`, or, when `plan` needs experts, among the
  /// hypotheses of its run on the latest frame (those near a believed object take its id).
  Result<FoundObjects> FindPlanned(const kb::Plan& plan, const query::Description& description,
                                   SnapshotCandidates::Candidates believed);
  PerceptionContext context_;
  PlanCache plans_;              // detect's and count's, shared by the query workers
  SnapshotCandidates believed_;  // of the latest snapshot, shared by the query workers
};

}  // namespace sherlock
