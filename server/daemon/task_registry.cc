#include "server/daemon/task_registry.h"

#include <algorithm>

namespace sherlock {

Result<std::shared_ptr<RunningTask>> TaskRegistry::Begin(const std::string& client_id,
                                                         uint64_t query_id, query::Verb verb,
                                                         const std::string& target) {
  std::lock_guard lock(mu_);
  if (stopping_) return Cancelled("sherlockd is stopping");
  if (verb == query::Verb::kScan) {
    for (const auto& t : tasks_) {
      if (t->verb == query::Verb::kScan) {
        return FailedPrecondition("a scan is running already (query " +
                                  std::to_string(t->query_id) + " of client " + t->client_id +
                                  ", " + t->target +
                                  "); one scan at a time: stop it with (command stop) first");
      }
    }
  }
  if (static_cast<int>(tasks_.size()) >= max_tasks_) {
    return ResourceExhausted(std::to_string(tasks_.size()) +
                             " tasks are running, the most this daemon runs at once");
  }
  auto task = std::make_shared<RunningTask>();
  task->client_id = client_id;
  task->query_id = query_id;
  task->verb = verb;
  task->target = target;
  tasks_.push_back(task);
  return task;
}

void TaskRegistry::End(const std::shared_ptr<RunningTask>& task) {
  std::lock_guard lock(mu_);
  tasks_.erase(std::remove(tasks_.begin(), tasks_.end(), task), tasks_.end());
}

int TaskRegistry::Stop(const std::string& client_id, query::Verb verb,
                       std::optional<uint64_t> query_id, const std::string& target) {
  std::lock_guard lock(mu_);
  int n = 0;
  for (const auto& t : tasks_) {
    if (t->client_id != client_id || t->verb != verb) continue;
    if (query_id ? t->query_id == *query_id : t->target == target) {
      t->stop = true;
      ++n;
    }
  }
  return n;
}

void TaskRegistry::StopAll() {
  std::lock_guard lock(mu_);
  stopping_ = true;
  for (const auto& t : tasks_) t->stop = true;
}

}  // namespace sherlock
