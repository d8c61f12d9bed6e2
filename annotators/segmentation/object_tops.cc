#include "annotators/segmentation/object_tops.h"

#include <algorithm>
#include <cmath>

#include "annotators/common/depth_continuity.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

constexpr float kMinStep_m = 0.02f;   // a plane this much lower is another level, not noise
constexpr float kTopShare = 0.5f;     // of the edge columns running down to a lower plane
constexpr int kMinEdgeColumns = 8;    // fewer edge columns judge nothing
constexpr int kMaxWalk_px = 400;      // an object's front face is shorter in the image
constexpr int kMaxInvalidRun_px = 2;  // missing depth bridged on the way down

}  // namespace

void DropObjectTops(const std::vector<Eigen::Vector3f>& points_C, int w,
                    const Eigen::Vector3f& up_C, float max_object_height_m,
                    std::vector<SupportPlane>& planes) {
  if (planes.size() < 2 || w <= 0 || up_C.y() > -0.5f) return;
  const int h = static_cast<int>(points_C.size()) / w;
  std::vector<int8_t> plane_of(points_C.size(), -1);
  for (size_t s = 0; s < planes.size(); ++s) {
    for (int32_t i : planes[s].inlier_pixels) plane_of[i] = static_cast<int8_t>(s);
  }
  std::vector<char> drop(planes.size(), 0);
  for (size_t s = 0; s < planes.size(); ++s) {
    // Lower planes an object on which could reach up to plane s.
    std::vector<char> lower(planes.size(), 0);
    bool any_lower = false;
    for (size_t t = 0; t < planes.size(); ++t) {
      const float rise = planes[t].HeightOf(planes[s].centroid_C);
      if (t != s && rise > kMinStep_m && rise < max_object_height_m) lower[t] = any_lower = true;
    }
    if (!any_lower) continue;
    // The lowest inlier of each column is on the plane's near (front) edge.
    std::vector<int> bottom(w, -1);
    for (int32_t i : planes[s].inlier_pixels) bottom[i % w] = std::max(bottom[i % w], i / w);
    int edges = 0, standing = 0;
    for (int x = 0; x < w; ++x) {
      if (bottom[x] < 0) continue;
      ++edges;
      const Eigen::Vector3f* last = &points_C[static_cast<size_t>(bottom[x]) * w + x];
      int invalid = 0;
      for (int y = bottom[x] + 1; y < h && y <= bottom[x] + kMaxWalk_px; ++y) {
        const size_t i = static_cast<size_t>(y) * w + x;
        if (!OrganizedCloud::Valid(points_C[i])) {
          if (++invalid > kMaxInvalidRun_px) break;
          continue;
        }
        invalid = 0;
        if (!NeighboursContinuous(*last, points_C[i])) break;
        if (plane_of[i] >= 0 && lower[plane_of[i]]) {
          ++standing;
          break;
        }
        last = &points_C[i];
      }
    }
    if (edges >= kMinEdgeColumns && standing > kTopShare * static_cast<float>(edges)) drop[s] = 1;
  }
  size_t kept = 0;
  for (size_t s = 0; s < planes.size(); ++s) {
    if (drop[s]) continue;
    if (kept != s) planes[kept] = std::move(planes[s]);
    ++kept;
  }
  planes.resize(kept);
}

}  // namespace sherlock
