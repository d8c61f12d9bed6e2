#pragma once

#include <memory>

#include "client/dds/topics.h"
#include "engine/annotator/registry.h"
#include "engine/base/result.h"
#include "engine/pipeline/pipeline_spec.h"

namespace sherlock {

/// Publishes the daemon's annotator registry (every descriptor, and whether the continuous
/// pipeline runs it or the planner adds it on demand) once, on the transient-local annotators
/// topic: the registry changes only at start-up, and a late `sherlock annotators` still reads it.
/// The sample stays available while this object lives.
/// Thread-safety: Create() and the destructor from one thread.
class AnnotatorPublisher {
 public:
  static Result<std::unique_ptr<AnnotatorPublisher>> Create(int participant,
                                                            const Registry& registry,
                                                            const PipelineSpec& continuous);

 private:
  AnnotatorPublisher() = default;
  dds::Entity topic_;
  dds::Endpoint writer_;
};

}  // namespace sherlock
