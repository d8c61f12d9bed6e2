#include "engine/belief/frame_filter.h"

#include <algorithm>
#include <cmath>

#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"

namespace sherlock {
namespace {

// Depth is compared on a coarse grid: a static scene needs no full-resolution check.
constexpr int kDepthSampleStep = 4;

std::vector<float> SampleDepth(const Frame& frame) {
  std::vector<float> out;
  const int w = frame.depth_m.width(), h = frame.depth_m.height();
  for (int y = 0; y < h; y += kDepthSampleStep) {
    for (int x = 0; x < w; x += kDepthSampleStep) {
      out.push_back(frame.depth_m.data()[static_cast<size_t>(y) * w + x]);
    }
  }
  return out;
}

// Share of sampled pixels whose depth changed beyond the noise; 1 when they do not compare.
double ChangedShare(const std::vector<float>& a, const std::vector<float>& b, double change_m) {
  if (a.size() != b.size() || a.empty()) return 1.0;
  int changed = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const bool va = std::isfinite(a[i]), vb = std::isfinite(b[i]);
    if (va && vb) {
      const double z = std::max(a[i], b[i]);
      if (std::abs(a[i] - b[i]) > change_m + 0.01 * z * z) ++changed;
    } else if (va != vb) {
      ++changed;
    }
  }
  return static_cast<double>(changed) / static_cast<double>(a.size());
}

}  // namespace

const char* FrameVerdictName(FrameVerdict verdict) {
  switch (verdict) {
    case FrameVerdict::kUse:
      return "use";
    case FrameVerdict::kBlurred:
      return "blurred";
    case FrameVerdict::kCameraMoving:
      return "camera-moving";
    case FrameVerdict::kStaticScene:
      return "static-scene";
  }
  return "unknown";
}

double LaplacianVariance(const Cas& cas, int step) {
  const RgbImage& rgb = cas.frame().rgb;
  const int w = rgb.width(), h = rgb.height();
  if (w < 3 || h < 3) return 0.0;
  auto grey = [&](int x, int y) {
    const Rgb8 c = rgb.data()[static_cast<size_t>(y) * w + x];
    return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
  };
  double sum = 0.0, sum_sq = 0.0;
  int64_t n = 0;
  for (int y = 1; y < h - 1; y += step) {
    for (int x = 1; x < w - 1; x += step) {
      const double l =
          grey(x - 1, y) + grey(x + 1, y) + grey(x, y - 1) + grey(x, y + 1) - 4.0 * grey(x, y);
      sum += l;
      sum_sq += l * l;
      ++n;
    }
  }
  const double mean = sum / static_cast<double>(n);
  return sum_sq / static_cast<double>(n) - mean * mean;
}

FrameVerdict FrameFilter::Judge(const Cas& cas) {
  const Frame& frame = cas.frame();
  // Blur: the pipeline's score, else our own.
  if (const auto* blur = cas.scene().Get<BlurScore>(); blur != nullptr) {
    last_blur_score_ = blur->laplacian_variance;
  } else if (options_.blur) {
    last_blur_score_ = LaplacianVariance(cas);
  }
  // Camera motion as rates: the pipeline's CameraMotion, else the poses of consecutive frames.
  last_rotation_rate_ = 0.0;
  last_translation_rate_ = 0.0;
  double elapsed_s = has_previous_ ? (frame.stamp_ns - previous_stamp_ns_) * 1e-9 : 0.0;
  double rotation_rad = 0.0, translation_m = 0.0;
  bool has_motion = false;
  if (const auto* motion = cas.scene().Get<CameraMotion>();
      motion != nullptr && motion->from_pose && motion->elapsed_s > 0) {
    rotation_rad = motion->rotation_rad;
    translation_m = motion->translation_m;
    elapsed_s = motion->elapsed_s;
    has_motion = true;
  } else if (frame.X_WC && previous_X_WC_ && elapsed_s > 0) {
    const Eigen::Isometry3d X_C0C1 = previous_X_WC_->inverse() * *frame.X_WC;
    rotation_rad = Eigen::AngleAxisd(X_C0C1.rotation()).angle();
    translation_m = X_C0C1.translation().norm();
    has_motion = true;
  }
  if (has_motion && elapsed_s > 0) {
    last_rotation_rate_ = rotation_rad / elapsed_s;
    last_translation_rate_ = translation_m / elapsed_s;
  }
  previous_X_WC_ = frame.X_WC;
  previous_stamp_ns_ = frame.stamp_ns;
  has_previous_ = true;

  if (options_.blur && last_blur_score_ < options_.min_blur_score) return FrameVerdict::kBlurred;
  if (options_.camera_motion && (last_rotation_rate_ > options_.max_rotation_rad_per_s ||
                                 last_translation_rate_ > options_.max_translation_m_per_s)) {
    return FrameVerdict::kCameraMoving;
  }
  if (options_.static_scene) {
    std::vector<float> sample = SampleDepth(frame);
    const bool camera_still = has_motion && rotation_rad < 1e-4 && translation_m < 1e-4;
    if (camera_still && ChangedShare(sample, used_depth_sample_, options_.static_depth_change_m) <
                            options_.static_changed_share) {
      return FrameVerdict::kStaticScene;
    }
    used_depth_sample_ = std::move(sample);
  }
  return FrameVerdict::kUse;
}

}  // namespace sherlock
