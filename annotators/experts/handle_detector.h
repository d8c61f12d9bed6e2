#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Drawer and cupboard handles as thin protrusions on vertical planes. The pixels whose normal is
/// horizontal (within `vertical_tolerance` of it) get up to `max_planes` RANSAC plane fits (PCL,
/// fixed seed); each vertical plane of at least `min_plane_points` inliers is a front. Pixels in
/// front of a front's image region by `min_protrusion_m` to `max_protrusion_m` (towards the
/// camera) form connected components; a component whose extent in the plane is long
/// (`min_length_m` to `max_length_m`) and thin (at most `max_width_m`, and at least 2.5 times
/// longer than wide) is a handle hypothesis: Cluster, Detection "handle", Classification Handle,
/// and GraspPoints at its centre, approached against the front's normal.
///
/// Task-specific: planned for (type 'Handle') queries. Inputs: views cloud, normals, planes.
/// Outputs: hypotheses with Cluster, Detection (handle), Classification (Handle), GraspPoints.
/// Thread-safety: Process() is reentrant.
class HandleDetectorAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit HandleDetectorAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double vertical_tolerance_;
  int max_planes_;
  int min_plane_points_;
  double plane_distance_m_;
  double min_protrusion_m_;
  double max_protrusion_m_;
  double min_length_m_;
  double max_length_m_;
  double max_width_m_;
  int min_pixels_;
  double up_facing_;
  double min_on_front_;
};

}  // namespace sherlock
