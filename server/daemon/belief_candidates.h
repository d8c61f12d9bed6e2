#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "engine/belief/world_snapshot.h"
#include "kb/matching/candidate_object.h"

namespace sherlock {

/// The confirmed objects of a belief-state snapshot as the matcher's candidates: fused colour,
/// shape and size words with their posterior probabilities, the fused class, the box size as
/// width/depth/height/volume, the position as the pose, and the region. Disappeared objects
/// are left out unless `include_disappeared`.
std::vector<kb::CandidateObject> CandidatesFromSnapshot(const WorldSnapshot& snapshot,
                                                        bool include_disappeared = false);

/// A BelievedObjects view of one snapshot, for the planner's context.
class SnapshotBeliefs final : public kb::BelievedObjects {
 public:
  explicit SnapshotBeliefs(std::vector<kb::CandidateObject> objects)
      : objects_(std::move(objects)) {}
  std::vector<kb::CandidateObject> Objects() const override { return objects_; }

 private:
  std::vector<kb::CandidateObject> objects_;
};

/// The candidates (CandidatesFromSnapshot, disappeared objects left out) of the latest snapshot
/// asked for, made once per snapshot instead of once per query: remaking them was 52% of the
/// instructions of a detect answered from the belief state (callgrind, issue 8), and the belief
/// state publishes a new snapshot only once per frame.
/// Thread-safety: Of() may be called concurrently (the query workers share one).
class SnapshotCandidates {
 public:
  using Candidates = std::shared_ptr<const std::vector<kb::CandidateObject>>;
  /// REQUIRES: `snapshot` is not null.
  Candidates Of(std::shared_ptr<const WorldSnapshot> snapshot);

 private:
  std::mutex mutex_;
  // The snapshot is held so that a newer one can never be mistaken for it by its address.
  std::shared_ptr<const WorldSnapshot> snapshot_;  // guarded by mutex_
  Candidates candidates_;                          // guarded by mutex_
};

}  // namespace sherlock
