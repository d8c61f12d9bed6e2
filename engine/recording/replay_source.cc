#include "engine/recording/replay_source.h"

#include <thread>

namespace sherlock {

ReplaySource::ReplaySource(std::unique_ptr<RecordingReader> reader, ReplayOptions options)
    : reader_(std::move(reader)), options_(std::move(options)) {
  if (!options_.sleep_until) {
    options_.sleep_until = [](std::chrono::steady_clock::time_point t) {
      std::this_thread::sleep_until(t);
    };
  }
}

Result<std::unique_ptr<ReplaySource>> ReplaySource::Open(const std::string& path,
                                                         ReplayOptions options) {
  if (options.speed < 0 || options.rate_hz < 0) {
    return InvalidArgument("replay of '" + path + "': speed and rate must not be negative");
  }
  SHERLOCK_ASSIGN_OR_RETURN(auto reader, RecordingReader::Open(path));
  return std::unique_ptr<ReplaySource>(new ReplaySource(std::move(reader), std::move(options)));
}

Result<std::shared_ptr<const Frame>> ReplaySource::Next() {
  Result<RecordedFrame> next = reader_->Next();
  if (!next.ok() && next.status().code() == StatusCode::kOutOfRange && options_.loop &&
      reader_->next_index() > 0) {
    pass_offset_ns_ += last_stamp_ns_ - first_stamp_ns_ + period_ns_;
    SHERLOCK_RETURN_IF_ERROR(reader_->Rewind());
    next = reader_->Next();
  }
  if (!next.ok()) return next.status();
  RecordedFrame recorded = std::move(next).value();
  const int64_t stamp_ns = recorded.frame->stamp_ns;
  const bool first_of_pass = reader_->next_index() == 1;
  if (played_ == 0) first_stamp_ns_ = stamp_ns;
  if (!first_of_pass && stamp_ns > last_stamp_ns_) period_ns_ = stamp_ns - last_stamp_ns_;
  last_stamp_ns_ = stamp_ns;
  if (pass_offset_ns_ != 0) {
    auto shifted = std::make_shared<Frame>(*recorded.frame);
    shifted->stamp_ns += pass_offset_ns_;
    recorded.frame = std::move(shifted);
  }
  // Pace: the first frame goes at once, later ones at their time since it.
  const auto now = std::chrono::steady_clock::now();
  if (played_ == 0) start_ = now;
  std::chrono::nanoseconds due{0};
  if (options_.rate_hz > 0) {
    due = std::chrono::nanoseconds(static_cast<int64_t>(played_ * 1e9 / options_.rate_hz));
  } else if (options_.speed > 0) {
    due = std::chrono::nanoseconds(static_cast<int64_t>(
        static_cast<double>(recorded.frame->stamp_ns - first_stamp_ns_) / options_.speed));
  }
  if (played_ > 0 && (options_.rate_hz > 0 || options_.speed > 0)) {
    options_.sleep_until(start_ + due);
  }
  ++played_;
  last_ = std::move(recorded);
  return last_.frame;
}

std::string ReplaySource::Describe() const { return "recording " + reader_->path(); }

}  // namespace sherlock
