#pragma once

#include <memory>
#include <string>

#include "engine/annotator/registry.h"
#include "engine/base/result.h"
#include "engine/cas/cas.h"
#include "engine/pipeline/executor.h"
#include "kb/planning/plan.h"

namespace sherlock {

/// What one run of a planned pipeline on the latest analysed frame left.
struct PlannedRun {
  std::unique_ptr<Cas> cas;  // the run's own Cas of that frame: its hypotheses and annotations
  FrameReport report;        // per step; a failing expert leaves the others' results
  size_t annotators = 0;     // steps of the built pipeline
};

/// Builds the pipeline `plan` describes and runs it once, on the calling thread (a query
/// worker), on a fresh Cas of `latest`'s frame: the continuous loop's Cas is only read. Detect's
/// planned pipelines, counts by volume and inspect's experts all run through here. `name` names
/// the pipeline in errors ("planned", "count", "inspect"). Fails only when the pipeline cannot
/// be built; the steps' own failures are in the report.
Result<PlannedRun> RunPlan(const Registry& registry, Executor& executor, const kb::Plan& plan,
                           const Cas& latest, const std::string& name);

/// Runs only the steps of `plan` that `continuous` lacks (its experts) on a copy of `latest`
/// (the loop's Cas, made by `continuous`, whose views and annotations the copy shares) keeping
/// only hypothesis `hypothesis_id`, renumbered 0: an inspect measures one object, so the experts
/// (ICP, cylinder fits) run once, not once per object of the frame.
Result<PlannedRun> RunExpertsOn(const Registry& registry, Executor& executor, const kb::Plan& plan,
                                const PipelineSpec& continuous, const Cas& latest,
                                int hypothesis_id, const std::string& name);

/// True when the plan runs something the continuous pipeline does not.
bool NeedsExperts(const kb::Plan& plan);

}  // namespace sherlock
