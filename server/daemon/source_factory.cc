#include "server/daemon/source_factory.h"

#include <chrono>

#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"
#include "engine/sources/tum_sequence.h"
#include "server/common/input.h"

namespace sherlock {

LoopingSource::LoopingSource(std::vector<std::shared_ptr<const Frame>> frames,
                             std::string description)
    : frames_(std::move(frames)), description_(std::move(description)) {}

Result<std::shared_ptr<const Frame>> LoopingSource::Next() {
  if (frames_.empty()) return OutOfRange(description_ + ": no frames");
  auto frame = std::make_shared<Frame>(*frames_[next_]);
  next_ = (next_ + 1) % frames_.size();
  frame->stamp_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count();
  return std::shared_ptr<const Frame>(std::move(frame));
}

Result<std::unique_ptr<FrameSource>> MakeSource(const SourceConfig& config) {
  if (config.type == "scene") {
    SHERLOCK_ASSIGN_OR_RETURN(Scene scene, LoadBuiltinScene(config.scene));
    scene.seed = static_cast<uint64_t>(config.seed);
    EpisodeSource episode(std::move(scene));
    std::vector<std::shared_ptr<const Frame>> frames;
    for (int i = 0; i < config.cached_frames; ++i) {
      auto f = episode.Next();
      if (!f.ok()) {
        if (f.status().code() == StatusCode::kOutOfRange && !frames.empty()) break;
        return f.status().WithContext("scene '" + config.scene + "'");
      }
      frames.push_back(*f);
    }
    return std::unique_ptr<FrameSource>(std::make_unique<LoopingSource>(
        std::move(frames),
        "scene " + config.scene + " (seed " + std::to_string(config.seed) + ")"));
  }
  if (config.type == "pcd" || config.type == "robosherlock") {
    SHERLOCK_ASSIGN_OR_RETURN(auto frame, LoadInputFrame(config.path));
    return std::unique_ptr<FrameSource>(
        std::make_unique<LoopingSource>(std::vector{frame}, config.type + " " + config.path));
  }
  if (config.type == "tum") {
    SHERLOCK_ASSIGN_OR_RETURN(auto tum, TumSequenceSource::Open(config.path));
    return std::unique_ptr<FrameSource>(std::move(tum));
  }
  return Unimplemented("source type '" + config.type + "' is not available in this build");
}

}  // namespace sherlock
