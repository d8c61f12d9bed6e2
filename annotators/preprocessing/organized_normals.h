#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/cas/views.h"

namespace sherlock {

/// Surface normals of the organized cloud from the cross product of central differences over
/// image neighbours `window` pixels away, skipping neighbours across a depth discontinuity, then
/// averaged over a (2 smoothing_radius + 1)^2 box (separable, again skipping depth jumps).
/// Cost is linear in the pixel count with no search structure; rows are filtered four pixels at
/// a time (a few ms on VGA).
/// Inputs: view cloud. Outputs: view normals (camera frame, towards the camera).
/// Thread-safety: Process() is reentrant.
class OrganizedNormalsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit OrganizedNormalsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int window_;
  double max_depth_jump_ratio_;
  int smoothing_radius_;
};

}  // namespace sherlock
