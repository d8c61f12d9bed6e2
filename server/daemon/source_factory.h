#pragma once

#include <memory>
#include <vector>

#include "engine/sources/frame_source.h"
#include "server/daemon/daemon_config.h"

namespace sherlock {

/// Replays a fixed set of frames forever, each with a fresh stamp: a static scene seen by a
/// still camera. Thread-safety: one consumer calls Next().
class LoopingSource final : public FrameSource {
 public:
  LoopingSource(std::vector<std::shared_ptr<const Frame>> frames, std::string description);
  Result<std::shared_ptr<const Frame>> Next() override;
  std::string Describe() const override { return description_; }

 private:
  std::vector<std::shared_ptr<const Frame>> frames_;
  std::string description_;
  size_t next_ = 0;
};

/// The source a daemon config names. A built-in scene is rendered `cached_frames` times (with
/// distinct sensor noise) and looped; a single file is looped; a TUM sequence plays once.
Result<std::unique_ptr<FrameSource>> MakeSource(const SourceConfig& config);

}  // namespace sherlock
