#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

#include "engine/base/result.h"
#include "kb/planning/plan.h"

namespace sherlock {

/// The plans already made for queries, so that a repeated query does not plan again: planning
/// was 8.8% of the daemon's CPU per detect answered from the belief state (issue 8).
/// Keyed by the query's text and what the planner read of the belief state
/// (kb::Planner::BeliefKey); a belief state that changes what a plan depends on gives a new key,
/// so no entry goes stale while the planner, its knowledge base, robot and continuous pipeline
/// stay the same (they do for the life of a PerceptionHandler; Clear() is for a caller that
/// changes them). Refusals are kept like plans: the same inputs refuse the same way.
/// Bounded: beyond `capacity` entries the least recently used one goes; capacity 0 keeps none
/// (every lookup plans).
/// Thread-safety: every member may be called concurrently (the query workers share one cache).
/// Planning runs outside the lock, so workers never wait for each other's planning; two workers
/// missing the same key at once both plan, and the first plan stored is kept.
class PlanCache {
 public:
  using Entry = std::shared_ptr<const Result<kb::Plan>>;
  static constexpr size_t kDefaultCapacity = 256;

  explicit PlanCache(size_t capacity = kDefaultCapacity);

  /// The key of a query's plan: its text and the planner's BeliefKey.
  static std::string Key(const std::string& query_text, const std::string& belief_key);

  /// The result stored under `key`, else `plan()`'s, stored under it.
  /// REQUIRES: `plan` does not call into this cache.
  Entry GetOrPlan(const std::string& key, const std::function<Result<kb::Plan>()>& plan);

  /// Forgets every plan.
  void Clear();

  size_t size() const;
  size_t capacity() const { return capacity_; }
  uint64_t hits() const;
  uint64_t misses() const;

 private:
  using Lru = std::list<std::pair<std::string, Entry>>;  // most recently used first

  const size_t capacity_;
  mutable std::mutex mutex_;
  Lru lru_;                                                // guarded by mutex_
  std::unordered_map<std::string, Lru::iterator> by_key_;  // guarded by mutex_
  uint64_t hits_ = 0;                                      // guarded by mutex_
  uint64_t misses_ = 0;                                    // guarded by mutex_
};

}  // namespace sherlock
