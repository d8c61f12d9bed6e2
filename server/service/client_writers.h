#pragma once

#include <dds/dds.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "client/dds/topics.h"
#include "engine/base/result.h"

namespace sherlock {

/// The answer writer of one client, in that client's partition.
struct ClientWriter {
  dds::Endpoint writer;
  // The client's own answer reader has been seen matched. Streams of several queries may
  // interleave on the writer (dds_write is thread-safe); the client sorts them by query id.
  std::atomic<bool> reader_confirmed{false};
  std::chrono::steady_clock::time_point last_used;
};

/// Answer writers made on demand, one per client, and dropped when their client is gone.
/// Thread-safety: all methods may be called from any thread.
class ClientWriters {
 public:
  ClientWriters(dds_entity_t participant, dds_entity_t answer_topic, dds_entity_t query_reader)
      : participant_(participant), answer_topic_(answer_topic), query_reader_(query_reader) {}

  /// The writer for `client_id`, made if needed.
  Result<std::shared_ptr<ClientWriter>> Get(const std::string& client_id);

  /// Waits until `writer` matches an answer reader of the participant that published the query
  /// (`publication`), or `deadline`. False if it never does or the client is gone.
  bool WaitForRequester(ClientWriter& writer, dds_instance_handle_t publication,
                        std::chrono::steady_clock::time_point deadline);

  /// Makes the writer of every client whose answer reader DDS has discovered since the last call,
  /// before its first query: takes what `subscriptions` (a DCPSSubscription built-in reader) has.
  /// Why: a client's Connect waits until this writer matches its reader, so its first answer
  /// needs no discovery round after the query (a one-shot CLI call's cost) and is not lost.
  void MakeForDiscoveredReaders(dds_entity_t subscriptions);

  /// Drops writers that have had no reader for `idle`.
  void DropIdle(std::chrono::steady_clock::duration idle);
  size_t size() const;

 private:
  dds_entity_t participant_, answer_topic_, query_reader_;
  mutable std::mutex mu_;
  std::map<std::string, std::shared_ptr<ClientWriter>> writers_;
};

}  // namespace sherlock
