#pragma once

#include "annotators/experts/shelf_front.h"
#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Product separators: thin vertical structures standing on a shelf floor's front edge between
/// the facings. Above each floor edge (ShelfFloors' line fit, recomputed here), the front-plane
/// pixels from `min_above_m` to `max_above_m` over the edge are binned across the front in 5 mm
/// columns; runs of columns with at least `min_pixels` pixels, at most `max_width_m` wide, with
/// no front-plane pixels higher up (`clear_above_m` over the edge: that is a side panel) are
/// separators.
///
/// Task-specific generator: planned for (type 'Separator') queries and shelf scans. Inputs: views
/// cloud, normals. Outputs: hypotheses with Cluster, Pose, Detection "separator",
/// Classification Separator.
/// Thread-safety: Process() is reentrant.
class ShelfSeparatorsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ShelfSeparatorsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  experts::ShelfFrontOptions front_;
  experts::FloorEdgeOptions edges_;
  double min_above_m_;
  double max_above_m_;
  double clear_above_m_;
  double max_width_m_;
  int min_pixels_;
};

}  // namespace sherlock
