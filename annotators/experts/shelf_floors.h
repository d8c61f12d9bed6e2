#pragma once

#include "annotators/experts/shelf_front.h"
#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Shelf floors by line fitting on the shelf front. The front is the nearest depth (along the
/// horizontal viewing direction) holding at least `min_front_points` camera-facing vertical
/// pixels; the pixels within `plane_tolerance_m` of it are binned by height, and each run of
/// height rows that covers `min_coverage` of the front's width, no taller than `max_band_m`, is a
/// floor's front (its face and the price tags on it). The band's top pixels, one per 1 cm across,
/// get a robust line fit (cv::fitLine, Huber): the floor's front edge.
///
/// Task-specific generator: planned for (type 'ShelfFloor') queries and shelf scans. Inputs:
/// views cloud, normals. Outputs: one hypothesis per floor with Cluster, Pose (origin at the
/// middle of the front edge, x along the front, y into the shelf, z up), Detection
/// "shelf floor", Classification ShelfFloor.
/// Thread-safety: Process() is reentrant.
class ShelfFloorsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ShelfFloorsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  experts::ShelfFrontOptions front_;
  experts::FloorEdgeOptions edges_;
};

/// The shelf-front options from parameters every shelf expert has (min_front_points,
/// plane_tolerance_m, min_coverage, max_band_m), and their specs for a descriptor.
experts::ShelfFrontOptions ShelfFrontOptionsOf(const ParameterMap& params);
experts::FloorEdgeOptions FloorEdgeOptionsOf(const ParameterMap& params);
std::vector<ParameterSpec> ShelfFrontParameters();

}  // namespace sherlock
