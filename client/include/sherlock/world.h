#pragma once

/// The world state sherlockd believes in, as the client library reads it: one WorldObject per
/// believed object. Standard C++ only.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sherlock/types.h"

namespace sherlock::client {

/// One believed object. `id` is its stable `#uid`; `slot` is the wire key, reused by a later
/// object once this one is gone (never identify objects by it).
struct WorldObject {
  std::string id;
  std::uint32_t slot = 0;
  bool present = true;  // false: still believed, but not seen where it should have been
  std::string class_name;
  double confidence = 0.0;
  std::optional<Pose> pose_world;
  std::uint64_t last_seen_ns = 0;       // stamp of the latest frame that saw it
  std::vector<Annotation> annotations;  // color, shape, size, width, ..., location

  /// The value of annotation `name` ("color"), or nullopt.
  std::optional<std::string> Value(const std::string& name) const;
};

/// A change of the world, as WatchWorld() reports it. The world as it stands when the watch
/// starts arrives first, as kAdded changes.
struct WorldChange {
  enum class Kind { kAdded, kUpdated, kRemoved };
  Kind kind = Kind::kAdded;
  WorldObject object;  // for kRemoved: the object as last seen
};

/// The name of a change kind: "added", "updated", "removed".
const char* KindName(WorldChange::Kind kind);

}  // namespace sherlock::client
