#include "server/daemon/planned_run.h"

#include <algorithm>

namespace sherlock {

Result<PlannedRun> RunPlanned(const Registry& registry, Executor& executor, const kb::Plan& plan,
                              const PipelineSpec& continuous, const Cas& latest,
                              const std::string& name,
                              const std::optional<std::vector<int>>& keep) {
  std::vector<const AnnotatorDescriptor*> already_run;
  for (const StepSpec& step : continuous.steps) {
    if (const AnnotatorDescriptor* d = registry.Find(step.annotator)) already_run.push_back(d);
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
