#include "kb/planning/plan.h"

#include <algorithm>

namespace sherlock::kb {

PipelineSpec Plan::ToPipelineSpec(const std::string& name) const {
  PipelineSpec spec;
  spec.name = name;
  for (const PlannedStep& step : steps) {
    const auto it = std::find_if(continuous_steps.begin(), continuous_steps.end(),
                                 [&](const StepSpec& s) { return s.annotator == step.annotator; });
    spec.steps.push_back(it != continuous_steps.end() ? *it
                                                      : StepSpec{step.annotator, step.params});
  }
  return spec;
}

std::vector<std::string> Plan::AnnotatorNames() const {
  std::vector<std::string> out;
  for (const PlannedStep& step : steps) out.push_back(step.annotator);
  return out;
}

std::string Plan::Format() const {
  std::string out;
  for (size_t i = 0; i < steps.size(); ++i) {
    out += std::to_string(i + 1) + ". " + steps[i].annotator + "  (" + steps[i].reason + ")\n";
    for (const RegionRestriction& r : steps[i].regions) {
      out += "     only " + r.relation + " #" + r.object_id + " (" + r.because + ")\n";
    }
  }
  for (const std::string& note : notes) out += "note: " + note + "\n";
  return out;
}

}  // namespace sherlock::kb
