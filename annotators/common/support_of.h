#pragma once

#include "engine/cas/annotations.h"
#include "engine/cas/hypothesis.h"

namespace sherlock {

/// The support a hypothesis stands on: its Cluster's support index when it has one, else the
/// largest support; null when the frame has none.
inline const SupportPlane* SupportOf(const Hypothesis& hyp, const SupportPlanes& planes) {
  if (planes.planes.empty()) return nullptr;
  if (const Cluster* cluster = hyp.Get<Cluster>()) {
    if (cluster->support_index >= 0 &&
        cluster->support_index < static_cast<int>(planes.planes.size())) {
      return &planes.planes[cluster->support_index];
    }
  }
  return &planes.planes.front();
}

}  // namespace sherlock
