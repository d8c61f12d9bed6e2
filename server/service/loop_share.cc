#include "server/service/loop_share.h"

#include <algorithm>

namespace sherlock {

LoopShare::LoopShare(int calm_periods)
    : base_calm_(std::max(1, calm_periods)), calm_needed_(base_calm_) {}

void LoopShare::ReportPeriod(bool kept) {
  if (yielding()) {
    calm_in_row_ = kept ? calm_in_row_ + 1 : 0;
    if (calm_in_row_ >= calm_needed_.load(std::memory_order_relaxed)) {
      yielding_.store(false, std::memory_order_relaxed);
      since_release_ = 0;
    }
    return;
  }
  if (since_release_ >= 0) ++since_release_;
  if (kept) return;
  // Overran soon after a release: the flood that made it yield is still there.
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
