// Client::Count, Client::Track and Task: compound queries over the same query/answer topics.

#include <condition_variable>
#include <mutex>

#include "client/src/client_impl.h"

namespace sherlock::client {
namespace {

// Tasks run until stopped; the client-side deadline is only a backstop for a vanished daemon.
constexpr std::chrono::hours kTaskTimeout{24};

std::string TrackTarget(const std::string& target) {
  if (!target.empty() && target.front() == '(') return target;
  const std::string id = !target.empty() && target.front() == '#' ? target.substr(1) : target;
  return "(an object (id #" + id + "))";
}

}  // namespace

// Shared with the query's callback, which may outlive the Task when the daemon never answers.
struct TaskState {
  std::mutex mu;
  std::condition_variable cv;
  std::optional<QueryResult> final;  // guarded by mu
};

struct Task::Impl {
  Client* client = nullptr;
  std::string verb;
  std::uint64_t query_id = 0;
  std::shared_ptr<TaskState> state = std::make_shared<TaskState>();
};

Task::Task(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Task::~Task() {
  if (!done()) Stop();
}

std::uint64_t Task::query_id() const { return impl_->query_id; }

bool Task::done() const {
  std::lock_guard lock(impl_->state->mu);
  return impl_->state->final.has_value();
}

QueryResult Task::Stop(std::chrono::milliseconds timeout) {
  if (!done()) {
    const QueryResult stop = impl_->client->Query(
        "(" + impl_->verb + " (query-id " + std::to_string(impl_->query_id) + ") (command stop))",
        timeout);
    if (!stop.ok() && !done()) return stop;  // e.g. no daemon: say so rather than wait
  }
  TaskState& state = *impl_->state;
  std::unique_lock lock(state.mu);
  if (!state.cv.wait_for(lock, timeout, [&] { return state.final.has_value(); })) {
    QueryResult r;
    r.query_id = impl_->query_id;
    r.status_code = static_cast<int>(StatusCode::kDeadlineExceeded);
    r.status_message = "the " + impl_->verb + " did not end within " +
                       std::to_string(timeout.count()) + " ms of (command stop)";
    return r;
  }
  return *state.final;
}

QueryResult Client::Count(const std::string& description, std::chrono::milliseconds timeout) {
  return Query("(count (detect " + description + "))", timeout);
}

std::unique_ptr<Task> Client::StartTask(const std::string& verb, const std::string& target,
                                        std::function<void(const ObjectAnswer&)> on_object,
                                        std::function<void(const QueryResult&)> on_done) {
  auto impl = std::make_unique<Task::Impl>();
  impl->client = this;
  impl->verb = verb;
  std::shared_ptr<TaskState> state = impl->state;
  Task::Impl* raw = impl.get();
  auto task = std::make_unique<Task>(std::move(impl));
  raw->query_id = QueryAsync(
      "(" + verb + " " + target + " (command start))", std::move(on_object),
      [state, on_done = std::move(on_done)](const QueryResult& r) {
        if (on_done) on_done(r);
        std::lock_guard lock(state->mu);
        state->final = r;
        state->cv.notify_all();
      },
      kTaskTimeout);
  return task;
}

std::unique_ptr<Task> Client::Track(const std::string& target,
                                    std::function<void(const ObjectAnswer&)> on_update,
                                    std::function<void(const QueryResult&)> on_done) {
  return StartTask("track", TrackTarget(target), std::move(on_update), std::move(on_done));
}

std::unique_ptr<Task> Client::Scan(const std::string& description,
                                   std::function<void(const ObjectAnswer&)> on_found,
                                   std::function<void(const QueryResult&)> on_done) {
  return StartTask("scan", "(detect " + description + ")", std::move(on_found), std::move(on_done));
}

}  // namespace sherlock::client
