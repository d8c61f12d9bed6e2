#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <stop_token>
#include <string>
#include <vector>

#include "engine/pipeline/pipeline.h"
#include "engine/pipeline/thread_pool.h"

namespace sherlock {

/// What happened to one annotator on one frame.
struct StepReport {
  std::string annotator;
  double duration_ms = 0.0;
  Status status;
  bool ran = false;  // false when it was skipped (frame deadline passed, or stopped)
};

/// What happened to one frame: a report per step, in pipeline order.
struct FrameReport {
  std::vector<StepReport> steps;
  double total_ms = 0.0;
  /// Ok when every hypothesis generator, and every step it depends on, ran to its end; otherwise
  /// the first of their failures. A frame without it holds only some of what is in view (an
  /// overrun cluster extractor leaves none): taken for the world, its objects would vanish.
  Status hypotheses;
  bool ok() const;
  /// The first failing step's status, or ok.
  Status FirstError() const;
};

struct ExecutionOptions {
  /// The whole frame must be done by then; steps not yet started are skipped. Default: none.
  std::chrono::steady_clock::time_point frame_deadline =
      std::chrono::steady_clock::time_point::max();
  /// Budget of each annotator; past it the annotator is told to stop. Default: 0, no budget.
  std::chrono::milliseconds step_timeout{0};
  /// Run independent annotators at the same time, and let an annotator share its loops with an
  /// idle worker (RunContext::ParallelFor). Default: true.
  bool parallel = true;
  /// Stops the frame from outside (daemon shutdown): running steps are told to stop.
  std::stop_token stop;
  /// An annotator told to stop on this many frames in a row is disabled: skipped from then on
  /// (this executor remembers it), with a warning on stderr. For pipelines that live as long as
  /// the executor (the continuous loop). Default: 0, never.
  int disable_after_overruns = 0;
  /// A disabled annotator is tried again on a frame this long after it was disabled: within its
  /// budget it is enabled again, past it disabled for twice as long (at most 32 times this). A
  /// load spike (a build on the robot's computer, a sanitized binary) thus costs the belief state
  /// a few seconds of that annotator, not the rest of the run. Default: 0, disabled for good.
  std::chrono::milliseconds retry_disabled_after{0};
};

/// Runs pipelines on Cas objects with a shared worker pool.
/// Thread-safety: Run() may be called from several threads at once, on distinct Cas objects.
/// An annotator that throws becomes a Status naming it; the frame keeps every other annotator's
/// results. This is the engine's one catch of exceptions.
class Executor {
 public:
  /// REQUIRES: threads >= 1. Default: two workers, so that two independent annotators can overlap.
  explicit Executor(int threads = 2);

  FrameReport Run(const Pipeline& pipeline, Cas& cas, const ExecutionOptions& options = {});

  /// Names of the annotators disabled for overrunning (see disable_after_overruns), including
  /// those waiting for their retry.
  std::vector<std::string> Disabled() const;

 private:
  struct DisabledStep {
    std::string name;
    std::chrono::steady_clock::time_point retry_at;  // max(): never
    std::chrono::milliseconds backoff{0};
  };
  // Overruns in a row, and the disabled, by annotator instance.
  void CountOverrun(const PipelineStep& step, bool overran, const ExecutionOptions& options);
  bool IsDisabled(const PipelineStep& step) const;

  mutable std::mutex overrun_mu_;
  std::map<const Annotator*, int> overruns_in_a_row_;
  std::map<const Annotator*, DisabledStep> disabled_;
  ThreadPool pool_;
};

/// "name 1.23 ms ok" lines, one per step.
std::string FormatTimings(const FrameReport& report);

}  // namespace sherlock
