#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// SIFT keypoints and descriptors (OpenCV 4.6 features2d, cv::SIFT: difference-of-Gaussians
/// extrema with their scale and orientation, 128 gradient-histogram bins each) inside each
/// hypothesis's image region, for matching across views that differ by rotation and scale, where
/// ORB's binary tests hold less well. The grey image is cropped to the region's rectangle plus a
/// margin for the descriptor's support; only keypoints on the hypothesis's own pixels are kept.
/// Descriptors are stored as bytes (OpenCV's SIFT bins are whole numbers 0..255 already), so the
/// Keypoints annotation has descriptor_bytes 128 and source "SiftKeypoints" beside ORB's.
///
/// Task-specific: in the registry, planned for inspect :sift. Inputs: view rgb; hypotheses
/// (Cluster). Outputs: Keypoints. Thread-safety: Process() is reentrant.
class SiftKeypointsAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit SiftKeypointsAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int max_keypoints_;
  double contrast_threshold_;
  int min_pixels_;
};

}  // namespace sherlock
