#pragma once

#include "engine/annotator/registry.h"
#include "engine/base/result.h"
#include "engine/pipeline/pipeline_spec.h"
#include "engine/query/ast.h"
#include "kb/knowledge_base.h"
#include "kb/matching/candidate_object.h"
#include "kb/planning/plan.h"
#include "kb/robot/robot_description.h"

namespace sherlock::kb {

/// Plans the pipeline a query needs, after the paper's Algorithm 1: start from the continuous
/// pipeline; for every attribute asked for that it does not perceive, add the annotator whose
/// outputs and value domain serve it; add missing prerequisites until every input is produced;
/// sort by dependencies. Class and type constraints ((class 'KnusperHonig'), (type 'Food'), or a
/// description's type such as `cup`) expand through the ontology to the visual properties of
/// the matching classes. When the ontology says the objects asked for are usually found in or on
/// objects of another class and such an object is believed to exist, the hypothesis generators
/// search its region (its box) besides the whole frame.
///
/// Choices are deterministic: an annotator already planned is preferred, then one the robot can
/// run, then the cheaper one, then the name. Refusals (kFailedPrecondition) name what is missing:
/// the annotator and the capability the robot lacks, the attribute and value no annotator
/// produces, or the cycle among prerequisites.
/// Thread-safety: const; Plan() may run concurrently.
class Planner {
 public:
  /// REQUIRES: `registry` and `kb` outlive the planner.
  Planner(const Registry& registry, const KnowledgeBase& kb, RobotDescription robot);

  /// Plans for a detect (its description), a track/scan/count (its target) or an inspect (its
  /// keywords). `beliefs` may be null (no context).
  Result<Plan> PlanQuery(const query::Query& query, const PipelineSpec& continuous,
                         const BelievedObjects* beliefs = nullptr) const;
  Result<Plan> PlanDescription(const query::Description& description,
                               const PipelineSpec& continuous,
                               const BelievedObjects* beliefs = nullptr) const;

  /// What PlanQuery(query, continuous, beliefs) can read of the believed objects `believed`, as
  /// text: for the same query, continuous pipeline, knowledge base and robot, equal keys make
  /// equal plans, so a cache of plans keys on it (server/daemon/plan_cache.h). An inspect reads
  /// the inspected object's class and shape words; every other query the id, class and box (to
  /// the centimetre) of each classified object (the context of AddContext), in their order.
  static std::string BeliefKey(const query::Query& query,
                               const std::vector<CandidateObject>& believed);

  const RobotDescription& robot() const { return robot_; }
  const KnowledgeBase& kb() const { return kb_; }

 private:
  friend class PlanBuilder;
  const Registry& registry_;
  const KnowledgeBase& kb_;
  RobotDescription robot_;
};

}  // namespace sherlock::kb
