#include "server/daemon/planned_run.h"

#include <algorithm>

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
  if ((!keep || keep->empty()) && !Complete(latest, already_run))
    return RunWhole(registry, executor, plan, latest, name);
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
  run.report = executor.Run(*pipeline, *run.cas);
  run.annotators = plan.steps.size();
  return run;
}

bool NeedsExperts(const kb::Plan& plan) {
  return std::any_of(plan.steps.begin(), plan.steps.end(),
                     [](const kb::PlannedStep& s) { return !s.from_continuous; });
}

}  // namespace sherlock
