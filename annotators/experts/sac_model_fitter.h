#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Fits a cylinder and a sphere to each hypothesis's points with PCL's RANSAC using normals
/// (SACSegmentationFromNormals, fixed seed, so deterministic) and keeps the model with more
/// inliers when at least `min_inlier_ratio` of the points lie within `distance_m` of it. The
/// cylinder's axis is turned to point up (away from the support); its height is the extent of
/// the hypothesis's points along the axis, down to the support when the axis stands on one no
/// more than `max_foot_gap_m` below the lowest point (the foot is often hidden).
/// The volume is pi r^2 h (cylinder) or 4/3 pi r^3 (sphere); the knowledge base reads a
/// cylindrical container's volume as its capacity.
///
/// Task-specific: in the registry, planned for volume, capacity and inspect queries about
/// round containers. Inputs: views cloud, normals, planes; Cluster. Outputs: ModelFit (model:
/// cylinder, sphere). Thread-safety: Process() is reentrant.
class SacModelFitterAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit SacModelFitterAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double distance_m_;
  double normal_weight_;
  double min_radius_m_;
  double max_radius_m_;
  double min_inlier_ratio_;
  int max_points_;
  int iterations_;
  double max_foot_gap_m_;
};

}  // namespace sherlock
