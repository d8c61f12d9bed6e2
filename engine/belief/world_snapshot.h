#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "engine/belief/belief_object.h"

namespace sherlock {

/// An immutable view of the belief state at one moment. Query threads hold it as
/// std::shared_ptr<const WorldSnapshot> while the loop thread goes on updating the belief state:
/// objects are shared with the live state (copy-on-write), so taking one costs a pointer copy per
/// object and no object is ever copied. Thread-safety: immutable, safe to read from any thread.
class WorldSnapshot {
 public:
  WorldSnapshot() = default;
  WorldSnapshot(std::vector<std::shared_ptr<const BeliefObject>> objects, uint64_t version,
                int64_t stamp_ns)
      : objects_(std::move(objects)), version_(version), stamp_ns_(stamp_ns) {}

  /// Every object, tentative ones included, in no particular order.
  const std::vector<std::shared_ptr<const BeliefObject>>& objects() const { return objects_; }
  /// The confirmed objects (the ones to publish and answer from), ordered by id.
  std::vector<std::shared_ptr<const BeliefObject>> Confirmed() const;
  /// The object with `id`, or null.
  std::shared_ptr<const BeliefObject> Find(std::string_view id) const;
  /// Number of confirmed objects; `include_disappeared` false leaves out the disappeared ones.
  int CountConfirmed(bool include_disappeared = true) const;

  /// Increases with every update of the belief state.
  uint64_t version() const { return version_; }
  /// Stamp of the last frame that updated the belief state (ns).
  int64_t stamp_ns() const { return stamp_ns_; }

 private:
  std::vector<std::shared_ptr<const BeliefObject>> objects_;
  uint64_t version_ = 0;
  int64_t stamp_ns_ = 0;
};

}  // namespace sherlock
