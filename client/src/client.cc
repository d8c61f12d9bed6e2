#include "sherlock/client.h"

#include <unistd.h>

#include <atomic>
#include <future>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "client/dds/dds_status.h"
#include "client/dds/participant.h"
#include "client/dds/thread_slice.h"
#include "client/dds/topics.h"
#include "client/dds/wire_text.h"
#include "client/src/answer_conversion.h"
#include "client/src/client_impl.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock::client {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kDeadlineExceeded = static_cast<int>(StatusCode::kDeadlineExceeded);
constexpr int kInvalidArgument = static_cast<int>(StatusCode::kInvalidArgument);
constexpr int kUnavailable = static_cast<int>(StatusCode::kUnavailable);

std::string MakeClientId() {
  static std::atomic<int> counter{0};
  char host[64] = "host";
  gethostname(host, sizeof(host) - 1);
  std::random_device rd;
  char id[160];
  std::snprintf(id, sizeof(id), "%s-%d-%d-%08x", host, static_cast<int>(getpid()), counter++, rd());
  return id;
}

}  // namespace

std::optional<std::string> ObjectAnswer::Value(const std::string& name) const {
  for (const auto& a : annotations) {
    if (a.name == name) return a.value;
  }
  for (const auto& a : inspected) {
    if (a.name == name) return a.value;
  }
  return std::nullopt;
}

void Client::Impl::Deliver(const sherlock_wire_Answer& answer) {
  std::function<void(const ObjectAnswer&)> on_object;
  std::function<void(const QueryResult&)> on_done;
  std::optional<ObjectAnswer> object;
  QueryResult done;
  {
    std::lock_guard lock(mu);
    auto it = pending.find(answer.query_id);
    if (it == pending.end()) return;  // a late answer to a query that timed out
    if (answer.object._length > 0) {
      object = internal::FromWire(answer.object._buffer[0]);
      it->second.result.objects.push_back(*object);
      on_object = it->second.on_object;
    }
    if (answer.final_answer) {
      it->second.result.status_code = answer.status_code;
      it->second.result.status_message = answer.status_message;
      it->second.result.frame_age_s = answer.frame_age_s;
      it->second.result.stale = answer.stale;
      it->second.result.source_state = answer.source_state;
      done = std::move(it->second.result);
      on_done = std::move(it->second.on_done);
      pending.erase(it);
    }
  }
  if (object && on_object) on_object(*object);
  if (on_done) on_done(done);
}

void Client::Impl::ExpireOverdue() {
  std::vector<std::pair<std::function<void(const QueryResult&)>, QueryResult>> expired;
  {
    std::lock_guard lock(mu);
    const auto now = Clock::now();
    for (auto it = pending.begin(); it != pending.end();) {
      if (now < it->second.deadline) {
        ++it;
        continue;
      }
      QueryResult r = std::move(it->second.result);
      r.status_code = kDeadlineExceeded;
      r.status_message = "no final answer from sherlockd within " +
                         std::to_string(it->second.timeout.count()) + " ms";
      expired.emplace_back(std::move(it->second.on_done), std::move(r));
      it = pending.erase(it);
    }
  }
  for (auto& [on_done, r] : expired) {
    if (on_done) on_done(r);
  }
}

void Client::Impl::ReadLoop() {
  constexpr int kBatch = 32;
  while (!stopping) {
    dds_attach_t triggered[2];
    dds_waitset_wait(waitset.get(), triggered, 2, DDS_MSECS(20));
    if (stopping) break;
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    while (true) {
      const dds_return_t n = dds_take(answer_reader.get(), samples, infos, kBatch, kBatch);
      if (n <= 0) break;
      for (int i = 0; i < n; ++i) {
        if (infos[i].valid_data) Deliver(*static_cast<const sherlock_wire_Answer*>(samples[i]));
      }
      dds_return_loan(answer_reader.get(), samples, n);
      samples[0] = nullptr;
    }
    ExpireOverdue();
  }
}

