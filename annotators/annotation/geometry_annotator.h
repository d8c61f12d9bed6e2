#pragma once

#include <string>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// 3D geometry of each hypothesis standing on a support: an oriented bounding box whose z axis is
/// the support's normal and whose x/y axes are those of the smallest-area rectangle around the
/// points projected onto the support; the box reaches from the support to the highest point.
/// Outputs the box (Geometry, camera frame), its pose (Pose: camera frame, and world frame when
/// Frame::X_WC is known) and a size class by the largest box extent (SemanticSize): small below
/// 0.12 m, medium below 0.26 m, big otherwise (the thresholds of the synthetic scenes).
///
/// Inputs: views cloud, planes; Cluster. Outputs: Geometry, Pose, SemanticSize.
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
};

}  // namespace sherlock
