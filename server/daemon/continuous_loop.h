#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/pipeline/executor.h"
#include "engine/sources/frame_source.h"

namespace sherlock {

/// Health of the loop, for the Status topic.
struct LoopStats {
  double target_rate_hz = 0;
  double achieved_rate_hz = 0;  // over the last few seconds
  uint64_t frames = 0;
  uint64_t iterations = 0;  // finished iterations, frames or not: the supervisor's heartbeat
  uint64_t skipped = 0;     // periods missed because an iteration overran
  uint64_t frames_incomplete =
      0;  // kept from the belief state: hypotheses cut short (not in frames)
  std::string source_state = "starting";  // "running", "ended", "stalled: ...", or an error
  double latest_frame_age_s = -1;         // since the latest processed frame's stamp; -1: none
  double since_latest_frame_s = -1;       // since the loop finished its latest frame (steady clock)
  std::map<std::string, double> median_ms;       // per annotator, over the last 32 frames
  std::vector<std::string> disabled_annotators;  // for overrunning on 5 frames in a row
};

/// What an answer's freshness needs of LoopStats, without its per-annotator medians (asked by every
/// query: stats() cost a query about as much as matching did).
struct LoopFreshness {
  std::string source_state;
  double since_latest_frame_s = -1;  // as LoopStats
};

/// Called on the loop thread after each frame with the analysed Cas.
using CasConsumer = std::function<void(const std::shared_ptr<const Cas>&, const FrameReport&)>;
/// Called on the loop thread after each iteration with the time from its scheduled start to its
/// end, in periods (above 1: it overran its period).
using PeriodObserver = std::function<void(double used_periods)>;

/// Runs the continuous pipeline on frames from a source at a fixed rate, on a thread of its own.
/// Policy: an iteration that overruns its period does not queue the missed periods; the next one
/// starts at the next period boundary and the missed ones are counted as skipped.
/// Thread-safety: latest() and stats() may be called from any thread.
class ContinuousLoop {
 public:
  ContinuousLoop(std::unique_ptr<FrameSource> source, const Pipeline& pipeline, Executor& executor,
                 double rate_hz, int annotator_timeout_ms, CasConsumer consumer);
  ~ContinuousLoop();  // stops and joins

  /// REQUIRES: before Start().
  void SetPeriodObserver(PeriodObserver observer) { period_observer_ = std::move(observer); }
  void Start();
  void Stop();

  /// Runs `pipeline` instead of the loop's own from the next frame on (a scan); null goes back
  /// to the loop's own. The loop keeps `pipeline` alive while it runs it.
  void SetPipeline(std::shared_ptr<const Pipeline> pipeline);

  /// The latest analysed Cas (null before the first frame).
  std::shared_ptr<const Cas> latest() const;
  LoopStats stats() const;
  LoopFreshness freshness() const;

 private:
  void Run(const std::stop_token& stop);
  void Iterate(const std::stop_token& stop);

  std::unique_ptr<FrameSource> source_;
  const Pipeline& pipeline_;
  Executor& executor_;
  double rate_hz_;
  int annotator_timeout_ms_;
  CasConsumer consumer_;
  PeriodObserver period_observer_;

  mutable std::mutex mu_;
  std::shared_ptr<const Cas> latest_;
  std::chrono::steady_clock::time_point latest_at_;  // when latest_ was finished
  std::shared_ptr<const Pipeline> override_;         // guarded by mu_
  LoopStats stats_;
  std::map<std::string, std::vector<double>> recent_ms_;
  std::vector<std::chrono::steady_clock::time_point> recent_starts_;
  std::jthread thread_;
};

}  // namespace sherlock
