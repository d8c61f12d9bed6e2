#pragma once

#include <optional>
#include <string>

#include "engine/base/result.h"
#include "engine/query/ast.h"

namespace sherlock::kb {

/// The region of a count query (the paper's "count product X in a facing"): (pose (x y z)) and
/// (width w) of its target. World frame, metres: the middle of the region's front (for a facing,
/// on the floor it stands on) and its width; seen from above, the square of side `width_m`
/// around (x, y).
struct CountRegion {
  double x = 0, y = 0, z = 0;
  double width_m = 0;
};

/// The region a count's target gives; nullopt when it gives neither (pose ...) nor (width ...).
/// The pose may be the paper's (x y z qx qy qz qw): its orientation is not read (the counting
/// expert takes the facing's axes from the shelf front it sees). Errors (InvalidArgument): one of
/// the two without the other, a pose that is not a list of 3 or 7 numbers, a width that is not a
/// positive length.
Result<std::optional<CountRegion>> CountRegionOf(const query::Description& target);

/// The target without the attributes a task reads itself ((id #uid), (pose ...), (width ...)):
/// what is matched or planned for.
query::Description WithoutTaskAttributes(const query::Description& target);

/// The class a description names: its type, else a (type X) or (class X) attribute; empty if
/// none.
std::string ClassNamed(const query::Description& description);

}  // namespace sherlock::kb
