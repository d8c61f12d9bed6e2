#pragma once

#include <string>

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
///
/// Inputs: views cloud, normals, planes; Cluster. Outputs: Geometry, Pose, SemanticSize.
/// Thread-safety: Process() is reentrant.
class GeometryAnnotator final : public Annotator {
 public:
  static constexpr double kSmallBelow_m = 0.12;
  static constexpr double kMediumBelow_m = 0.26;

  static const AnnotatorDescriptor& Descriptor();
  explicit GeometryAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// The size word for a box whose largest extent is `largest_extent_m`.
  static std::string SizeOf(double largest_extent_m);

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
