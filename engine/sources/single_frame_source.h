#pragma once

#include <memory>
#include <string>

#include "engine/sources/frame_source.h"

namespace sherlock {

/// A source of one frame (a PCD file, a PNG pair, a RoboSherlock folder, a rendered view).
/// Without `repeat` it yields the frame once, then OutOfRange; with it, the same frame forever,
/// each time with a stamp one `period_ns` later so that consumers see time pass.
/// Thread-safety: not thread-safe; one consumer calls Next().
class SingleFrameSource final : public FrameSource {
 public:
  /// REQUIRES: frame is not null.
  SingleFrameSource(std::shared_ptr<const Frame> frame, std::string description,
                    bool repeat = false, int64_t period_ns = 100'000'000);

  Result<std::shared_ptr<const Frame>> Next() override;
  std::string Describe() const override { return description_; }

 private:
  std::shared_ptr<const Frame> frame_;
  std::string description_;
  bool repeat_;
  int64_t period_ns_;
  int64_t served_ = 0;
};

}  // namespace sherlock
