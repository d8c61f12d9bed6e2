#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/scene/renderer.h"
#include "engine/scene/scene.h"
#include "engine/sources/frame_source.h"

namespace sherlock {

/// Plays a synthetic scene's episode: frames at the episode's rate along its camera trajectory,
/// applying its events as their time comes. When the camera moves more than a pixel during the
/// exposure, the frame is motion-blurred from sub-frames along the actual motion. Every frame
/// carries its ground truth. Deterministic: the same scene gives the same frames.
/// Thread-safety: not thread-safe; one consumer calls Next().
class EpisodeSource final : public FrameSource {
 public:
  /// `start_stamp_ns` is the stamp of the first frame; later ones follow at 1 / rate_hz. With
  /// `loop`, the episode starts over (the scene as described, events again) after its duration,
  /// with stamps that keep going forward: the daemon's endless default input.
  /// REQUIRES: scene.episode.trajectory is not empty (ParseSceneYaml always sets one).
  explicit EpisodeSource(Scene scene, RenderOptions options = {}, int64_t start_stamp_ns = 0,
                         bool loop = false);

  /// The next frame; OutOfRange after the episode's duration (never with `loop`); NotFound when
  /// an event names a missing object.
  Result<std::shared_ptr<const Frame>> Next() override;
  std::string Describe() const override;

  /// Index of the frame Next() returns next.
  int64_t frame_index() const { return index_; }
  /// The scene as it is after the events applied so far.
  const Scene& scene() const { return scene_; }

 private:
  Scene initial_;  // as described, for starting over
  Scene scene_;
  RenderOptions options_;
  int64_t start_stamp_ns_;
  bool loop_;
  int64_t index_ = 0;       // frames returned, over all passes
  int64_t pass_start_ = 0;  // index_ of this pass's first frame
  size_t next_event_ = 0;
};

/// How far (in pixels, roughly) the image moves when the camera goes from X_WC_a to X_WC_b: the
/// rotation angle times the focal length plus the translation seen at 1 m.
double ImageMotionPx(const Eigen::Isometry3d& X_WC_a, const Eigen::Isometry3d& X_WC_b,
                     double focal_px);

}  // namespace sherlock
