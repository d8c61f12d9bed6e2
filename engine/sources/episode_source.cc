#include "engine/sources/episode_source.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sherlock {

double ImageMotionPx(const Eigen::Isometry3d& X_WC_a, const Eigen::Isometry3d& X_WC_b,
                     double focal_px) {
  const double angle = Eigen::AngleAxisd(X_WC_a.linear().transpose() * X_WC_b.linear()).angle();
  const double shift_m = (X_WC_b.translation() - X_WC_a.translation()).norm();
  return (angle + shift_m) * focal_px;
}

EpisodeSource::EpisodeSource(Scene scene, RenderOptions options, int64_t start_stamp_ns, bool loop)
    : initial_(scene),
      scene_(std::move(scene)),
      options_(options),
      start_stamp_ns_(start_stamp_ns),
      loop_(loop) {}

Result<std::shared_ptr<const Frame>> EpisodeSource::Next() {
  const Episode& episode = scene_.episode;
  double t_s = static_cast<double>(index_ - pass_start_) / episode.rate_hz;
  if (t_s > episode.duration_s + 1e-9 && loop_ && index_ > pass_start_) {
    scene_ = initial_;
    next_event_ = 0;
    pass_start_ = index_;
    t_s = 0;
  }
  if (t_s > episode.duration_s + 1e-9) {
    return OutOfRange("scene '" + scene_.name + "': the episode ended after " +
                      std::to_string(index_) + " frames");
  }
  while (next_event_ < episode.events.size() && episode.events[next_event_].t_s <= t_s + 1e-9) {
    SHERLOCK_RETURN_IF_ERROR(scene_.Apply(episode.events[next_event_]));
    ++next_event_;
  }
  const uint64_t seed = scene_.seed * 1000003ULL + static_cast<uint64_t>(index_);
  const Eigen::Isometry3d X_WC = CameraPoseAt(episode.trajectory, t_s);
  const Eigen::Isometry3d X_WC_open =
      CameraPoseAt(episode.trajectory, std::max(0.0, t_s - episode.exposure_s));
  const double motion_px = ImageMotionPx(X_WC_open, X_WC, scene_.intrinsics.fx);
  Frame frame;
  if (motion_px < 1.0) {
    frame = SceneRenderer::Render(scene_, X_WC, seed, options_);
  } else {
    // About one sub-frame per two pixels of motion, between 3 and 8.
    const int n = std::clamp(static_cast<int>(std::ceil(motion_px / 2)) + 1, 3, 8);
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 0; k < n; ++k) {
      const double tk = t_s - episode.exposure_s * (1.0 - static_cast<double>(k) / (n - 1));
      poses.push_back(CameraPoseAt(episode.trajectory, std::max(0.0, tk)));
    }
    frame = SceneRenderer::RenderBlurred(scene_, poses, seed, options_);
  }
  frame.stamp_ns =
      start_stamp_ns_ +
      static_cast<int64_t>(std::llround(static_cast<double>(index_) / episode.rate_hz * 1e9));
  ++index_;
  return std::make_shared<const Frame>(std::move(frame));
}

std::string EpisodeSource::Describe() const { return "scene " + scene_.name + " episode"; }

}  // namespace sherlock
