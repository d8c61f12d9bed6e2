#include "kb/planning/plan.h"

#include <algorithm>
#include <cstdio>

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
      out += "     also " + r.relation + " #" + r.object_id + " (" + r.because + ")";
      if (r.X_WO) {
        const Eigen::Vector3d& p = r.X_WO->translation();
        char box[128];
        std::snprintf(box, sizeof box, ", box at %.2f %.2f %.2f m, %.2f x %.2f x %.2f m", p.x(),
                      p.y(), p.z(), r.extent_m.x(), r.extent_m.y(), r.extent_m.z());
        out += box;
      }
      out += "\n";
    }
  }
  for (const std::string& note : notes) out += "note: " + note + "\n";
  return out;
}

}  // namespace sherlock::kb
