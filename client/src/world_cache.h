#pragma once

// The client's copy of the world topic: takes WorldObject samples (and disposals) from a reader
// and keeps the objects by slot, reporting each change.

#include <dds/dds.h>

#include <functional>
#include <map>
#include <vector>

#include "sherlock/world.h"

namespace sherlock::client::internal {

/// Thread-safety: one thread calls Drain().
class WorldCache {
 public:
  /// Takes every sample waiting in `reader`; calls `on_change` (if set) for each change.
  /// Returns false when the reader is gone.
  bool Drain(dds_entity_t reader, const std::function<void(const WorldChange&)>& on_change);

  /// True once the header has arrived and every object it counts is here: the world as the
  /// daemon published it up to the header's version.
  bool complete() const;
  /// The objects, ordered by id (obj-2 before obj-10).
  std::vector<WorldObject> Objects() const;

 private:
  std::map<uint32_t, WorldObject> by_slot_;
  std::map<dds_instance_handle_t, uint32_t> slot_of_instance_;
  bool have_header_ = false;
  uint32_t world_size_ = 0;
};

}  // namespace sherlock::client::internal
