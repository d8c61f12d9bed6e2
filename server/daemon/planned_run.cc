#include "server/daemon/planned_run.h"

#include <algorithm>

#include "engine/annotator/makes_hypotheses.h"
#include "server/daemon/region_search.h"

namespace sherlock {

namespace {

bool Complete(const Cas& cas, const std::vector<const AnnotatorDescriptor*>& already_run) {
  for (const AnnotatorDescriptor* d : already_run) {
    for (const OutputSpec& out : d->outputs) {
      if (out.is_view && !cas.HasView(out.type)) return false;
    }
  }
  return true;
}

Result<PlannedRun> RunWhole(const Registry& registry, Executor& executor, const kb::Plan& plan,
                            const Cas& latest, const std::string& name) {
  auto pipeline = Pipeline::Build(registry, plan.ToPipelineSpec(name));
  if (!pipeline.ok()) return pipeline.status().WithContext(name + " pipeline");
  PlannedRun run;
  run.cas = std::make_unique<Cas>(latest.frame_ptr());
  run.report = executor.Run(*pipeline, *run.cas);
  run.annotators = plan.steps.size();
  for (const kb::PlannedStep& step : plan.steps) run.experts.push_back(step.annotator);
  return run;
}

bool SearchesARegion(const kb::PlannedStep& step) {
  kb::Plan one;
  one.steps = {step};
  return HasRegionToSearch(one);
}

// The continuous pipeline's per-hypothesis annotators that the plan sorts after one of its
// experts' hypothesis generators or after a generator searching a region: they describe what
// the generators add (colour, geometry, shape, class), which the loop never saw.
PipelineSpec DescribersOfNewHypotheses(const Registry& registry, const kb::Plan& plan,
                                       const std::string& name) {
  PipelineSpec describers;
  describers.name = name + " (describing the experts' hypotheses)";
  bool after_generator = false;
  const PipelineSpec sorted = plan.ToPipelineSpec(name);
  for (size_t i = 0; i < plan.steps.size() && i < sorted.steps.size(); ++i) {
    const AnnotatorDescriptor* d = registry.Find(plan.steps[i].annotator);
    if (d == nullptr) continue;
    const kb::PlannedStep& step = plan.steps[i];
    if (!step.from_continuous || (SearchesARegion(step) && MakesHypotheses(*d))) {
      after_generator = after_generator || MakesHypotheses(*d);
    } else if (after_generator && d->per_hypothesis && d->kind == AnnotatorKind::kAnnotator) {
      describers.steps.push_back(sorted.steps[i]);
    }
  }
  return describers;
}

// Runs `describers` on the hypotheses of `cas` from `first` on, and on those alone: the loop's
// own hypotheses keep their annotations and are not described twice.
Status DescribeNewHypotheses(const Registry& registry, Executor& executor,
                             const PipelineSpec& describers,
                             const std::vector<const AnnotatorDescriptor*>& already_run, Cas& cas,
                             size_t first, FrameReport& report) {
  if (describers.steps.empty() || cas.hypotheses().size() <= first) return Status::Ok();
  auto pipeline = Pipeline::Build(registry, describers, already_run);
  if (!pipeline.ok()) return pipeline.status().WithContext(describers.name);
  Cas added(cas);
  std::vector<Hypothesis> fresh;
  for (size_t i = first; i < cas.hypotheses().size(); ++i) {
    const Hypothesis& h = cas.hypotheses()[i];
    fresh.emplace_back(static_cast<int>(fresh.size()), h.pixels(), h.roi());
    fresh.back().annotations() = h.annotations();
  }
  added.hypotheses() = std::move(fresh);
  const FrameReport described = executor.Run(*pipeline, added);
  report.steps.insert(report.steps.end(), described.steps.begin(), described.steps.end());
  report.total_ms += described.total_ms;
  for (size_t k = 0; k < added.hypotheses().size(); ++k) {
    cas.hypotheses()[first + k].annotations() = added.hypotheses()[k].annotations();
  }
  return Status::Ok();
}

// What follows any run of the plan: the plan's regions searched (what is found there appended
// to `run`'s hypotheses after the first `had`), then everything new since the loop's hypotheses
// described by the continuous per-hypothesis annotators.
Status SearchAndDescribe(const Registry& registry, Executor& executor, const kb::Plan& plan,
                         const std::vector<const AnnotatorDescriptor*>& already_run,
                         const std::string& name, size_t had, PlannedRun& run) {
  SHERLOCK_ASSIGN_OR_RETURN(const size_t first, SearchRegions(registry, executor, plan, already_run,
                                                              *run.cas, had, run.report));
  return DescribeNewHypotheses(registry, executor, DescribersOfNewHypotheses(registry, plan, name),
                               already_run, *run.cas, first, run.report);
}

}  // namespace

Result<PlannedRun> RunPlanned(const Registry& registry, Executor& executor, const kb::Plan& plan,
                              const PipelineSpec& continuous, const Cas& latest,
                              const std::string& name,
                              const std::optional<std::vector<int>>& keep) {
  std::vector<const AnnotatorDescriptor*> already_run;
  for (const StepSpec& step : continuous.steps) {
    if (const AnnotatorDescriptor* d = registry.Find(step.annotator)) already_run.push_back(d);
  }
  // A frame the loop cut short (an annotator past its budget, or disabled under load) lacks
  // views the experts read: then the whole plan runs, on a fresh Cas of that frame.
  if ((!keep || keep->empty()) && !Complete(latest, already_run)) {
    SHERLOCK_ASSIGN_OR_RETURN(PlannedRun run, RunWhole(registry, executor, plan, latest, name));
    const size_t whole = run.cas->hypotheses().size();
    SHERLOCK_RETURN_IF_ERROR(
        SearchAndDescribe(registry, executor, plan, already_run, name, whole, run));
    return run;
  }
  PlannedRun run;
  PipelineSpec experts;
  experts.name = name;
  for (const StepSpec& step : plan.ToPipelineSpec(name).steps) {
    const bool from_continuous =
        std::any_of(plan.steps.begin(), plan.steps.end(), [&](const kb::PlannedStep& s) {
          return s.annotator == step.annotator && s.from_continuous;
        });
    if (from_continuous) continue;
    experts.steps.push_back(step);
    run.experts.push_back(step.annotator);
  }
  auto pipeline = Pipeline::Build(registry, experts, already_run);
  if (!pipeline.ok()) return pipeline.status().WithContext(name + " pipeline");
  for (const kb::PlannedStep& step : plan.steps) {
    if (step.from_continuous && SearchesARegion(step)) run.experts.push_back(step.annotator);
  }
  run.cas = std::make_unique<Cas>(latest);
  if (keep) {
    std::vector<Hypothesis> kept;
    for (int id : *keep) {
      const auto& all = latest.hypotheses();
      const auto it =
          std::find_if(all.begin(), all.end(), [&](const Hypothesis& h) { return h.id() == id; });
      if (it == all.end()) {
        return NotFound(name + " pipeline: the latest frame has no hypothesis " +
                        std::to_string(id));
      }
      kept.emplace_back(static_cast<int>(kept.size()), it->pixels(), it->roi());
      kept.back().annotations() = it->annotations();
    }
    run.cas->hypotheses() = std::move(kept);
  }
  const size_t loop_hypotheses = run.cas->hypotheses().size();
  if (!experts.steps.empty()) run.report = executor.Run(*pipeline, *run.cas);
  SHERLOCK_RETURN_IF_ERROR(
      SearchAndDescribe(registry, executor, plan, already_run, name, loop_hypotheses, run));
  run.annotators = plan.steps.size();
  return run;
}

bool NeedsExperts(const kb::Plan& plan) {
  return HasRegionToSearch(plan) ||
         std::any_of(plan.steps.begin(), plan.steps.end(),
                     [](const kb::PlannedStep& s) { return !s.from_continuous; });
}

}  // namespace sherlock
