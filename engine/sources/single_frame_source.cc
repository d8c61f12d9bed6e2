#include "engine/sources/single_frame_source.h"

namespace sherlock {

SingleFrameSource::SingleFrameSource(std::shared_ptr<const Frame> frame, std::string description,
                                     bool repeat, int64_t period_ns)
    : frame_(std::move(frame)),
      description_(std::move(description)),
      repeat_(repeat),
      period_ns_(period_ns) {}

Result<std::shared_ptr<const Frame>> SingleFrameSource::Next() {
  if (served_ > 0 && !repeat_) return OutOfRange(description_ + ": its one frame was read");
  if (served_ == 0) {
    ++served_;
    return frame_;
  }
  auto next = std::make_shared<Frame>(*frame_);
  next->stamp_ns += served_ * period_ns_;
  ++served_;
  return std::shared_ptr<const Frame>(std::move(next));
}

}  // namespace sherlock
