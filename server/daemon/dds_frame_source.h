#pragma once

#include <chrono>
#include <memory>
#include <string>

#include "client/dds/entity.h"
#include "client/dds/topics.h"
#include "engine/sources/frame_source.h"

namespace sherlock {

/// Camera frames from the Frame topic (a robot's camera driver publishing with
/// sherlock::client::FramePublisher). Reliable keep-last-1: a slow daemon takes the newest frame
/// and never works through a backlog.
/// Next() waits up to `wait` for a frame it has not returned yet; without one it returns
/// Unavailable whose message is the source state for Status: "waiting for frames on ..." before
/// the first, "stalled: no frame for N s" after. A frame that contradicts itself (sizes that do
/// not agree) is skipped, counted and named in the next state message; the daemon keeps running.
/// Thread-safety: one consumer calls Next().
class DdsFrameSource final : public FrameSource {
 public:
  /// `sensor_id` empty takes frames of every sensor; else only that one's.
  static Result<std::unique_ptr<DdsFrameSource>> Create(int participant, std::string sensor_id,
                                                        std::chrono::milliseconds wait);
  Result<std::shared_ptr<const Frame>> Next() override;
  std::string Describe() const override;

  uint64_t frames_rejected() const { return rejected_; }

 private:
  DdsFrameSource() = default;

  dds::Entity topic_;
  dds::Endpoint reader_;
  dds::Entity waitset_, condition_;
  std::string sensor_id_;
  std::chrono::milliseconds wait_{100};
  uint64_t received_ = 0;
  uint64_t rejected_ = 0;
  std::string last_rejection_;
  std::chrono::steady_clock::time_point last_frame_at_;
};

}  // namespace sherlock
