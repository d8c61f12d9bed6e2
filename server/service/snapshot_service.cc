#include "server/service/snapshot_service.h"

#include <atomic>
#include <chrono>
#include <thread>

#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "server/service/client_writers.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

// How long a reply waits for the requester's reply reader to be discovered.
constexpr std::chrono::milliseconds kMatchTimeout{2000};

}  // namespace

struct SnapshotService::Impl {
  Render render;
  dds::Entity request_topic, reply_topic;
  dds::Endpoint request_reader;
  dds::Entity waitset, guard, read_condition;
  std::unique_ptr<ClientWriters> writers;
  std::atomic<bool> stopping{false};
  std::atomic<uint64_t> answered{0};
  std::thread listener;

  void Reply(const std::string& client_id, uint64_t request_id, dds_instance_handle_t publication,
             uint16_t protocol_version) {
    auto w = writers->Get(client_id);
    if (!w.ok()) return;
    if (!writers->WaitForRequester(**w, publication, Clock::now() + kMatchTimeout)) return;
    sherlock_wire_Snapshot s{};
    s.protocol_version = sherlock_wire_kProtocolVersion;
    dds::CopyText(s.client_id, client_id);
    s.request_id = request_id;
    Result<SnapshotImage> image = protocol_version == sherlock_wire_kProtocolVersion
                                      ? render()
                                      : Result<SnapshotImage>(FailedPrecondition(
                                            "protocol version " + std::to_string(protocol_version) +
                                            " is not supported; this sherlockd speaks " +
                                            std::to_string(sherlock_wire_kProtocolVersion)));
    if (image.ok() && image->png.size() > sherlock_wire_kMaxSnapshotPng) {
      image = ResourceExhausted("the snapshot's PNG has " + std::to_string(image->png.size()) +
                                " bytes; the wire type carries at most " +
                                std::to_string(sherlock_wire_kMaxSnapshotPng));
    }
    if (image.ok()) {
      s.width = image->width;
      s.height = image->height;
      s.stamp_ns = static_cast<uint64_t>(image->stamp_ns);
      s.hypotheses = image->hypotheses;
      s.png._maximum = s.png._length = static_cast<uint32_t>(image->png.size());
      s.png._buffer = image->png.data();
      s.png._release = false;
    } else {
      s.status_code = static_cast<int32_t>(image.status().code());
      dds::CopyText(s.status_message, image.status().message());
    }
    dds_write((*w)->writer.get(), &s);
    ++answered;
  }

  void Listen() {
    auto last_gc = Clock::now();
    while (!stopping) {
      dds_waitset_wait(waitset.get(), nullptr, 0, DDS_MSECS(200));
      if (stopping) return;
      while (true) {
        void* samples[1] = {nullptr};
        dds_sample_info_t info;
        const dds_return_t n = dds_take(request_reader.get(), samples, &info, 1, 1);
        if (n <= 0) break;
        if (info.valid_data) {
          const auto& r = *static_cast<const sherlock_wire_SnapshotRequest*>(samples[0]);
          const std::string client_id = r.client_id;
          const uint64_t request_id = r.request_id;
          const uint16_t version = r.protocol_version;
          dds_return_loan(request_reader.get(), samples, n);
          // Without a client id there is no partition to answer in.
          if (!client_id.empty()) Reply(client_id, request_id, info.publication_handle, version);
        } else {
          dds_return_loan(request_reader.get(), samples, n);
        }
      }
      if (Clock::now() - last_gc > std::chrono::seconds(5)) {
        writers->DropIdle(std::chrono::seconds(10));
        last_gc = Clock::now();
      }
    }
  }
};

Result<std::unique_ptr<SnapshotService>> SnapshotService::Create(int participant, Render render) {
  auto impl = std::make_unique<Impl>();
  impl->render = std::move(render);
  SHERLOCK_ASSIGN_OR_RETURN(impl->request_topic,
                            dds::CreateTopic(participant, &sherlock_wire_SnapshotRequest_desc,
                                             dds::kSnapshotRequestTopic));
  SHERLOCK_ASSIGN_OR_RETURN(
      impl->reply_topic,
      dds::CreateTopic(participant, &sherlock_wire_Snapshot_desc, dds::kSnapshotTopic));
  SHERLOCK_ASSIGN_OR_RETURN(
      impl->request_reader,
      dds::CreateReader(participant, impl->request_topic.get(), dds::TopicKind::kQuery));
  impl->writers = std::make_unique<ClientWriters>(participant, impl->reply_topic.get(),
                                                  impl->request_reader.get());
  impl->waitset = dds::Entity(dds_create_waitset(participant));
  impl->guard = dds::Entity(dds_create_guardcondition(participant));
  impl->read_condition =
      dds::Entity(dds_create_readcondition(impl->request_reader.get(), DDS_ANY_STATE));
  dds_waitset_attach(impl->waitset.get(), impl->guard.get(), 0);
  dds_waitset_attach(impl->waitset.get(), impl->read_condition.get(), 1);
  Impl* raw = impl.get();
  impl->listener = std::thread([raw] { raw->Listen(); });
  return std::unique_ptr<SnapshotService>(new SnapshotService(std::move(impl)));
}

SnapshotService::SnapshotService(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

SnapshotService::~SnapshotService() {
  impl_->stopping = true;
  dds_set_guardcondition(impl_->guard.get(), true);
  impl_->listener.join();
  impl_->writers.reset();
}

uint64_t SnapshotService::answered() const { return impl_->answered; }

}  // namespace sherlock
