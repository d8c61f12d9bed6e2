#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Grasp points of a box from its oriented bounding box (Geometry): the centres of the two
/// opposite vertical faces across the box's narrower horizontal extent (a two-finger grasp closes
/// from one towards the other), at half the box's height, approached along the face normals.
/// A box wider than `max_grasp_width_m` both ways gets none.
///
/// Task-specific: planned for inspect :grasp-points of boxes. Inputs: Geometry. Outputs:
/// GraspPoints (faces). Thread-safety: Process() is reentrant.
class BoxGraspPointsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit BoxGraspPointsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double max_grasp_width_m_;
};

}  // namespace sherlock
