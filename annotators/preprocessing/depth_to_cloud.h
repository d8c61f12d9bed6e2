#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Makes the organized cloud view from depth and intrinsics now, so that its cost is timed here
/// rather than inside whichever annotator touches it first.
/// Inputs: depth. Outputs: view cloud. Thread-safety: Process() is reentrant.
class DepthToCloudAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit DepthToCloudAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;
};

}  // namespace sherlock
