#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/annotator/registry.h"
#include "engine/pipeline/pipeline_spec.h"

namespace sherlock {

/// One built annotator of a pipeline, with the earlier steps it must wait for.
struct PipelineStep {
  const AnnotatorDescriptor* descriptor = nullptr;
  ParameterMap params;
  std::unique_ptr<Annotator> annotator;
  std::vector<int> depends_on;  // indices of earlier steps, ascending
};

/// An aggregate analysis engine: annotators in order, checked when built.
/// Thread-safety: immutable once built; Run it from one thread per Cas (see Executor).
class Pipeline {
 public:
  /// Builds and validates: every annotator and parameter must exist, and every input must be made
  /// by an earlier step or by the frame. The error names both ends and the type.
  /// `already_run`: annotators that have run on the Cas this pipeline continues (a planned
  /// query's experts on a copy of the continuous loop's Cas); their outputs count as made.
  static Result<Pipeline> Build(const Registry& registry, const PipelineSpec& spec,
                                const std::vector<const AnnotatorDescriptor*>& already_run = {});

  const std::string& name() const { return name_; }
  const std::vector<PipelineStep>& steps() const { return steps_; }
  /// Annotation types and views the pipeline produces.
  std::vector<std::string> Produced() const;

 private:
  std::string name_;
  std::vector<PipelineStep> steps_;
};

/// Why `descriptor` cannot run after `earlier` (ordered list of descriptors); empty if it can.
/// Shared by Pipeline::Build and the planner.
std::string MissingInput(const Registry& registry,
                         const std::vector<const AnnotatorDescriptor*>& earlier,
                         const AnnotatorDescriptor& descriptor,
                         const std::vector<const AnnotatorDescriptor*>& later);

/// For each descriptor, the earlier ones it must wait for: read-after-write, write-after-read and
/// write-after-write on views, annotation types, and the hypothesis list.
std::vector<std::vector<int>> StepDependencies(
    const std::vector<const AnnotatorDescriptor*>& steps);

}  // namespace sherlock
