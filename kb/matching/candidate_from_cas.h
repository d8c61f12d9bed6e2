#pragma once

#include <vector>

#include "engine/cas/cas.h"
#include "kb/matching/candidate_object.h"

namespace sherlock::kb {

/// The hypotheses of `cas` as candidate objects, ids "h<hypothesis id>": SemanticColor shares
/// as color, Shape scores as shape, SemanticSize scores as size, Classification as the class,
/// Geometry's box as width/depth/height (m) and volume (m^3), Pose in the world (through the
/// frame's camera pose when the annotator gave none), Location as the region.
/// Thread-safety: reads `cas` only.
std::vector<CandidateObject> CandidatesFromCas(const Cas& cas);

}  // namespace sherlock::kb
