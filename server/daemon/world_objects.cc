#include "server/daemon/world_objects.h"

#include "server/daemon/answer_format.h"
#include "server/daemon/belief_candidates.h"

namespace sherlock {

std::vector<WorldObjectData> WorldObjectsFromSnapshot(const WorldSnapshot& snapshot) {
  std::vector<WorldObjectData> out;
  for (const auto& c : CandidatesFromSnapshot(snapshot, /*include_disappeared=*/true)) {
    const auto object = snapshot.Find(c.id);
    WorldObjectData d;
    d.object = ToAnswer(c, c.class_name.empty() ? 1.0 : c.class_confidence);
    if (object != nullptr) {
      for (const auto& [keyword, inspected] : object->inspected) {
        d.object.annotations.push_back(
            {"inspected." + keyword, inspected.value, inspected.confidence});
      }
    }
    d.present = object == nullptr || !object->disappeared;
    d.last_seen_ns = object == nullptr ? 0 : object->last_seen_ns;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace sherlock
