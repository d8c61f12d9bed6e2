#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"
#include "engine/frame/image.h"

namespace sherlock {

/// One connected part of the cluster extraction, before it becomes a hypothesis.
struct ClusterPart {
  std::vector<int32_t> pixels;  // indices into the organized frame (any order)
  int support = -1;             // index into the planes view
  Eigen::Vector3f centroid_C = Eigen::Vector3f::Zero();
  float top_height_m = 0.f;                                  // highest point above the support
  float bottom_height_m = 0.f;                               // lowest point above the support
  Eigen::Vector2f footprint_uv_m = Eigen::Vector2f::Zero();  // centroid in support coordinates
  float footprint_radius_m = 0.f;  // RMS distance of the points from it, in the support plane
  Eigen::Vector3f mean_rgb = Eigen::Vector3f::Zero();  // 0..255
  int row_min = 0, row_max = -1;
  std::vector<int> min_x, max_x;  // per row from row_min, -1 when the row is empty
};

/// Fills centroid, top height, mean colour and the per-row extent of `part` from its pixels.
/// `rgb` may be null (then the mean colour stays zero).
void ComputePartStats(const OrganizedCloud& cloud, const RgbImage* rgb,
                      const std::vector<SupportPlane>& planes, ClusterPart& part);

/// Joins parts of one object that a nearer occluder splits left from right: on enough rows of
/// their overlap, the pixels between them are (nearly) all in front of both, the edges either side
/// have similar depth, and the parts agree in top height and mean colour. A joined part keeps the
/// union of the pixels; the absorbed one is left empty. Parts of any size take part, so that two
/// halves each below `min_points` can make one object. Thread-safety: pure function of its input.
void MergeOccludedParts(const OrganizedCloud& cloud, size_t min_points,
                        std::vector<ClusterPart>& parts);

/// Joins parts that touch along a concave crease (depth-continuous neighbours with different
/// parts) when they are one object cut by its own concavity — the inside of a bowl or mug against
/// its outside: their chromaticities agree (and, for parts of a product's width, their footprints
/// nearly share a centre, which two bottles touching one behind the other in a row do not), or one
/// of them is a fragment smaller than
/// `fragment_points` sharing a long boundary that widens the other's footprint (RMS radius) by at
/// most 1 cm (a shelf's separator running past a can does not). Stacked boxes of different print
/// stay apart, and so does a part standing on another of its colour (a white bowl on a white
/// plate). A joined part takes the union's footprint (centre and RMS radius) and height range.
/// `part_of_pixel` gives each pixel's index into `parts` (-1 for none) and is kept up to date.
void MergeCreaseFragments(const OrganizedCloud& cloud, float depth_jump_1m_m,
                          size_t fragment_points, std::vector<int32_t>& part_of_pixel,
                          std::vector<ClusterPart>& parts);

/// Joins parts whose footprints on the support nearly share a centre (closer than 1.5 times the
/// sum of their RMS radii), whose tops agree within 2 cm and whose height ranges overlap by
/// `vertical_overlap_m`: the inside of a bowl or mug and its outside, cut by the depth jump at the
/// rim. A stacked box starts where the box below it ends, so it stays apart; the narrower part's
/// image columns must lie mostly within the wider one's (an inside seen through its opening), so
/// two products side by side with level tops stay apart too.
void MergeSharedFootprints(const OrganizedCloud& cloud, float vertical_overlap_m,
                           std::vector<ClusterPart>& parts);

/// Joins each fragment smaller than `fragment_points`, smallest first, to the nearest larger part
/// on its support
/// whose footprint centre is within twice that part's RMS radius plus 5 cm and whose height range
/// covers most of the fragment's, and whose chromaticity agrees: a mug's handle, cut off by the
/// depth jump through it, but not a cup beside a plate. A fragment below a quarter of
/// `fragment_points` may differ more in chromaticity, but not as far as a shelf's grey separator
/// from the red can beside it. A fragment that crowns the part (begins at its top or up to 2 cm
/// below it, on its shoulder, narrower but no narrower than a quarter of it, centred over its
/// footprint: a bottle's neck and cap above the depth jump at its shoulder) joins it whatever its
/// height range and colour. Any other fragment joins a part of a product's width (footprint RMS
/// radius below 5 cm) only when it is seen as a piece of it, judged against the part as it was
/// before this step: not beside it (its image columns less than half within the part's) and seen
/// past a nearer surface of something else on half of its rows, the can of a deeper shelf facing
/// seen between its own front can and the can, and not more than half of it over 1 cm beyond the
/// part's farthest point, the tops of the cans behind a can in its row. A cup's inside (within its
/// columns, nearer than its rim's back) and a mug's handle (beside it in the open) still join.
void AbsorbNearbyFragments(const OrganizedCloud& cloud, size_t fragment_points,
                           std::vector<ClusterPart>& parts);

}  // namespace sherlock
