#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/base/result.h"
#include "server/service/loop_share.h"
#include "server/service/query_handler.h"

namespace sherlock {

struct QueryServiceOptions {
  /// DDS domain. Default: 0.
  uint32_t domain_id = 0;
  /// Cyclone XML. Default: empty, meaning loopback only.
  std::string dds_config_xml;
  /// Threads answering queries. Default: 4.
  int workers = 4;
  /// Says when the continuous loop is late under a flood of queries (told how long the workers
  /// are busy); then only a second set of `workers` threads, at SCHED_IDLE, answers queries, so
  /// that the loop takes the CPU it wants (LoopShare). Not owned; outlives the service.
  /// Default: null, the workers never yield.
  LoopShare* loop_share = nullptr;
  /// Added to the daemon's nice value for the query workers (0 to 19), so that under a flood of
  /// queries they get what the continuous loop leaves of the CPU. Default: 0, because on the
  /// 2-core machine it did not help: service_bench throughput, quiet machine, three same-run
  /// pairs: loop under the flood 9.66 / 8.96 / 7.93 Hz at nice 0 against 8.97 / 8.28 / 8.97 Hz
  /// at nice 5 (the bench's own 8 clients compete with the loop as much as the workers do).
  int worker_nice = 0;
  /// Queries waiting for a worker; past this a query is answered "busy". Default: 256.
  size_t max_queued = 256;
  /// How long an answer waits for the client's answer reader to be discovered. Default: 2000 ms.
  int match_timeout_ms = 2000;
  /// Deadline of a query that gives none. Default: 5000 ms.
  int default_deadline_ms = 5000;
};

/// Counters for health and tests.
struct QueryServiceStats {
  uint64_t received = 0;
  uint64_t answered = 0;
  uint64_t busy = 0;
  uint64_t unmatched = 0;          // answers dropped because the client's reader never appeared
  uint64_t answered_yielding = 0;  // of answered: by the SCHED_IDLE workers, the loop being late
  size_t queued = 0;
  size_t client_writers = 0;
};

/// The DDS side of sherlockd's queries: takes Query samples, queues them (bounded), runs the
/// handler on a worker pool and writes each client's answers only into that client's partition,
/// after checking that the client's answer reader is matched (the request/reply race of
/// DDS-NOTES.md). Policy: while options.loop_share says the loop is late, queries are answered
/// by SCHED_IDLE workers only (README, "Service policies"). Thread-safety: Start/Stop from one
/// thread; stats() from any.
class QueryService {
 public:
  static Result<std::unique_ptr<QueryService>> Create(const QueryServiceOptions& options,
                                                      QueryHandler* handler);
  ~QueryService();  // stops: queued queries are answered "cancelled", DDS entities deleted

  QueryServiceStats stats() const;
  /// The participant, so the daemon's other endpoints share it.
  int participant() const;

 private:
  struct Impl;
  explicit QueryService(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock
