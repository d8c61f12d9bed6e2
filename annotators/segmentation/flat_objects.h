#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Image-space segmentation of flat things lying on a support (a knife, cutlery, a sheet of
/// paper), which 3D clustering cannot see above the plane. Within each support's pixels (its
/// inliers, and the points inside its hull at most `max_height_m` above it),
/// pixels whose chromaticity differs from the support's median colour by more than
/// `chroma_distance` (or that are much darker, below `dark_ratio` of its brightness) are
/// foreground; after a 3x3 opening, each connected component between `min_pixels` and
/// `max_pixels` that does not touch an existing hypothesis (grown by `clearance_px`) becomes a
/// hypothesis with a Cluster annotation. Pixels inside a hypothesis whose chromaticity differs
/// from its median one by more than `chroma_distance` stay candidates: 3D clustering joins the
/// top of a knife to the plate beside it. Colour only; shadows keep their chromaticity and stay
/// out.
///
/// Task-specific: in the registry, not in the default continuous pipeline (the planner adds it for
/// queries about flat things or cutlery). Inputs: views rgb, cloud, planes. Outputs: hypotheses
/// with Cluster. Thread-safety: Process() is reentrant.
class FlatObjectsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit FlatObjectsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  double chroma_distance_;
  double dark_ratio_;
  int min_pixels_;
  int max_pixels_;
  int clearance_px_;
  double max_height_m_;
};

}  // namespace sherlock
