// Client::ReadHealth: reads the daemon's transient-local Status sample.

#include "client/src/client_impl.h"
#include "client/src/first_sample.h"

namespace sherlock::client {

Expected<Health> Client::ReadHealth(std::chrono::milliseconds timeout) {
  return TakeFirstSample<sherlock_wire_Status>(
      impl_->participant.get(), &sherlock_wire_Status_desc, dds::kStatusTopic, timeout,
      "health report", [](const sherlock_wire_Status& s) -> Expected<Health> {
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
        h.frames_incomplete = s.frames_incomplete;
        for (uint32_t i = 0; i < s.disabled_annotators._length; ++i) {
          h.disabled_annotators.emplace_back(s.disabled_annotators._buffer[i]);
        }
        h.queries_yield_to_loop = s.queries_yield_to_loop;
        h.loop_share_engagements = s.loop_share_engagements;
        return h;
      });
}

}  // namespace sherlock::client
