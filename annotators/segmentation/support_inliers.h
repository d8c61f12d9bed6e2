#pragma once

#include <cstdint>
#include <vector>

namespace sherlock {

/// Whether more than half of `pixels` (indices into the organized frame) are inliers of a support
/// other than `support`: the part is that support's surface, not an object standing on `support`.
/// The right end of a shelf floor, cut off from the rest of the floor's candidates by the products
/// and separators on it, had stood as an object 40 cm tall on the floor beneath (its pixels lie
/// within the hull of the floor below, under OrganizedClusters' max_height_m). `inlier_of` holds,
/// per pixel, the index of the support it is an inlier of (-1 for none).
/// Thread-safety: pure function of its input. REQUIRES: every pixel indexes `inlier_of`.
bool MostlyOnAnotherSupport(const std::vector<int32_t>& pixels, int support,
                            const std::vector<int8_t>& inlier_of);

}  // namespace sherlock
