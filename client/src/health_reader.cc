// Client::ReadHealth: reads the daemon's transient-local Status sample.

#include "client/dds/dds_status.h"
#include "client/dds/topics.h"
#include "client/src/client_impl.h"

namespace sherlock::client {

Expected<Health> Client::ReadHealth(std::chrono::milliseconds timeout) {
  const dds_entity_t p = impl_->participant.get();
  auto topic = dds::CreateTopic(p, &sherlock_wire_Status_desc, dds::kStatusTopic);
  if (!topic.ok()) return Error{static_cast<int>(topic.status().code()), topic.status().message()};
  auto reader = dds::CreateReader(p, topic->get(), dds::TopicKind::kStatus);
  if (!reader.ok())
    return Error{static_cast<int>(reader.status().code()), reader.status().message()};
  dds::Entity waitset(dds_create_waitset(p));
  dds::Entity condition(dds_create_readcondition(reader->get(), DDS_ANY_STATE));
  dds_waitset_attach(waitset.get(), condition.get(), 0);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader->get(), samples, &info, 1, 1);
    if (n > 0 && info.valid_data) {
      const auto& s = *static_cast<const sherlock_wire_Status*>(samples[0]);
      Health h;
      h.loop_rate_hz = s.loop_rate_hz;
      h.target_rate_hz = s.target_rate_hz;
      h.frames_skipped = s.frames_skipped;
      h.queue_depth = s.queue_depth;
      h.source_state = s.source_state;
      h.latest_frame_age_s = s.latest_frame_age_s;
      for (uint32_t i = 0; i < s.timings._length; ++i) {
        h.annotator_median_ms.emplace_back(s.timings._buffer[i].name,
                                           s.timings._buffer[i].median_ms);
      }
      dds_return_loan(reader->get(), samples, n);
      return h;
    }
    if (n > 0) dds_return_loan(reader->get(), samples, n);
    const auto left = give_up - std::chrono::steady_clock::now();
    if (left <= std::chrono::steady_clock::duration::zero()) {
      return Error{
          static_cast<int>(StatusCode::kDeadlineExceeded),
          "no health report from sherlockd within " + std::to_string(timeout.count()) + " ms"};
    }
    dds_waitset_wait(waitset.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
}

}  // namespace sherlock::client
