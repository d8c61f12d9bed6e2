#include "server/service/client_writers.h"

#include <cstring>
#include <vector>

#include "client/dds/entity.h"
#include "server/service/query_wire.h"

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

bool SameParticipant(const dds_guid_t& a, const dds_guid_t& b) {
  return std::memcmp(a.v, b.v, sizeof(a.v)) == 0;
}

// Whether one of the writer's matched readers belongs to `participant`.
bool MatchesParticipant(dds_entity_t writer, const dds_guid_t& participant) {
  dds_instance_handle_t handles[64];
  const dds_return_t n = dds_get_matched_subscriptions(writer, handles, 64);
  for (dds_return_t i = 0; i < n && i < 64; ++i) {
    dds_builtintopic_endpoint_t* sub = dds_get_matched_subscription_data(writer, handles[i]);
    if (sub == nullptr) continue;
    const bool same = SameParticipant(sub->participant_key, participant);
    dds_builtintopic_free_endpoint(sub);
    if (same) return true;
  }
  return false;
}

// The client id of an answer reader's partition ("sherlock.client.<id>"), or "" for any other
// reader. Ids a query could not have are skipped too: a partition name is a pattern, and a writer
// for "*" would reach every client.
std::string ClientIdOfAnswerReader(const dds_builtintopic_endpoint_t& sub) {
  if (sub.topic_name == nullptr || std::strcmp(sub.topic_name, dds::kAnswerTopic) != 0) return "";
  uint32_t n = 0;
  char** names = nullptr;
  if (!dds_qget_partition(sub.qos, &n, &names)) return "";
  std::string id;
  const std::string prefix = dds::ClientPartition("");
  if (n == 1 && std::strncmp(names[0], prefix.c_str(), prefix.size()) == 0) {
    id = names[0] + prefix.size();
  }
  for (uint32_t i = 0; i < n; ++i) dds_free(names[i]);
  dds_free(names);
  return IsValidClientId(id) ? id : "";
}

}  // namespace

void ClientWriters::MakeForDiscoveredReaders(dds_entity_t subscriptions) {
  constexpr int kBatch = 16;
  while (true) {
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(subscriptions, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    std::vector<std::string> ids;
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;  // a reader that went away: DropIdle's business
      std::string id =
          ClientIdOfAnswerReader(*static_cast<const dds_builtintopic_endpoint_t*>(samples[i]));
      if (!id.empty()) ids.push_back(std::move(id));
    }
    dds_return_loan(subscriptions, samples, n);
    for (const auto& id : ids) (void)Get(id);  // a failure shows again at the client's query
  }
}

Result<std::shared_ptr<ClientWriter>> ClientWriters::Get(const std::string& client_id) {
  std::lock_guard lock(mu_);
  auto it = writers_.find(client_id);
  if (it != writers_.end()) {
    it->second->last_used = Clock::now();
    return it->second;
  }
  auto w = std::make_shared<ClientWriter>();
  SHERLOCK_ASSIGN_OR_RETURN(w->writer,
                            dds::CreateWriter(participant_, answer_topic_, dds::TopicKind::kAnswer,
                                              dds::ClientPartition(client_id)));
  dds_set_status_mask(w->writer.get(), DDS_PUBLICATION_MATCHED_STATUS);
  w->last_used = Clock::now();
  writers_[client_id] = w;
  return w;
}

bool ClientWriters::WaitForRequester(ClientWriter& w, dds_instance_handle_t publication,
                                     Clock::time_point deadline) {
  dds_publication_matched_status_t st;
  if (w.reader_confirmed && dds_get_publication_matched_status(w.writer.get(), &st) >= 0 &&
      st.current_count > 0) {
    return true;  // the fast path of every query after a client's first
  }
  dds_builtintopic_endpoint_t* pub = dds_get_matched_publication_data(query_reader_, publication);
  if (pub == nullptr) return false;  // the requester is gone already
  const dds_guid_t requester = pub->participant_key;
  dds_builtintopic_free_endpoint(pub);
  dds::Entity waitset(dds_create_waitset(participant_));
  dds_waitset_attach(waitset.get(), w.writer.get(), 0);
  while (true) {
    if (MatchesParticipant(w.writer.get(), requester)) {
      w.reader_confirmed = true;
      return true;
    }
    const auto left = deadline - Clock::now();
    if (left <= Clock::duration::zero()) return false;
    const auto slice = std::min<Clock::duration>(left, std::chrono::milliseconds(50));
    dds_waitset_wait(waitset.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(slice).count());
  }
}

void ClientWriters::DropIdle(Clock::duration idle) {
  std::lock_guard lock(mu_);
  const auto now = Clock::now();
  for (auto it = writers_.begin(); it != writers_.end();) {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(it->second->writer.get(), &st);
    if (st.current_count == 0 && now - it->second->last_used > idle) {
      it = writers_.erase(it);  // the writer is deleted once no answer stream holds it
    } else {
      ++it;
    }
  }
}

size_t ClientWriters::size() const {
  std::lock_guard lock(mu_);
  return writers_.size();
}

}  // namespace sherlock
