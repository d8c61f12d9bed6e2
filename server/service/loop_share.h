#pragma once

#include <atomic>
#include <cstdint>

namespace sherlock {

/// Decides when the query workers yield the CPU to the continuous loop (README, "Service
/// policies": the loop keeps its rate under a flood of queries).
/// The loop reports every period whether it kept it. From the first period it overran the
/// workers yield (QueryService then answers on its SCHED_IDLE workers only, so the loop's threads
/// take the CPU they want and the queries get the rest); they stop yielding after
/// `calm_periods` periods in a row on time. A loop that overruns again within `calm_periods` of
/// such a release doubles the calm it needs next time (up to kMaxBackoff times): under a lasting
/// flood the loop loses one period per release, and releases grow rare.
/// Thread-safety: ReportPeriod() from one thread at a time (the loop's); the rest from any.
class LoopShare {
 public:
  static constexpr int kDefaultCalmPeriods = 30;  // 3 s at the default 10 Hz
  static constexpr int kMaxBackoff = 64;

  /// REQUIRES: calm_periods >= 1.
  explicit LoopShare(int calm_periods = kDefaultCalmPeriods);

  /// `kept`: the period's iteration ended within its period.
  void ReportPeriod(bool kept);
  /// Whether the query workers yield now.
  bool yielding() const { return yielding_.load(std::memory_order_relaxed); }
  /// How many times yielding began.
  uint64_t engagements() const { return engagements_.load(std::memory_order_relaxed); }
  /// Periods on time in a row that end the current (or next) yielding.
  int calm_periods_needed() const { return calm_needed_.load(std::memory_order_relaxed); }

 private:
  const int base_calm_;
  int calm_in_row_ = 0;
  int since_release_ = -1;  // periods since yielding last ended; -1: it never did
  std::atomic<int> calm_needed_;
  std::atomic<bool> yielding_{false};
  std::atomic<uint64_t> engagements_{0};
};

}  // namespace sherlock
