#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "server/service/query_handler.h"

namespace sherlock {

/// One believed object as the world-state topic carries it.
struct WorldObjectData {
  AnswerObjectData object;  // id, class, confidence, pose, annotations (inspected unused)
  bool present = true;      // false: believed, but not seen where it should be (disappeared)
  int64_t last_seen_ns = 0;
};

/// Publishes the belief state on the world topic (transient-local, keyed by slot), so that a late
/// subscriber sees the current world. Each object keeps its slot while it is believed; the slot
/// of an object that is gone is disposed and reused by the next new object, so the number of key
/// values ever written stays bounded by the largest world (the per-key leak of DDS-NOTES.md).
/// An object is rewritten only when what a reader sees changed (pose by more than 5 mm, class,
/// words, presence) or its last_seen is more than a second old, not on every frame.
/// Slot 0 is the header, rewritten after every change (idl/sherlock.idl).
/// Thread-safety: Publish() from one thread (the continuous loop's).
class WorldPublisher {
 public:
  static Result<std::unique_ptr<WorldPublisher>> Create(int participant);
  ~WorldPublisher();

  /// Makes the published world equal `objects` (ids unique). `version` increases with the
  /// belief state's. Errors name the DDS call that failed.
  Status Publish(const std::vector<WorldObjectData>& objects, uint64_t version);

  /// Slot of each published object id (for tests and logs).
  std::map<std::string, uint32_t> slots() const;
  uint64_t samples_written() const { return samples_written_; }

 private:
  struct Impl;
  explicit WorldPublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  uint64_t samples_written_ = 0;
};

}  // namespace sherlock
