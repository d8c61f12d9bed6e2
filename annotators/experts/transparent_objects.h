#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Transparent objects on a support, after Lysenkov et al. (RSS 2012): a Kinect sees no depth
/// through glass, so a glass standing on a table is a region of invalid depth inside the table's
/// image region, surrounded by valid table depth. Within each support's bounding rectangle, the
/// invalid-depth pixels not near an existing hypothesis (`clearance_px`) form connected
/// components; one of `min_pixels` to `max_pixels` whose surrounding ring lies at least
/// `min_support_share` on the support, and whose colour differs from the ring's (mean absolute
/// brightness difference or edge strength above `min_contrast`) and whose bounding box is not a
/// sliver (sides at least `min_aspect` of each other), is a hypothesis: Cluster (its
/// foot where the ray through its lowest pixels meets the support), Detection "transparent",
/// Classification Glass.
///
/// Task-specific generator: planned for (type 'Glass') queries. Inputs: views rgb, cloud, planes.
/// Outputs: hypotheses with Cluster, Detection (transparent), Classification (Glass).
/// Thread-safety: Process() is reentrant.
class TransparentObjectsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit TransparentObjectsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int min_pixels_;
  int max_pixels_;
  int clearance_px_;
  double min_support_share_;
  double min_contrast_;
  double min_aspect_;
};

}  // namespace sherlock
