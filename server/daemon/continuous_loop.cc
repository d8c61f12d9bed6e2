#include "server/daemon/continuous_loop.h"

#include <pthread.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <utility>

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kWindow = 32;
// One warning per this many incomplete frames: a disabled annotator makes one every period.
constexpr uint64_t kWarnEveryIncomplete = 50;
// An annotator that overruns its budget on this many frames in a row is disabled: one slow
// frame is tolerated, a persistently slow annotator must not cost the loop its rate.
constexpr int kDisableAfterOverruns = 5;
// Tried again after 10 s (then 20, 40, ... up to 320 s): a load spike must not blind the loop for
// good (seen: OrganizedClusters disabled under a sanitized build, the believed objects gone).
constexpr std::chrono::milliseconds kRetryDisabledAfter{10000};

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

ContinuousLoop::ContinuousLoop(std::unique_ptr<FrameSource> source, const Pipeline& pipeline,
                               Executor& executor, double rate_hz, int annotator_timeout_ms,
                               CasConsumer consumer)
    : source_(std::move(source)),
      pipeline_(pipeline),
      executor_(executor),
      rate_hz_(rate_hz),
      annotator_timeout_ms_(annotator_timeout_ms),
      consumer_(std::move(consumer)) {
  stats_.target_rate_hz = rate_hz;
}

ContinuousLoop::~ContinuousLoop() { Stop(); }

void ContinuousLoop::Start() {
  thread_ = std::jthread([this](const std::stop_token& stop) { Run(stop); });
}

void ContinuousLoop::Stop() {
  if (thread_.joinable()) {
    thread_.request_stop();
    thread_.join();
  }
}

void ContinuousLoop::SetPipeline(std::shared_ptr<const Pipeline> pipeline) {
  std::lock_guard lock(mu_);
  override_ = std::move(pipeline);
}

std::shared_ptr<const Cas> ContinuousLoop::latest() const {
  std::lock_guard lock(mu_);
  return latest_;
}

LoopStats ContinuousLoop::stats() const {
  std::lock_guard lock(mu_);
  LoopStats s = stats_;
  for (const auto& [name, v] : recent_ms_) s.median_ms[name] = Median(v);
  s.disabled_annotators = executor_.Disabled();
  if (latest_ != nullptr) {
    s.latest_frame_age_s = static_cast<double>(NowNs() - latest_->frame().stamp_ns) * 1e-9;
    // The stamp is the sensor's (a recording's, a scene's): staleness is judged on our clock.
    s.since_latest_frame_s = std::chrono::duration<double>(Clock::now() - latest_at_).count();
  }
  // Starts over the last 3 s: (n - 1) intervals between the first and the newest start, or up to
  // now when the loop has stalled for more than two periods (so a stuck loop reads as slow).
  const auto now = Clock::now();
  std::vector<Clock::time_point> window;
  for (const auto& t : recent_starts_) {
    if (now - t < std::chrono::seconds(3)) window.push_back(t);
  }
  if (window.size() >= 2) {
    const std::chrono::duration<double> period(1.0 / rate_hz_);
    const auto end = (now - window.back() > 2 * period) ? now : window.back();
    const double span_s = std::chrono::duration<double>(end - window.front()).count();
    s.achieved_rate_hz = span_s > 0 ? static_cast<double>(window.size() - 1) / span_s : 0.0;
  }
  return s;
}

LoopFreshness ContinuousLoop::freshness() const {
  std::lock_guard lock(mu_);
  LoopFreshness f;
  f.source_state = stats_.source_state;
  if (latest_ != nullptr) {
    f.since_latest_frame_s = std::chrono::duration<double>(Clock::now() - latest_at_).count();
  }
  return f;
}

