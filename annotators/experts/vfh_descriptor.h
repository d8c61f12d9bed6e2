#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// The Viewpoint Feature Histogram (PCL's VFHEstimation, Rusu et al. 2010) of each hypothesis's
/// points with their normals, seen from the camera: a global 3D descriptor of its shape and pose
/// relative to the view, 308 bins normalised to sum to 1. Hypotheses with fewer than
/// `min_points` valid points get none.
///
/// Task-specific: in the registry, planned for classification (the Classifier's input) and for
/// inspect :vfh. Inputs: views cloud, normals; Cluster. Outputs: VfhDescriptor.
/// Thread-safety: Process() is reentrant.
class VfhDescriptorAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit VfhDescriptorAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int max_points_;
  int min_points_;
};

}  // namespace sherlock