Client::Client(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Client::~Client() {
  impl_->stopping = true;
  dds_set_guardcondition(impl_->guard.get(), true);
  if (impl_->reader_thread.joinable()) impl_->reader_thread.join();
  // Deleting the participant first lets the daemon notice at once (DDS-NOTES.md).
  impl_->participant.Reset();
}

const std::string& Client::client_id() const { return impl_->client_id; }

Expected<std::unique_ptr<Client>> Client::Connect(const ClientOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->client_id = options.client_id.empty() ? MakeClientId() : options.client_id;
  const uint32_t domain = options.domain_id.value_or(dds::DomainFromEnvironment(0));
  auto fail = [](const Status& s) -> Expected<std::unique_ptr<Client>> {
    return Error{static_cast<int>(s.code()), s.message()};
  };
  // DDS's receive threads (made with the first participant) and the reader thread below: an
  // answer must not wait for a CPU-bound thread's slice to end (thread_slice.h).
  const dds::ScopedShortSlices latency_sensitive(dds::kLatencySlice);
  auto participant = dds::CreateParticipant(domain, options.dds_config_xml);
  if (!participant.ok()) return fail(participant.status());
  impl->participant = std::move(participant).value();
  const dds_entity_t p = impl->participant.get();
  auto qt = dds::CreateTopic(p, &sherlock_wire_Query_desc, dds::kQueryTopic);
  if (!qt.ok()) return fail(qt.status());
  impl->query_topic = std::move(qt).value();
  auto at = dds::CreateTopic(p, &sherlock_wire_Answer_desc, dds::kAnswerTopic);
  if (!at.ok()) return fail(at.status());
  impl->answer_topic = std::move(at).value();
  auto qw = dds::CreateWriter(p, impl->query_topic.get(), dds::TopicKind::kQuery);
  if (!qw.ok()) return fail(qw.status());
  impl->query_writer = std::move(qw).value();
  auto ar = dds::CreateReader(p, impl->answer_topic.get(), dds::TopicKind::kAnswer,
                              dds::ClientPartition(impl->client_id));
  if (!ar.ok()) return fail(ar.status());
  impl->answer_reader = std::move(ar).value();

  // Wait, on matched statuses (never a sleep), until a daemon's query reader is seen and the
  // answer writer it makes for this client on discovering our reader has matched that reader:
  // then the first answer needs no discovery round after the query (what a one-shot CLI call
  // costs). A daemon that makes its writer only on the first query is still served, after
  // kAnswerPathWait; its own matched-reader check covers the race either way.
  constexpr auto kAnswerPathWait = std::chrono::milliseconds(500);
  const dds_entity_t writer = impl->query_writer.get(), reader = impl->answer_reader.get();
  uint32_t reader_mask = 0;
  dds_get_status_mask(reader, &reader_mask);
  dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
  dds_set_status_mask(reader, DDS_SUBSCRIPTION_MATCHED_STATUS);
  dds::Entity discovery_ws(dds_create_waitset(p));
  dds_waitset_attach(discovery_ws.get(), writer, 0);
  dds_waitset_attach(discovery_ws.get(), reader, 1);
  const auto give_up = Clock::now() + options.discovery_timeout;
  std::optional<Clock::time_point> daemon_seen;
  while (true) {
    dds_publication_matched_status_t pub;
    dds_subscription_matched_status_t sub;
    dds_get_publication_matched_status(writer, &pub);
    dds_get_subscription_matched_status(reader, &sub);
    if (pub.current_count > 0 && !daemon_seen) daemon_seen = Clock::now();
    if (daemon_seen && (sub.current_count > 0 || Clock::now() > *daemon_seen + kAnswerPathWait)) {
      break;
    }
    const auto until = daemon_seen ? std::min(give_up, *daemon_seen + kAnswerPathWait) : give_up;
    const auto left = until - Clock::now();
    if (left <= Clock::duration::zero()) {
      if (daemon_seen) break;  // the answer path's grace (or the timeout) ended: daemon found
      return Error{kUnavailable, "no sherlockd found on DDS domain " + std::to_string(domain) +
                                     " within " +
                                     std::to_string(options.discovery_timeout.count()) + " ms"};
    }
    dds_waitset_wait(discovery_ws.get(), nullptr, 0,
                     std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
  }
  dds_waitset_detach(discovery_ws.get(), reader);
  dds_set_status_mask(reader, reader_mask);

  impl->waitset = dds::Entity(dds_create_waitset(p));
  impl->guard = dds::Entity(dds_create_guardcondition(p));
  impl->read_condition =
      dds::Entity(dds_create_readcondition(impl->answer_reader.get(), DDS_ANY_STATE));
  dds_waitset_attach(impl->waitset.get(), impl->guard.get(), 0);
  dds_waitset_attach(impl->waitset.get(), impl->read_condition.get(), 1);
  Impl* raw = impl.get();
  impl->reader_thread = std::thread([raw] { raw->ReadLoop(); });
  return std::unique_ptr<Client>(new Client(std::move(impl)));
}

std::uint64_t Client::QueryAsync(const std::string& text,
                                 std::function<void(const ObjectAnswer&)> on_object,
                                 std::function<void(const QueryResult&)> on_done,
                                 std::chrono::milliseconds timeout) {
  const uint64_t id = impl_->next_query_id++;
  if (text.size() > sherlock_wire_kMaxQueryText) {
    QueryResult r;
    r.query_id = id;
    r.status_code = kInvalidArgument;
    r.status_message = "query is " + std::to_string(text.size()) + " bytes; at most " +
                       std::to_string(sherlock_wire_kMaxQueryText) + " are allowed";
    if (on_done) on_done(r);
    return id;
  }
  {
    std::lock_guard lock(impl_->mu);
    Pending& p = impl_->pending[id];
    p.on_object = std::move(on_object);
    p.on_done = std::move(on_done);
    p.result.query_id = id;
    p.timeout = timeout;
    p.deadline = Clock::now() + timeout;
  }
  auto q = std::make_unique<sherlock_wire_Query>();
  q->protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(q->client_id, impl_->client_id);
  q->query_id = id;
  dds::CopyText(q->text, text);
  q->deadline_ms = static_cast<uint32_t>(timeout.count());
  const dds_return_t rc = dds_write(impl_->query_writer.get(), q.get());
  if (rc < 0) {
    std::function<void(const QueryResult&)> done;
    QueryResult r;
    {
      std::lock_guard lock(impl_->mu);
      auto it = impl_->pending.find(id);
      if (it != impl_->pending.end()) {
        done = std::move(it->second.on_done);
        r = std::move(it->second.result);
        impl_->pending.erase(it);
      }
    }
    const Status s = dds::FromDds(rc, "send query");
    r.status_code = static_cast<int>(s.code());
    r.status_message = s.message();
    if (done) done(r);
  }
  return id;
}

QueryResult Client::Query(const std::string& text, std::chrono::milliseconds timeout) {
  auto promise = std::make_shared<std::promise<QueryResult>>();
  auto future = promise->get_future();
  QueryAsync(
      text, nullptr, [promise](const QueryResult& r) { promise->set_value(r); }, timeout);
  return future.get();
}

QueryResult Client::Detect(const std::string& description, std::chrono::milliseconds timeout) {
  return Query("(detect " + description + ")", timeout);
}

QueryResult Client::Inspect(const std::string& object_id, const std::vector<std::string>& keywords,
                            std::chrono::milliseconds timeout) {
  std::string text = "(inspect #" + object_id;
  for (const auto& k : keywords) text += " :" + k;
  return Query(text + ")", timeout);
}

}  // namespace sherlock::client
