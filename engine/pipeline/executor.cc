#include "engine/pipeline/executor.h"

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>

namespace sherlock {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Shared between the calling thread (which schedules and watches deadlines) and the workers.
struct RunState {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<int> waiting_on;  // unfinished dependencies per step
  std::vector<std::vector<int>> dependents;
  std::vector<std::optional<Clock::time_point>> running_deadline;  // set while running
  std::vector<std::unique_ptr<std::stop_source>> stops;
  std::vector<bool> told_to_stop;
  int finished = 0;
  int in_flight = 0;
  std::vector<int> ready;  // steps whose dependencies are done, not yet started
};

Status RunOne(const PipelineStep& step, Cas& cas, const RunContext& context) {
  try {
    return step.annotator->Process(cas, context);
  } catch (const std::exception& e) {
    return Internal("annotator '" + step.descriptor->name + "' threw: " + e.what());
  } catch (...) {
    return Internal("annotator '" + step.descriptor->name + "' threw a non-standard exception");
  }
}

// The first failure among the hypothesis generators and the steps they depend on, transitively.
Status HypothesesStatus(const std::vector<PipelineStep>& steps, const FrameReport& report) {
  std::vector<bool> needed(steps.size(), false);
  for (size_t i = steps.size(); i-- > 0;) {  // dependencies are earlier steps
    if (steps[i].descriptor->kind != AnnotatorKind::kAnnotator) needed[i] = true;
    if (!needed[i]) continue;
    for (int d : steps[i].depends_on) needed[d] = true;
  }
  for (size_t i = 0; i < steps.size(); ++i) {
    if (needed[i] && !report.steps[i].status.ok()) return report.steps[i].status;
  }
  return Status::Ok();
}

}  // namespace

bool FrameReport::ok() const { return FirstError().ok(); }

Status FrameReport::FirstError() const {
  for (const auto& s : steps) {
    if (!s.status.ok()) return s.status;
  }
  return Status::Ok();
}

Executor::Executor(int threads) : pool_(threads < 1 ? 1 : threads) {}

FrameReport Executor::Run(const Pipeline& pipeline, Cas& cas, const ExecutionOptions& options) {
  const Clock::time_point frame_start = Clock::now();
  const auto& steps = pipeline.steps();
  const int n = static_cast<int>(steps.size());
  FrameReport report;
  report.steps.resize(n);
  auto state = std::make_shared<RunState>();
  state->waiting_on.resize(n);
  state->dependents.resize(n);
  state->running_deadline.resize(n);
  state->told_to_stop.resize(n, false);
  for (int i = 0; i < n; ++i) {
    report.steps[i].annotator = steps[i].descriptor->name;
    state->stops.push_back(std::make_unique<std::stop_source>());
    if (!options.parallel) {
      // Sequential: each step waits for the one before it.
      state->waiting_on[i] = i > 0 ? 1 : 0;
      if (i > 0) state->dependents[i - 1].push_back(i);
    } else {
      state->waiting_on[i] = static_cast<int>(steps[i].depends_on.size());
      for (int d : steps[i].depends_on) state->dependents[d].push_back(i);
    }
    if (state->waiting_on[i] == 0) state->ready.push_back(i);
  }

  std::unique_lock lock(state->mu);
  auto start_ready = [&]() {
    // Called with the lock held. Starts every ready step, in pipeline order.
    while (!state->ready.empty()) {
      std::vector<int> batch = std::move(state->ready);
      state->ready.clear();
      std::sort(batch.begin(), batch.end());
      for (int i : batch) {
        StepReport& r = report.steps[i];
        if (options.disable_after_overruns > 0 && IsDisabled(steps[i])) {
          r.status = FailedPrecondition("annotator '" + r.annotator +
                                        "' not run: disabled after overrunning its deadline on " +
                                        std::to_string(options.disable_after_overruns) +
                                        " frames in a row");
          ++state->finished;
          for (int d : state->dependents[i]) {
            if (--state->waiting_on[d] == 0) state->ready.push_back(d);
          }
          continue;
        }
        const bool late = Clock::now() >= options.frame_deadline;
        if (late || options.stop.stop_requested()) {
          r.status = late ? DeadlineExceeded("annotator '" + r.annotator +
                                             "' not run: the frame's deadline had passed")
                          : Cancelled("annotator '" + r.annotator + "' not run: stopped");
          ++state->finished;
          for (int d : state->dependents[i]) {
            if (--state->waiting_on[d] == 0) state->ready.push_back(d);
          }
          continue;
        }
        ++state->in_flight;
        const std::stop_token token = state->stops[i]->get_token();
        const Clock::time_point frame_deadline = options.frame_deadline;
        const auto step_timeout = options.step_timeout;
        // Sequential means one core: no annotator shares its loops with the other worker.
        ThreadPool* const pool = options.parallel ? &pool_ : nullptr;
        pool_.Submit([this, state, i, token, frame_deadline, step_timeout, pool, &options, &steps,
                      &cas, &report]() {
          // An annotator's budget starts when it starts, not when it was queued for a worker.
          const Clock::time_point start = Clock::now();
          Clock::time_point deadline = frame_deadline;
          if (step_timeout.count() > 0) deadline = std::min(deadline, start + step_timeout);
          {
            std::lock_guard start_lock(state->mu);
            state->running_deadline[i] = deadline;
          }
          state->cv.notify_all();  // the watcher wakes up for the new deadline
          Status status = RunOne(steps[i], cas, RunContext{deadline, token, pool});
          const double ms = MsSince(start);
          std::lock_guard worker_lock(state->mu);
          StepReport& done = report.steps[i];
          done.ran = true;
          done.duration_ms = ms;
          if (state->told_to_stop[i]) {
            status = DeadlineExceeded(
                "annotator '" + done.annotator + "' passed its deadline and was told to stop" +
                (status.ok() ? std::string() : " (" + status.message() + ")"));
          }
          done.status = std::move(status);
          if (options.disable_after_overruns > 0) {
            CountOverrun(steps[i], state->told_to_stop[i], options);
          }
          state->running_deadline[i].reset();
          --state->in_flight;
          ++state->finished;
          for (int d : state->dependents[i]) {
            if (--state->waiting_on[d] == 0) state->ready.push_back(d);
          }
          state->cv.notify_all();
        });
      }
    }
  };

  start_ready();
  while (state->finished < n) {
    // Watch deadlines of running steps while waiting for them.
    Clock::time_point next = Clock::time_point::max();
    for (int i = 0; i < n; ++i) {
      if (state->running_deadline[i] && !state->told_to_stop[i]) {
        next = std::min(next, *state->running_deadline[i]);
      }
    }
    const Clock::time_point poll = Clock::now() + std::chrono::milliseconds(20);
    state->cv.wait_until(lock, std::min(next, poll));
    const Clock::time_point now = Clock::now();
    for (int i = 0; i < n; ++i) {
      if (state->running_deadline[i] && !state->told_to_stop[i] &&
          (now >= *state->running_deadline[i] || options.stop.stop_requested())) {
        state->told_to_stop[i] = true;
        state->stops[i]->request_stop();
      }
    }
    start_ready();
  }
  // Every step has finished; no worker touches `report` or `cas` any more.
  report.hypotheses = HypothesesStatus(steps, report);
  report.total_ms = MsSince(frame_start);
  return report;
}

