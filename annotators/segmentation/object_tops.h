#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/cas/annotations.h"

namespace sherlock {

/// Removes from `planes` the ones that are the tops of objects standing on a lower plane of the
/// list: a row of cereal boxes on a shelf floor, a large box on a table. Their tops are level and
/// can be larger than a support's smallest area, but below their front edge the camera sees the
/// objects' front faces run down, depth continuous, to the support they stand on; below a table's
/// or a shelf floor's edge the surface ends in a depth jump (or the image ends, or drawer fronts
/// run down further than any object is tall).
///
/// `points_C` is the organized cloud (width `w`); `up_C` world up in the camera frame. Only
/// cameras held roughly upright are judged (image +y about down); otherwise nothing is removed.
void DropObjectTops(const std::vector<Eigen::Vector3f>& points_C, int w,
                    const Eigen::Vector3f& up_C, float max_object_height_m,
                    std::vector<SupportPlane>& planes);

}  // namespace sherlock
