#pragma once

#include <functional>
#include <memory>

#include "engine/annotator/registry.h"
#include "engine/belief/belief_state.h"
#include "engine/pipeline/executor.h"
#include "kb/matching/matcher.h"
#include "kb/planning/planner.h"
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
  const BeliefState* belief = nullptr;
  const kb::Planner* planner = nullptr;
  const kb::Matcher* matcher = nullptr;
  const Registry* registry = nullptr;
  const PipelineSpec* continuous = nullptr;
  Executor* executor = nullptr;  // runs planned pipelines, never the loop's executor
};

/// Answers queries from what the daemon perceives.
/// - Every query is parsed first: syntax errors come back with line and column.
/// - detect: planned against the continuous pipeline. When the continuous pipeline perceives
///   everything asked for, the belief state's snapshot answers at once. Otherwise the planned
///   pipeline runs on the latest frame, here on the query pool (never on the loop's thread),
///   and its hypotheses are matched; those that coincide with a belief-state object (within
///   5 cm) answer with its id.
/// - inspect: the object's attributes from the belief state.
/// Answers are ranked by confidence; an empty answer says why nothing matched.
/// Thread-safety: Handle() runs concurrently on the query pool; it only reads snapshots.
class PerceptionHandler final : public QueryHandler {
 public:
  explicit PerceptionHandler(PerceptionContext context) : context_(std::move(context)) {}
  void Handle(const IncomingQuery& query, AnswerSink& sink) override;

 private:
  void Detect(const query::Query& query, const query::Description& description, AnswerSink& sink);
  void Inspect(const query::InspectQuery& inspect, AnswerSink& sink);
  PerceptionContext context_;
};

}  // namespace sherlock