void Executor::CountOverrun(const PipelineStep& step, bool overran,
                            const ExecutionOptions& options) {
  std::lock_guard lock(overrun_mu_);
  const Annotator* key = step.annotator.get();
  int& in_a_row = overruns_in_a_row_[key];
  in_a_row = overran ? in_a_row + 1 : 0;
  const std::string& name = step.descriptor->name;
  auto disabled = disabled_.find(key);
  if (disabled != disabled_.end()) {  // this run was its retry
    if (!overran) {
      disabled_.erase(disabled);
      std::fprintf(stderr, "annotator '%s' kept its deadline on retry; enabled again\n",
                   name.c_str());
      return;
    }
    DisabledStep& d = disabled->second;
    d.backoff = std::min(2 * d.backoff, 32 * options.retry_disabled_after);
    d.retry_at = Clock::now() + d.backoff;
    std::fprintf(
        stderr,
        "warning: annotator '%s' overran its deadline again on retry; disabled for %lld ms\n",
        name.c_str(), static_cast<long long>(d.backoff.count()));
    return;
  }
  if (in_a_row < options.disable_after_overruns) return;
  const bool retry = options.retry_disabled_after.count() > 0;
  disabled_[key] = {name,
                    retry ? Clock::now() + options.retry_disabled_after : Clock::time_point::max(),
                    options.retry_disabled_after};
  std::fprintf(
      stderr,
      "warning: annotator '%s' overran its deadline on %d frames in a row; disabled "
      "(the pipeline goes on without it)%s\n",
      name.c_str(), in_a_row,
      retry
          ? ("; retried in " + std::to_string(options.retry_disabled_after.count()) + " ms").c_str()
          : "");
}

bool Executor::IsDisabled(const PipelineStep& step) const {
  std::lock_guard lock(overrun_mu_);
  auto disabled = disabled_.find(step.annotator.get());
  return disabled != disabled_.end() && Clock::now() < disabled->second.retry_at;
}

std::vector<std::string> Executor::Disabled() const {
  std::lock_guard lock(overrun_mu_);
  std::vector<std::string> names;
  for (const auto& [annotator, d] : disabled_) names.push_back(d.name);
  return names;
}

std::string FormatTimings(const FrameReport& report) {
  std::string out;
  char line[256];
  for (const auto& s : report.steps) {
    std::snprintf(line, sizeof(line), "  %-32s %9.3f ms  %s\n", s.annotator.c_str(), s.duration_ms,
                  s.status.ok() ? "ok" : s.status.ToString().c_str());
    out += line;
  }
  std::snprintf(line, sizeof(line), "  %-32s %9.3f ms\n", "total", report.total_ms);
  out += line;
  return out;
}

}  // namespace sherlock