void ContinuousLoop::Iterate(const std::stop_token& stop) {
  auto next = source_->Next();
  if (!next.ok()) {
    std::lock_guard lock(mu_);
    // Unavailable is a live source without a new frame (a stalled sensor): its message is the
    // state ("stalled: no frame for 3.1 s").
    const StatusCode code = next.status().code();
    stats_.source_state = code == StatusCode::kOutOfRange    ? "ended"
                          : code == StatusCode::kUnavailable ? next.status().message()
                                                             : "error: " + next.status().message();
    return;
  }
  auto cas = std::make_shared<Cas>(*next);
  ExecutionOptions options;
  options.step_timeout = std::chrono::milliseconds(annotator_timeout_ms_);
  options.frame_deadline =
      Clock::now() +
      std::chrono::milliseconds(static_cast<int>(std::max(1000.0, 4000.0 / rate_hz_)));
  options.stop = stop;
  options.disable_after_overruns = kDisableAfterOverruns;
  options.retry_disabled_after = kRetryDisabledAfter;
  std::shared_ptr<const Pipeline> scan;
  {
    std::lock_guard lock(mu_);
    scan = override_;
  }
  const FrameReport report = executor_.Run(scan ? *scan : pipeline_, *cas, options);
  // A frame cut short by shutdown lacks the annotators that were told to stop: handed on, it
  // would read as a world without its objects (the belief state would mark them disappeared).
  if (stop.stop_requested()) return;
  // Likewise a frame whose hypotheses are incomplete (an overrun or disabled cluster extractor):
  // not evidence that the objects are gone, so the belief state and the queries keep the frame
  // before it. Its timings still count: they show which annotator is too slow.
  const bool complete = report.hypotheses.ok();
  std::shared_ptr<const Cas> done = std::move(cas);
  if (complete && consumer_) consumer_(done, report);
  // The Cas this frame replaces is freed after mu_ is let go (declared before the lock): its
  // megabytes of views must not hold up the queries that read freshness() under mu_.
  std::shared_ptr<const Cas> replaced;
  std::lock_guard lock(mu_);
  stats_.source_state = "running";
  for (const auto& s : report.steps) {
    auto& v = recent_ms_[s.annotator];
    v.push_back(s.duration_ms);
    if (v.size() > kWindow) v.erase(v.begin());
  }
  if (!complete) {
    if (stats_.frames_incomplete++ % kWarnEveryIncomplete == 0) {
      std::fprintf(stderr,
                   "warning: frame kept from the belief state, its hypotheses are incomplete (%s); "
                   "%llu such frames so far\n",
                   report.hypotheses.message().c_str(),
                   static_cast<unsigned long long>(stats_.frames_incomplete));
    }
    return;
  }
  replaced = std::exchange(latest_, std::move(done));
  latest_at_ = Clock::now();
  ++stats_.frames;
}

void ContinuousLoop::Run(const std::stop_token& stop) {
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz_));
  pthread_setname_np(pthread_self(), "sh-loop");
  auto tick = Clock::now();
  std::mutex sleep_mu;
  std::condition_variable_any sleep_cv;
  while (!stop.stop_requested()) {
    {
      std::lock_guard lock(mu_);
      recent_starts_.push_back(Clock::now());
      while (recent_starts_.size() > 200) recent_starts_.erase(recent_starts_.begin());
    }
    Iterate(stop);
    {
      std::lock_guard lock(mu_);
      ++stats_.iterations;
    }
    const auto now = Clock::now();
    const double used_periods =
        std::chrono::duration<double>(now - tick) / std::chrono::duration<double>(period);
    tick += period;
    if (now > tick) {  // overran: skip the missed periods instead of running them late
      const auto missed = (now - tick) / period + 1;
      tick += missed * period;
      std::lock_guard lock(mu_);
      stats_.skipped += static_cast<uint64_t>(missed);
    }
    if (period_observer_) period_observer_(used_periods);
    std::unique_lock lock(sleep_mu);
    sleep_cv.wait_until(lock, stop, tick, [] { return false; });
  }
}

}  // namespace sherlock
