#include "server/daemon/plan_cache.h"

namespace sherlock {

PlanCache::PlanCache(size_t capacity) : capacity_(capacity) {}

std::string PlanCache::Key(const std::string& query_text, const std::string& belief_key) {
  // A NUL cannot be in a query's text (the wire's string ends there), so no two pairs meet.
  std::string key;
  key.reserve(query_text.size() + 1 + belief_key.size());
  key += query_text;
  key += '\0';
  key += belief_key;
  return key;
}

PlanCache::Entry PlanCache::GetOrPlan(const std::string& key,
                                      const std::function<Result<kb::Plan>()>& plan) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = by_key_.find(key); it != by_key_.end()) {
      lru_.splice(lru_.begin(), lru_, it->second);
      ++hits_;
      return it->second->second;
    }
    ++misses_;
  }
  auto made = std::make_shared<const Result<kb::Plan>>(plan());
  if (capacity_ == 0) return made;
  std::lock_guard<std::mutex> lock(mutex_);
  if (const auto it = by_key_.find(key); it != by_key_.end()) return it->second->second;
  lru_.emplace_front(key, made);
  by_key_.emplace(key, lru_.begin());
  while (lru_.size() > capacity_) {
    by_key_.erase(lru_.back().first);
    lru_.pop_back();
  }
  return made;
}

void PlanCache::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  lru_.clear();
  by_key_.clear();
}

size_t PlanCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lru_.size();
}

uint64_t PlanCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

uint64_t PlanCache::misses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return misses_;
}

}  // namespace sherlock
