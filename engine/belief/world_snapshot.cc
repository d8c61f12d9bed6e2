#include "engine/belief/world_snapshot.h"

#include <algorithm>

namespace sherlock {

std::vector<std::shared_ptr<const BeliefObject>> WorldSnapshot::Confirmed() const {
  std::vector<std::shared_ptr<const BeliefObject>> out;
  for (const auto& object : objects_) {
    if (object->confirmed) out.push_back(object);
  }
  // Numeric order of "obj-<n>" ids: shorter ids first, then lexicographic.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    if (a->id.size() != b->id.size()) return a->id.size() < b->id.size();
    return a->id < b->id;
  });
  return out;
}

std::shared_ptr<const BeliefObject> WorldSnapshot::Find(std::string_view id) const {
  for (const auto& object : objects_) {
    if (object->id == id) return object;
  }
  return nullptr;
}

int WorldSnapshot::CountConfirmed(bool include_disappeared) const {
  int count = 0;
  for (const auto& object : objects_) {
    if (object->confirmed && (include_disappeared || !object->disappeared)) ++count;
  }
  return count;
}

}  // namespace sherlock
