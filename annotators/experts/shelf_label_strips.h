#pragma once

#include "annotators/experts/shelf_front.h"
#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Barcode strips: the price labels on a shelf floor's front edge. Below each floor edge
/// (ShelfFloors' line fit, recomputed here), the band's pixels from `label_top_m` to
/// `label_bottom_m` under the edge are binned across the front in 1 cm columns; a column is a
/// label column when its grey values are bright (90th percentile at least `min_bright`) and
/// barred (90th minus 10th percentile at least `min_contrast`: black bars on white). Runs of
/// label columns `min_width_m` to `max_width_m` wide are labels.
///
/// Task-specific generator: planned for (type 'Barcode') queries and shelf scans. Inputs: views
/// rgb, cloud, normals. Outputs: hypotheses with Cluster, Pose, Detection "price label",
/// Classification Barcode.
/// Thread-safety: Process() is reentrant.
class ShelfLabelStripsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ShelfLabelStripsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  experts::ShelfFrontOptions front_;
  experts::FloorEdgeOptions edges_;
  double label_top_m_;
  double label_bottom_m_;
  int min_bright_;
  int min_contrast_;
  double min_width_m_;
  double max_width_m_;
};

}  // namespace sherlock
