#pragma once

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

}  // namespace sherlock
