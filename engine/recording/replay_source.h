#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "engine/recording/recording_reader.h"
#include "engine/sources/frame_source.h"

namespace sherlock {

struct ReplayOptions {
  /// Default 1: frames come at their recorded rate (from their stamps). 2 plays twice as fast.
  /// 0 plays as fast as the consumer reads (no waiting).
  double speed = 1.0;
  /// Default 0 (off). When positive, frames come at this fixed rate instead, whatever their stamps.
  double rate_hz = 0.0;
  /// Default false. When true, the recording starts again after its last frame; the stamps of
  /// each new pass continue after the previous one (by the recording's span plus one frame
  /// period), so consumers never see time run backwards.
  bool loop = false;
  /// How the source waits for a frame's time; the default sleeps. Tests pass their own.
  std::function<void(std::chrono::steady_clock::time_point)> sleep_until;
};

/// Plays a recording back as a FrameSource. A damaged recording plays every whole frame, then
/// Next() returns the DataLoss naming the file and the frame (also when looping).
/// Thread-safety: not thread-safe; one consumer calls Next().
class ReplaySource final : public FrameSource {
 public:
  static Result<std::unique_ptr<ReplaySource>> Open(const std::string& path,
                                                    ReplayOptions options = {});

  Result<std::shared_ptr<const Frame>> Next() override;
  std::string Describe() const override;

  /// The last frame returned together with its recorded annotations.
  const RecordedFrame& last() const { return last_; }

 private:
  ReplaySource(std::unique_ptr<RecordingReader> reader, ReplayOptions options);

  std::unique_ptr<RecordingReader> reader_;
  ReplayOptions options_;
  RecordedFrame last_;
  int64_t played_ = 0;          // frames returned, over all passes
  int64_t first_stamp_ns_ = 0;  // of the recording's first frame
  int64_t last_stamp_ns_ = 0;   // of the latest frame of this pass (as recorded)
  int64_t pass_offset_ns_ = 0;  // added to stamps of this pass
  int64_t period_ns_ = 0;       // last seen gap between frames, for looping
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sherlock
