#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/cas/annotations.h"
#include "engine/cas/hypothesis.h"
#include "engine/cas/views.h"

namespace sherlock {

/// 3D geometry of each hypothesis standing on a support: an oriented bounding box whose z axis is
/// the world's up when the camera pose is known (else the support's normal) and whose x/y axes are
/// those of the smallest-area rectangle around the points projected onto the support; the box
/// reaches from the support's level under the hypothesis (SupportLevel) to the highest point.
/// Outputs the box (Geometry, camera frame), its pose (Pose: camera frame, and world frame when
/// Frame::X_WC is known) and a size class by the largest box extent (SemanticSize): small below
/// 0.12 m, medium below 0.26 m, big otherwise (the thresholds of the synthetic scenes).
/// When something nearer than the hypothesis, or the frame's edge, hides its top (a product in a
/// shelf's back row under the floor above, a box above the camera's view; TopOccluded), the
/// height is a lower bound: a size below big gets confidence kTopOccludedConfidence, and its
/// scores share the rest with the next bigger word.
///
/// Inputs: views cloud, normals, planes; Cluster. Outputs: Geometry, Pose, SemanticSize.
/// Thread-safety: Process() is reentrant.
class GeometryAnnotator final : public Annotator {
 public:
  static constexpr double kSmallBelow_m = 0.12;
  static constexpr double kMediumBelow_m = 0.26;
  static constexpr double kTopOccludedConfidence = 0.5;

  static const AnnotatorDescriptor& Descriptor();
  explicit GeometryAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// The size word for a box whose largest extent is `largest_extent_m`.
  static std::string SizeOf(double largest_extent_m);

  /// Whether the top of the hypothesis with `pixels` (its pixel indices) is hidden. From each of
  /// its points within 1 cm of `top_level` (along `up_C`, camera frame), a walk up the image (as
  /// far as 6 cm higher would project) passes over pixels without depth and over surfaces that
  /// continue the last one (within 3 cm in depth: the rest of it, a neck the segmenter left apart)
  /// and ends at the frame's edge or a surface 3 cm or more nearer (hidden there), at one 3 cm or
  /// more farther (open there), or undecided. Hidden when more walks end hidden than open.
  static bool TopOccluded(const std::vector<int32_t>& pixels, const OrganizedCloud& cloud,
                          const Intrinsics& intrinsics, const Eigen::Vector3f& up_C,
                          float top_level);

  /// The level (position along `up_C`, metres, camera frame) of `plane` where a hypothesis with
  /// image rectangle `roi` stands: the median over the plane's inliers in and around `roi` (half
  /// its larger side, at least 10 px, on every side; at most about 48 x 48 of them) whose normals
  /// face up, so that a plane fitted a little off level does not move the base of what stands far
  /// from its centroid. With fewer than 20 of them, the fitted plane's level on the line along
  /// `up_C` through `near_C`.
  /// REQUIRES: `up_C` is a unit vector within 90 degrees of `plane.normal_C`; `cloud` and
  /// `normals` are the frame's.
  static float SupportLevel(const SupportPlane& plane, const OrganizedCloud& cloud,
                            const NormalMap& normals, const Roi& roi, const Eigen::Vector3f& up_C,
                            const Eigen::Vector3f& near_C);
};

}  // namespace sherlock
