#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/annotator/registry.h"
#include "engine/base/result.h"
#include "engine/cas/cas.h"
#include "engine/pipeline/executor.h"
#include "engine/pipeline/pipeline_spec.h"
#include "kb/planning/plan.h"

namespace sherlock {

/// What one run of a planned pipeline's experts on the latest analysed frame left.
struct PlannedRun {
  std::unique_ptr<Cas> cas;  // the run's own copy of the latest Cas, with the experts' results
  FrameReport report;        // per expert; a failing one leaves the others' results
  size_t annotators = 0;     // the plan's steps, the continuous ones included
  std::vector<std::string> experts;  // the steps that ran here: those the continuous one lacks
};

/// Runs the steps of `plan` that `continuous` lacks (its experts), on the calling thread (a
/// query worker), on a copy of `latest` (the loop's Cas, made by `continuous`; the copy shares
/// its views and annotations, and the loop's Cas is only read). Detect's planned pipelines,
/// counts by volume and inspect's experts all run through here.
/// `keep`: the hypotheses of `latest` the experts see, renumbered from 0 in this order; nullopt:
/// all of them. A count by volume keeps none (its expert's hypotheses are the products counted),
/// an inspect one (the object measured, so that ICP or a cylinder fit runs once, not once per
/// object of the frame). `name` names the pipeline in errors ("planned", "count", "inspect").
/// Hypotheses the experts add (FlatObjects' knife, TransparentObjects' glass) are then described
/// by the continuous pipeline's per-hypothesis annotators the plan puts after their generator
/// (colour, geometry, shape, class), on those hypotheses alone. A generator with regions (the
/// rack the tubes are found in) then searches each region as well (SearchRegions), and what it
/// finds is described the same way.
/// When `latest` lacks a view the continuous pipeline makes (the loop cut the frame short) and
/// no hypothesis is kept, the whole plan runs instead, on a fresh Cas of that frame.
/// Fails when the experts cannot be built or a kept hypothesis is not in `latest`; the experts'
/// own failures are in the report.
Result<PlannedRun> RunPlanned(const Registry& registry, Executor& executor, const kb::Plan& plan,
                              const PipelineSpec& continuous, const Cas& latest,
                              const std::string& name,
                              const std::optional<std::vector<int>>& keep = std::nullopt);

/// True when the plan runs something the continuous pipeline does not: an expert, or a
/// generator searching the region of a believed object (region_search.h).
bool NeedsExperts(const kb::Plan& plan);

}  // namespace sherlock
