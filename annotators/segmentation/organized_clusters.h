#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// The paper's PointCloudClusterExtractor for the organized frame: object hypotheses standing on
/// the supports of the "planes" view.
///
/// A pixel is a candidate when it lies between `min_height_m` and `max_height_m` above a support
/// and projects inside the support's convex hull. Candidates are joined to their 4-neighbours by
/// connected components unless the depth jumps between them (`depth_jump_m` at 1 m, growing with
/// the square of the depth) or a concave crease separates them (the normals of pixels
/// `crease_offset_px` either side turn towards each other by more than `concavity`): that cuts
/// stacked boxes and touching objects apart while the convex edges of one box keep it whole. Parts
/// of one object split by a nearer occluder are joined when, row by row, everything between them is
/// in front of both and their colours and heights agree (ClusterMerger in the .cc). A part whose
/// lowest points lie above a board seen from below (a shelf floor above the camera: its inliers
/// face down) and over it stands on that board, not on the support beneath it. A part that is one
/// vertical plane standing where what is seen of its support ends, with no level top, is the
/// support's backdrop (a shelf's back panel seen between the products), not an object.
///
/// Inputs: views cloud, normals, planes, rgb. Outputs: hypotheses with a Cluster annotation.
/// Thread-safety: Process() is reentrant.
class OrganizedClustersAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit OrganizedClustersAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double min_height_m_;
  double max_height_m_;
  double depth_jump_m_;
  double concavity_;
  int crease_offset_px_;
  int min_points_;
  double min_object_height_m_;
  bool merge_creases_;
  int fragment_points_;
  double max_footprint_radius_m_;
  bool merge_occluded_;
  double foreign_share_;
};

}  // namespace sherlock
