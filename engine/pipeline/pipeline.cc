#include "engine/pipeline/pipeline.h"

#include <algorithm>
#include <set>

#include "engine/cas/type_system.h"

namespace sherlock {
namespace {

constexpr char kHypothesesResource[] = "<hypotheses>";

bool ProvidedByFrame(const std::string& view) {
  const auto id = TypeSystem::Global().ViewId(view);
  return id && TypeSystem::Global().view(*id).provided_by_frame;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

// What a step reads and writes, as resource names; the hypothesis list is one resource.
void Resources(const AnnotatorDescriptor& d, std::set<std::string>& reads,
               std::set<std::string>& writes) {
  for (const auto& v : d.input_views) reads.insert("view:" + v);
  for (const auto& a : d.input_annotations) reads.insert("annotation:" + a);
  for (const auto& o : d.outputs) writes.insert((o.is_view ? "view:" : "annotation:") + o.type);
  if (d.per_hypothesis) reads.insert(kHypothesesResource);
  if (d.kind != AnnotatorKind::kAnnotator) writes.insert(kHypothesesResource);
}

bool Intersects(const std::set<std::string>& a, const std::set<std::string>& b) {
  return std::any_of(a.begin(), a.end(), [&b](const std::string& x) { return b.count(x) != 0; });
}

}  // namespace

std::string MissingInput(const Registry& registry,
                         const std::vector<const AnnotatorDescriptor*>& earlier,
                         const AnnotatorDescriptor& descriptor,
                         const std::vector<const AnnotatorDescriptor*>& later) {
  auto check = [&](const std::string& type, bool is_view) -> std::string {
    if (is_view && ProvidedByFrame(type)) return "";
    for (const auto* e : earlier) {
      const OutputSpec* o = e->Output(type);
      if (o != nullptr && o->is_view == is_view) return "";
    }
    const std::string what = (is_view ? "view '" : "annotation '") + type + "'";
    std::vector<std::string> after, elsewhere;
    for (const auto* l : later) {
      if (l->Produces(type)) after.push_back(l->name);
    }
    for (const auto* d : registry.Descriptors()) {
      if (d->Produces(type)) elsewhere.push_back(d->name);
    }
    std::string m = "annotator '" + descriptor.name + "' needs " + what +
                    " but no annotator before it produces it";
    if (!after.empty()) {
      m += ": " + JoinNames(after) + " produces it but comes after '" + descriptor.name + "'";
    } else if (!elsewhere.empty()) {
      m += ": add " + JoinNames(elsewhere) + " before '" + descriptor.name + "'";
    } else {
      m += ", and no registered annotator produces it";
    }
    return m;
  };
  for (const auto& v : descriptor.input_views) {
    if (std::string m = check(v, true); !m.empty()) return m;
  }
  for (const auto& a : descriptor.input_annotations) {
    if (std::string m = check(a, false); !m.empty()) return m;
  }
  return "";
}

std::vector<std::vector<int>> StepDependencies(
    const std::vector<const AnnotatorDescriptor*>& steps) {
  std::vector<std::set<std::string>> reads(steps.size()), writes(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) Resources(*steps[i], reads[i], writes[i]);
  std::vector<std::vector<int>> deps(steps.size());
  for (size_t j = 0; j < steps.size(); ++j) {
    for (size_t i = 0; i < j; ++i) {
      if (Intersects(writes[i], reads[j]) || Intersects(reads[i], writes[j]) ||
          Intersects(writes[i], writes[j])) {
        deps[j].push_back(static_cast<int>(i));
      }
    }
  }
  return deps;
}

Result<Pipeline> Pipeline::Build(const Registry& registry, const PipelineSpec& spec,
                                 const std::vector<const AnnotatorDescriptor*>& already_run) {
  Pipeline p;
  p.name_ = spec.name;
  std::vector<const AnnotatorDescriptor*> descriptors;
  for (const StepSpec& s : spec.steps) {
    const AnnotatorDescriptor* d = registry.Find(s.annotator);
    if (d == nullptr) {
      return NotFound("pipeline '" + spec.name + "': unknown annotator '" + s.annotator + "'");
    }
    descriptors.push_back(d);
  }
  for (size_t j = 0; j < descriptors.size(); ++j) {
    std::vector<const AnnotatorDescriptor*> earlier = already_run;
    earlier.insert(earlier.end(), descriptors.begin(), descriptors.begin() + j);
    const std::vector<const AnnotatorDescriptor*> later(descriptors.begin() + j + 1,
                                                        descriptors.end());
    if (std::string m = MissingInput(registry, earlier, *descriptors[j], later); !m.empty()) {
      return FailedPrecondition("pipeline '" + spec.name + "': " + m);
    }
  }
  const auto deps = StepDependencies(descriptors);
  for (size_t j = 0; j < spec.steps.size(); ++j) {
    PipelineStep step;
    step.descriptor = descriptors[j];
    auto params = registry.ResolveParameters(spec.steps[j].annotator, spec.steps[j].params);
    if (!params.ok()) return params.status().WithContext("pipeline '" + spec.name + "'");
    step.params = std::move(params).value();
    auto built = registry.Build(spec.steps[j].annotator, spec.steps[j].params);
    if (!built.ok()) return built.status().WithContext("pipeline '" + spec.name + "'");
    step.annotator = std::move(built).value();
    step.depends_on = deps[j];
    p.steps_.push_back(std::move(step));
  }
  return p;
}

std::vector<std::string> Pipeline::Produced() const {
  std::vector<std::string> out;
  for (const auto& s : steps_) {
    for (const auto& o : s.descriptor->outputs) {
      if (std::find(out.begin(), out.end(), o.type) == out.end()) out.push_back(o.type);
    }
  }
  return out;
}

}  // namespace sherlock
