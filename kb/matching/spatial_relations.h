#pragma once

#include <Eigen/Core>

#include "engine/query/ast.h"
#include "kb/matching/candidate_object.h"

namespace sherlock::kb {

/// Whether `a` stands in `relation` to `b`, from their world poses and box sizes (world z up):
/// on (a's bottom within `on_tolerance_m` of b's top, a's centre over b's footprint), in (a's
/// centre inside b's box), under, near (centres closer than `near_m`), and in front of / behind
/// / left of / right of as seen from `viewer_W`. False when either pose is unknown.
/// Thread-safety: pure.
bool HoldsSpatially(query::RelationKind relation, const CandidateObject& a,
                    const CandidateObject& b, const Eigen::Vector3d& viewer_W, double near_m,
                    double on_tolerance_m);

}  // namespace sherlock::kb
