#include "server/service/loop_share.h"

#include <algorithm>

namespace sherlock {

LoopShare::LoopShare(int calm_periods)
    : base_calm_(std::max(1, calm_periods)), busy_since_(Clock::now()), calm_needed_(base_calm_) {}

void LoopShare::AddBusy(Clock::duration busy) {
  busy_ns_.fetch_add(std::chrono::duration_cast<std::chrono::nanoseconds>(busy).count(),
                     std::memory_order_relaxed);
}

double LoopShare::TakeBusyWorkers(Clock::time_point now) {
  const auto busy = std::chrono::nanoseconds(busy_ns_.exchange(0, std::memory_order_relaxed));
  const auto span = now - busy_since_;
  busy_since_ = now;
  if (span <= Clock::duration::zero()) return 0;
  return std::chrono::duration<double>(busy) / std::chrono::duration<double>(span);
}

void LoopShare::ReportPeriod(double used_periods, double busy_workers) {
  const bool flood = busy_workers > kFloodBusyWorkers;
  const bool kept = used_periods <= 1.0;
  if (yielding()) {
    // Calm is the loop on time with the flood over: while yielding keeps the loop on time under a
    // lasting flood, ending it would only cost the loop a period to find the flood still there.
    calm_in_row_ = kept && !flood ? calm_in_row_ + 1 : 0;
    if (calm_in_row_ >= calm_needed_.load(std::memory_order_relaxed)) {
      yielding_.store(false, std::memory_order_relaxed);
      since_release_ = 0;
    }
    return;
  }
  if (since_release_ >= 0) ++since_release_;
  if (used_periods <= kLatePeriods || !flood) return;
  // Late soon after a release: the flood that made it yield is still there.
  const bool flood_lasts = since_release_ >= 0 && since_release_ <= base_calm_;
  const int needed = flood_lasts ? std::min(calm_needed_.load(std::memory_order_relaxed) * 2,
                                            base_calm_ * kMaxBackoff)
                                 : base_calm_;
  calm_needed_.store(needed, std::memory_order_relaxed);
  calm_in_row_ = 0;
  engagements_.fetch_add(1, std::memory_order_relaxed);
  yielding_.store(true, std::memory_order_relaxed);
}

}  // namespace sherlock
