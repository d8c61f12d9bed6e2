#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// ORB keypoints and descriptors (OpenCV features2d: oriented FAST corners, rotated BRIEF, 32
/// bytes each) inside each hypothesis's image region: the grey image is cropped to the region's
/// rectangle plus a margin the descriptor's patch needs, and only corners on the hypothesis's own
/// pixels are kept. For matching textured objects across views.
///
/// Task-specific: in the registry, planned for inspect :keypoints. Inputs: view rgb; hypotheses
/// (Cluster). Outputs: Keypoints. Thread-safety: Process() is reentrant.
class OrbKeypointsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit OrbKeypointsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int max_keypoints_;
  int fast_threshold_;
  int min_pixels_;
};

}  // namespace sherlock
