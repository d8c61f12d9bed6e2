#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// The handle of a cup: a protrusion off its cylinder fit. HandleDetector looks for thin
/// protrusions in front of vertical planes (drawer fronts) and finds none on a round cup, so a
/// cup's handle is found on the cup: the hypothesis's points `min_out_m` to `max_out_m` outside
/// the fitted radius, between `min_height_share` of the cylinder's height and its top; at least
/// `min_points` of them, their centroid is the handle: GraspPoints "handle" there, approached
/// horizontally towards the cup's axis, and Detection "cup handle".
///
/// Task-specific: planned when a cup is asked for its grasp points (expert_knowledge.ttl).
/// Inputs: view cloud; ModelFit (cylinder, from SacModelFitter). Outputs: GraspPoints (handle),
/// Detection (cup handle). Thread-safety: Process() is reentrant.
class CupHandleAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit CupHandleAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double min_out_m_;
  double max_out_m_;
  double min_height_share_;
  int min_points_;
};

}  // namespace sherlock
