#include "server/daemon/dds_frame_source.h"

#include <cstdio>

#include "server/daemon/frame_wire.h"

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

std::string Seconds(Clock::duration d) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f", std::chrono::duration<double>(d).count());
  return buf;
}

}  // namespace

Result<std::unique_ptr<DdsFrameSource>> DdsFrameSource::Create(int participant,
                                                               std::string sensor_id,
                                                               std::chrono::milliseconds wait) {
  std::unique_ptr<DdsFrameSource> s(new DdsFrameSource());
  SHERLOCK_ASSIGN_OR_RETURN(
      s->topic_, dds::CreateTopic(participant, &sherlock_wire_Frame_desc, dds::kFrameTopic));
  SHERLOCK_ASSIGN_OR_RETURN(
      s->reader_, dds::CreateReader(participant, s->topic_.get(), dds::TopicKind::kFrame));
  s->waitset_ = dds::Entity(dds_create_waitset(participant));
  s->condition_ = dds::Entity(dds_create_readcondition(s->reader_.get(), DDS_ANY_STATE));
  dds_waitset_attach(s->waitset_.get(), s->condition_.get(), 0);
  s->sensor_id_ = std::move(sensor_id);
  s->wait_ = wait;
  return s;
}

std::string DdsFrameSource::Describe() const {
  return std::string("dds topic ") + dds::kFrameTopic +
         (sensor_id_.empty() ? "" : " (sensor " + sensor_id_ + ")");
}

Result<std::shared_ptr<const Frame>> DdsFrameSource::Next() {
  const auto give_up = Clock::now() + wait_;
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader_.get(), samples, &info, 1, 1);
    if (n > 0) {
      Result<std::shared_ptr<const Frame>> frame = NotFound("no data");
      const auto& w = *static_cast<const sherlock_wire_Frame*>(samples[0]);
      const bool wanted = info.valid_data && (sensor_id_.empty() || sensor_id_ == w.sensor_id);
      if (wanted) frame = FrameFromWire(w);
      dds_return_loan(reader_.get(), samples, n);
      if (wanted && frame.ok()) {
        ++received_;
        last_frame_at_ = Clock::now();
        return frame;
      }
      if (wanted) {
        ++rejected_;
        last_rejection_ = frame.status().message();
        std::fprintf(stderr, "sherlockd: frame rejected: %s\n", last_rejection_.c_str());
      }
      continue;
    }
    const auto left = give_up - Clock::now();
    if (left <= Clock::duration::zero()) break;
    dds_waitset_wait(waitset_.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
  std::string state =
      received_ == 0 ? "waiting for frames on " + Describe()
                     : "stalled: no frame for " + Seconds(Clock::now() - last_frame_at_) + " s";
  if (rejected_ > 0) {
    state += "; " + std::to_string(rejected_) + " frames rejected, latest: " + last_rejection_;
  }
  return Unavailable(state);
}

}  // namespace sherlock
