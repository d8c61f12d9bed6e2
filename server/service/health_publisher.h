#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {

/// Daemon health as the Status topic carries it.
struct HealthReport {
  double loop_rate_hz = 0;
  double target_rate_hz = 0;
  uint64_t frames_skipped = 0;
  uint64_t queue_depth = 0;
  std::string source_state;
  double latest_frame_age_s = -1;
  std::map<std::string, double> median_ms;       // per annotator
  uint64_t frames_incomplete = 0;                // kept from the belief state: hypotheses cut short
  std::vector<std::string> disabled_annotators;  // overran their budget; waiting for a retry
  bool queries_yield_to_loop = false;            // LoopShare: the loop is late under a flood
  uint64_t loop_share_engagements = 0;           // times the workers began to yield
};

/// Publishes a HealthReport on the Status topic (transient-local: a late `sherlock status` sees
/// the latest) every `period_ms`, from a thread of its own, until destroyed.
class HealthPublisher {
 public:
  static Result<std::unique_ptr<HealthPublisher>> Create(int participant,
                                                         std::function<HealthReport()> report,
                                                         int period_ms = 1000);
  ~HealthPublisher();

 private:
  struct Impl;
  explicit HealthPublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock
