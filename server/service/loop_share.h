#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

namespace sherlock {

/// Decides when the query workers yield the CPU to the continuous loop (README, "Service
/// policies": the loop keeps its rate under a flood of queries).
/// The loop reports every period how much of it the iteration used, and the query workers how
/// long they were busy. When the loop used more than kLatePeriods of a period (so before most
/// overruns) in which the queries kept more than kFloodBusyWorkers workers busy on average (a
/// flood: one client asking query after query never keeps more than one busy), the workers yield:
/// QueryService then answers on its SCHED_IDLE workers only, so that the loop's threads take the
/// CPU they want and the queries get the rest. A loop late for another reason (other processes'
/// load) is not yielded to: that would only slow the answers. The workers stop yielding after
/// `calm_periods` periods in a row within their period and without a flood; a flood that makes the
/// loop overrun again within `calm_periods` of such a release (floods in bursts) doubles the calm
/// it needs next time (up to kMaxBackoff times). Thread-safety: ReportPeriod() and
/// TakeBusyWorkers() from one thread at a time (the loop's); AddBusy() and the accessors from any.
class LoopShare {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr int kDefaultCalmPeriods = 30;  // 3 s at the default 10 Hz
  static constexpr int kMaxBackoff = 64;
  static constexpr double kFloodBusyWorkers = 1.0;
  static constexpr double kLatePeriods = 0.9;

  /// REQUIRES: calm_periods >= 1.
  explicit LoopShare(int calm_periods = kDefaultCalmPeriods);

  /// A query worker spent `busy` answering one query.
  void AddBusy(Clock::duration busy);
  /// The workers kept busy on average since the previous call (or construction), up to `now`.
  double TakeBusyWorkers(Clock::time_point now);
  /// `used_periods`: the iteration's time from its scheduled start to its end, in periods (above
  /// 1 it overran); `busy_workers`: the query workers kept busy on average meanwhile
  /// (TakeBusyWorkers).
  void ReportPeriod(double used_periods, double busy_workers);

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
  Clock::time_point busy_since_;
  std::atomic<int64_t> busy_ns_{0};
  std::atomic<int> calm_needed_;
  std::atomic<bool> yielding_{false};
  std::atomic<uint64_t> engagements_{0};
};

}  // namespace sherlock
