#include "server/service/health_publisher.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <thread>
#include <vector>

#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {

struct HealthPublisher::Impl {
  dds::Entity topic;
  dds::Endpoint writer;
  std::function<HealthReport()> report;
  int period_ms = 1000;
  std::mutex mu;
  std::condition_variable cv;
  bool stopping = false;
  std::thread thread;

  void Publish() {
    const HealthReport r = report();
    std::vector<sherlock_wire_AnnotatorTiming> timings;
    for (const auto& [name, ms] : r.median_ms) {
      sherlock_wire_AnnotatorTiming t{};
      dds::CopyText(t.name, name);
      t.median_ms = ms;
      timings.push_back(t);
      if (timings.size() == 128) break;
    }
    sherlock_wire_Status s{};
    s.protocol_version = sherlock_wire_kProtocolVersion;
    s.stamp_ns = static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                           std::chrono::system_clock::now().time_since_epoch())
                                           .count());
    s.loop_rate_hz = r.loop_rate_hz;
    s.target_rate_hz = r.target_rate_hz;
    s.frames_skipped = static_cast<uint32_t>(r.frames_skipped);
    s.queue_depth = static_cast<uint32_t>(r.queue_depth);
    dds::CopyText(s.source_state, r.source_state);
    s.latest_frame_age_s = r.latest_frame_age_s;
    s.timings._maximum = s.timings._length = static_cast<uint32_t>(timings.size());
    s.timings._buffer = timings.data();
    s.timings._release = false;
    s.frames_incomplete = static_cast<uint32_t>(r.frames_incomplete);
    using Name = char[65];  // string<64>
    const size_t n_disabled = std::min<size_t>(r.disabled_annotators.size(), 32);
    const auto disabled = std::make_unique<Name[]>(n_disabled);
    for (size_t i = 0; i < n_disabled; ++i) dds::CopyText(disabled[i], r.disabled_annotators[i]);
    s.disabled_annotators._maximum = s.disabled_annotators._length =
        static_cast<uint32_t>(n_disabled);
    s.disabled_annotators._buffer = disabled.get();
    s.disabled_annotators._release = false;
    s.queries_yield_to_loop = r.queries_yield_to_loop;
    s.loop_share_engagements = static_cast<uint32_t>(r.loop_share_engagements);
    dds_write(writer.get(), &s);
  }

  void Run() {
    std::unique_lock lock(mu);
    while (!stopping) {
      lock.unlock();
      Publish();
      lock.lock();
      cv.wait_for(lock, std::chrono::milliseconds(period_ms), [this] { return stopping; });
    }
  }
};

Result<std::unique_ptr<HealthPublisher>> HealthPublisher::Create(
    int participant, std::function<HealthReport()> report, int period_ms) {
  auto impl = std::make_unique<Impl>();
  SHERLOCK_ASSIGN_OR_RETURN(
      impl->topic, dds::CreateTopic(participant, &sherlock_wire_Status_desc, dds::kStatusTopic));
  SHERLOCK_ASSIGN_OR_RETURN(
      impl->writer, dds::CreateWriter(participant, impl->topic.get(), dds::TopicKind::kStatus));
  impl->report = std::move(report);
  impl->period_ms = period_ms;
  Impl* raw = impl.get();
  impl->thread = std::thread([raw] { raw->Run(); });
  return std::unique_ptr<HealthPublisher>(new HealthPublisher(std::move(impl)));
}

HealthPublisher::HealthPublisher(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

HealthPublisher::~HealthPublisher() {
  {
    std::lock_guard lock(impl_->mu);
    impl_->stopping = true;
  }
  impl_->cv.notify_all();
  impl_->thread.join();
}

}  // namespace sherlock
