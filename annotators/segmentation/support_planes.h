#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Finds the horizontal supporting surfaces of the frame (tables, counters, shelf floors), several
/// per frame, and writes them to the "planes" view (SupportPlanes, camera frame).
///
/// Up is world +z seen from the camera when Frame::X_WC is known; otherwise it is the mode of the
/// surface normals that points most against the image's y axis (a camera looking at a table holds
/// it roughly upright), which rejects walls and drawer fronts that may be larger than the table.
/// Candidate planes are peaks of the height histogram of up-facing points, refined by a
/// least-squares fit; each connected image region of a plane's inliers of at least `min_area_m2`
/// becomes one support. Vertical surfaces never become supports, whatever their size.
/// A floor above the camera (a shelf's top floor) shows only its underside and front edge: peaks
/// of the samples facing down, above the camera, are supports too, raised from the underside to
/// the board's top (the top of its front face, seen rising from the underside's front edge). Their
/// inliers face down; OrganizedClusters tells them by that.
///
/// Inputs: views cloud, normals. Outputs: view planes. Thread-safety: Process() is reentrant.
class SupportPlanesAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit SupportPlanesAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int sample_step_;
  double max_tilt_deg_;
  double inlier_distance_m_;
  double min_area_m2_;
  int max_planes_;
};

}  // namespace sherlock
