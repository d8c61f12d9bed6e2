#include "server/daemon/planned_run.h"

#include <algorithm>

namespace sherlock {

Result<PlannedRun> RunPlan(const Registry& registry, Executor& executor, const kb::Plan& plan,
                           const Cas& latest, const std::string& name) {
  auto pipeline = Pipeline::Build(registry, plan.ToPipelineSpec(name));
  if (!pipeline.ok()) return pipeline.status().WithContext(name + " pipeline");
  PlannedRun run;
  run.cas = std::make_unique<Cas>(latest.frame_ptr());
  run.report = executor.Run(*pipeline, *run.cas);
  run.annotators = pipeline->steps().size();
  return run;
}

Result<PlannedRun> RunExpertsOn(const Registry& registry, Executor& executor, const kb::Plan& plan,
                                const PipelineSpec& continuous, const Cas& latest,
                                int hypothesis_id, const std::string& name) {
  std::vector<const AnnotatorDescriptor*> already_run;
  for (const StepSpec& step : continuous.steps) {
    if (const AnnotatorDescriptor* d = registry.Find(step.annotator)) already_run.push_back(d);
  }
  PipelineSpec experts;
  experts.name = name;
  for (const StepSpec& step : plan.ToPipelineSpec(name).steps) {
    const bool from_continuous =
        std::any_of(plan.steps.begin(), plan.steps.end(), [&](const kb::PlannedStep& s) {
          return s.annotator == step.annotator && s.from_continuous;
        });
    if (!from_continuous) experts.steps.push_back(step);
  }
  auto pipeline = Pipeline::Build(registry, experts, already_run);
  if (!pipeline.ok()) return pipeline.status().WithContext(name + " pipeline");
  const auto& hypotheses = latest.hypotheses();
  const auto it = std::find_if(hypotheses.begin(), hypotheses.end(),
                               [&](const Hypothesis& h) { return h.id() == hypothesis_id; });
  if (it == hypotheses.end()) {
    return NotFound(name + " pipeline: the latest frame has no hypothesis " +
                    std::to_string(hypothesis_id));
  }
  PlannedRun run;
  run.cas = std::make_unique<Cas>(latest);
  Hypothesis only(0, it->pixels(), it->roi());
  only.annotations() = it->annotations();
  run.cas->hypotheses().clear();
  run.cas->hypotheses().push_back(std::move(only));
  run.report = executor.Run(*pipeline, *run.cas);
  run.annotators = pipeline->steps().size();
  return run;
}

bool NeedsExperts(const kb::Plan& plan) {
  return std::any_of(plan.steps.begin(), plan.steps.end(),
                     [](const kb::PlannedStep& s) { return !s.from_continuous; });
}

}  // namespace sherlock
