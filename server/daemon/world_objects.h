#pragma once

#include <vector>

#include "engine/belief/world_snapshot.h"
#include "server/service/world_publisher.h"

namespace sherlock {

/// The confirmed objects of a snapshot (disappeared ones too, marked not present) in the form
/// the world topic carries: the same words, quantities and pose as a detect answer, with the
/// class confidence as the object's confidence (1 when no classifier has spoken), and what
/// inspect's experts measured of it as "inspected.<keyword>" annotations.
std::vector<WorldObjectData> WorldObjectsFromSnapshot(const WorldSnapshot& snapshot);

}  // namespace sherlock
