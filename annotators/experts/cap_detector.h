#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Lids and caps: the top part of a bottle or jar, told apart from the body below it by colour or
/// by a step in radius. Along the cylinder fit's axis, the hypothesis's points are cut into
/// `slice_m` slices from the top down over the upper `search_share` of its height; the body is
/// the median colour and radius of the lower half. The top slices whose median colour is more
/// than `min_color_step` (RGB distance) from the body's, or, failing colour, whose median radius
/// differs from the slice below them by more than `min_radius_step` of the body radius (bodies of
/// `min_step_radius_m` and more), are the part. It becomes a hypothesis of its own: Pose
/// (its centre, z along the axis), Detection "cap" or "lid", Classification Cap (narrower than
/// `lid_share` of the body) or Lid.
///
/// Task-specific: planned for lids and caps of containers (expert_knowledge.ttl) and for
/// (type 'Cap') / (type 'Lid'). Inputs: views rgb, cloud; ModelFit (cylinder). Outputs: part
/// hypotheses. Thread-safety: Process() is reentrant.
class CapDetectorAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit CapDetectorAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double slice_m_;
  double search_share_;
  double min_color_step_;
  double min_radius_step_;
  double lid_share_;
  double min_step_radius_m_;
  int min_points_;
};

}  // namespace sherlock
