#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/query/ast.h"

namespace sherlock {

/// A continuous task (track, scan) while it runs on a query worker.
struct RunningTask {
  std::string client_id;
  uint64_t query_id = 0;
  query::Verb verb = query::Verb::kTrack;
  std::string target;  // the target description, printed canonically (positions ignored)
  std::atomic<bool> stop{false};
};

/// The tasks running now, so that (command stop) can end them and shutdown can end them all.
/// Policy: a task holds a query worker for as long as it runs, so at most `max_tasks` run at
/// once (the rest of the pool keeps answering queries); one scan at a time.
/// Thread-safety: every method may be called from any thread.
class TaskRegistry {
 public:
  explicit TaskRegistry(int max_tasks) : max_tasks_(max_tasks) {}

  /// Registers a task. ResourceExhausted when `max_tasks` run already; FailedPrecondition for a
  /// second scan, naming the running one; Cancelled after StopAll().
  Result<std::shared_ptr<RunningTask>> Begin(const std::string& client_id, uint64_t query_id,
                                             query::Verb verb, const std::string& target);
  void End(const std::shared_ptr<RunningTask>& task);

  /// Stops the client's tasks of `verb` started by query `query_id`, or else those whose target is
  /// `target`. Returns how many were told to stop.
  int Stop(const std::string& client_id, query::Verb verb, std::optional<uint64_t> query_id,
           const std::string& target);
  /// Tells every task to stop and refuses new ones (daemon shutdown).
  void StopAll();
  bool stopping() const { return stopping_; }

 private:
  const int max_tasks_;
  std::atomic<bool> stopping_{false};
  mutable std::mutex mu_;
  std::vector<std::shared_ptr<RunningTask>> tasks_;  // guarded by mu_
};

}  // namespace sherlock
