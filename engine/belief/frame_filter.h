#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/belief/belief_options.h"

namespace sherlock {

class Cas;

/// Why a frame was used or skipped.
enum class FrameVerdict { kUse, kBlurred, kCameraMoving, kStaticScene };

/// The name of a verdict: "use", "blurred", "camera-moving", "static-scene".
const char* FrameVerdictName(FrameVerdict verdict);

/// The knowledge-based frame filters: is this frame worth feeding to the belief state?
/// They read the frame facts of the Cas's scene() annotations (BlurScore, CameraMotion) that the
/// continuous pipeline computes. When a fact is missing the filter computes it from the frame
/// itself (the variance of the Laplacian of the grey image; the motion from consecutive X_WC),
/// so a pipeline without those annotators still gets filtered.
/// Thread-safety: not thread-safe; it keeps the previous frame's pose and depth.
class FrameFilter {
 public:
  explicit FrameFilter(FilterOptions options) : options_(options) {}

  /// Judges `cas` and remembers it as the previous frame (used frames only, for the static
  /// check).
  FrameVerdict Judge(const Cas& cas);

  /// The facts of the last judged frame, for reports.
  double last_blur_score() const { return last_blur_score_; }
  double last_rotation_rad_per_s() const { return last_rotation_rate_; }
  double last_translation_m_per_s() const { return last_translation_rate_; }

  const FilterOptions& options() const { return options_; }

 private:
  FilterOptions options_;
  std::optional<Eigen::Isometry3d> previous_X_WC_;
  int64_t previous_stamp_ns_ = 0;
  bool has_previous_ = false;
  std::vector<float> used_depth_sample_;  // subsampled depth of the last used frame
  double last_blur_score_ = 0.0;
  double last_rotation_rate_ = 0.0;
  double last_translation_rate_ = 0.0;
};

/// Variance of the 4-neighbour Laplacian of the frame's grey image (8-bit grey levels squared),
/// over every `step`-th row and column. 0 for an empty image.
double LaplacianVariance(const Cas& cas, int step = 2);

}  // namespace sherlock
