// Client::TakeSnapshot: one request on the snapshot request topic, one reply in this client's
// partition (the daemon writes it only once it has matched the reply reader made here).

#include <algorithm>

#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "client/src/client_impl.h"

namespace sherlock::client {
namespace {

using Clock = std::chrono::steady_clock;

Error ToError(const Status& s) { return Error{static_cast<int>(s.code()), s.message()}; }

int64_t NanosLeft(Clock::time_point give_up) {
  const auto left = give_up - Clock::now();
  return std::max<int64_t>(0, std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
}

Error TimedOut(const std::string& what, std::chrono::milliseconds timeout) {
  return Error{static_cast<int>(StatusCode::kDeadlineExceeded),
               what + " within " + std::to_string(timeout.count()) + " ms"};
}

}  // namespace

Expected<Snapshot> Client::TakeSnapshot(std::chrono::milliseconds timeout) {
  const dds_entity_t p = impl_->participant.get();
  const auto give_up = Clock::now() + timeout;
  auto request_topic =
      dds::CreateTopic(p, &sherlock_wire_SnapshotRequest_desc, dds::kSnapshotRequestTopic);
  if (!request_topic.ok()) return ToError(request_topic.status());
  auto reply_topic = dds::CreateTopic(p, &sherlock_wire_Snapshot_desc, dds::kSnapshotTopic);
  if (!reply_topic.ok()) return ToError(reply_topic.status());
  auto reader = dds::CreateReader(p, reply_topic->get(), dds::TopicKind::kAnswer,
                                  dds::ClientPartition(impl_->client_id));
  if (!reader.ok()) return ToError(reader.status());
  auto writer = dds::CreateWriter(p, request_topic->get(), dds::TopicKind::kQuery);
  if (!writer.ok()) return ToError(writer.status());

  // A volatile request written before the daemon's request reader is matched would be lost.
  {
    dds_set_status_mask(writer->get(), DDS_PUBLICATION_MATCHED_STATUS);
    dds::Entity waitset(dds_create_waitset(p));
    dds_waitset_attach(waitset.get(), writer->get(), 0);
    while (true) {
      dds_publication_matched_status_t st{};
      dds_get_publication_matched_status(writer->get(), &st);
      if (st.current_count > 0) break;
      if (Clock::now() >= give_up) return TimedOut("no sherlockd took snapshot requests", timeout);
      dds_waitset_wait(waitset.get(), nullptr, 0, NanosLeft(give_up));
    }
  }

  sherlock_wire_SnapshotRequest request{};
  request.protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(request.client_id, impl_->client_id);
  request.request_id = impl_->next_query_id++;
  const dds_return_t rc = dds_write(writer->get(), &request);
  if (rc < 0) {
    return Error{static_cast<int>(StatusCode::kUnavailable),
                 std::string("sending the snapshot request: ") + dds_strretcode(rc)};
  }

  dds::Entity waitset(dds_create_waitset(p));
  dds::Entity condition(dds_create_readcondition(reader->get(), DDS_ANY_STATE));
  dds_waitset_attach(waitset.get(), condition.get(), 0);
  while (true) {
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader->get(), samples, &info, 1, 1);
    if (n > 0) {
      const auto& s = *static_cast<const sherlock_wire_Snapshot*>(samples[0]);
      std::optional<Expected<Snapshot>> result;
      if (info.valid_data && s.request_id == request.request_id) {
        if (s.status_code != 0) {
          result = Error{s.status_code, s.status_message};
        } else {
          Snapshot out;
          out.png.assign(s.png._buffer, s.png._buffer + s.png._length);
          out.width = s.width;
          out.height = s.height;
          out.stamp_ns = s.stamp_ns;
          out.hypotheses = s.hypotheses;
          result = std::move(out);
        }
      }
      dds_return_loan(reader->get(), samples, n);
      if (result) return std::move(*result);
      continue;  // a reply to an earlier request of this client
    }
    if (Clock::now() >= give_up) return TimedOut("no snapshot from sherlockd", timeout);
    dds_waitset_wait(waitset.get(), nullptr, 0, NanosLeft(give_up));
  }
}

}  // namespace sherlock::client
