#include "annotators/segmentation/occlusion_merge.h"

#include <algorithm>
#include <cmath>

namespace sherlock {
namespace {

constexpr float kInFrontMargin_m = 0.02f;     // the occluder is at least this much nearer
constexpr float kEdgeDepthAgreement_m = 0.06f;
constexpr float kTopHeightAgreement_m = 0.04f;
constexpr float kColourAgreement = 70.f;      // Euclidean distance of mean RGB, 0..255
constexpr float kMaxGap_m = 0.3f;
constexpr double kMinRowShare = 0.4;
constexpr int kMinRows = 3;

// Share of the rows both parts cover where `left` and `right` are separated by an occluder.
bool SplitByOccluder(const OrganizedCloud& cloud, const ClusterPart& left, const ClusterPart& right) {
  const int r0 = std::max(left.row_min, right.row_min), r1 = std::min(left.row_max, right.row_max);
  const int smaller = std::min(left.row_max - left.row_min, right.row_max - right.row_min) + 1;
  if (r1 - r0 + 1 < std::max(kMinRows, smaller / 3)) return false;
  int checked = 0, split = 0;
  for (int r = r0; r <= r1; r += 2) {
    const int xa = left.max_x[r - left.row_min], xb = right.min_x[r - right.row_min];
    if (xa < 0 || xb < 0) continue;
    ++checked;
    if (xb <= xa + 1) continue;
    const Eigen::Vector3f& pa = cloud.at(xa, r);
    const Eigen::Vector3f& pb = cloud.at(xb, r);
    if (std::abs(pa.z() - pb.z()) > kEdgeDepthAgreement_m || (pa - pb).norm() > kMaxGap_m) continue;
    const float front_z = std::min(pa.z(), pb.z()) - kInFrontMargin_m;
    int front = 0, behind = 0;
    for (int x = xa + 1; x < xb; ++x) {
      const Eigen::Vector3f& p = cloud.at(x, r);
      if (!OrganizedCloud::Valid(p)) continue;
      if (p.z() < front_z) {
        ++front;
      } else {
        ++behind;
      }
    }
    if (front > 0 && behind <= front / 10) ++split;
  }
  return checked > 0 && split >= kMinRows && split >= kMinRowShare * checked;
}

}  // namespace

void ComputePartStats(const OrganizedCloud& cloud, const RgbImage* rgb,
                      const std::vector<SupportPlane>& planes, ClusterPart& part) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), colour = Eigen::Vector3d::Zero();
  float top = -1e9f;
  int row_min = cloud.height, row_max = -1;
  for (int32_t i : part.pixels) {
    row_min = std::min(row_min, i / cloud.width);
    row_max = std::max(row_max, i / cloud.width);
  }
  part.row_min = row_min;
  part.row_max = row_max;
  part.min_x.assign(std::max(0, row_max - row_min + 1), -1);
  part.max_x.assign(part.min_x.size(), -1);
  const SupportPlane* plane =
      part.support >= 0 && part.support < static_cast<int>(planes.size()) ? &planes[part.support]
                                                                          : nullptr;
  for (int32_t i : part.pixels) {
    const Eigen::Vector3f& p = cloud.points_C[i];
    sum += p.cast<double>();
    if (plane != nullptr) top = std::max(top, plane->HeightOf(p));
    if (rgb != nullptr) {
      const Rgb8& c = (*rgb)[i];
      colour += Eigen::Vector3d(c.r, c.g, c.b);
    }
    const int x = i % cloud.width, r = i / cloud.width - row_min;
    if (part.min_x[r] < 0 || x < part.min_x[r]) part.min_x[r] = x;
    part.max_x[r] = std::max(part.max_x[r], x);
  }
  const double count = std::max<double>(1.0, static_cast<double>(part.pixels.size()));
  part.centroid_C = (sum / count).cast<float>();
  part.mean_rgb = (colour / count).cast<float>();
  part.top_height_m = top;
}

void MergeOccludedParts(const OrganizedCloud& cloud, size_t min_points,
                        std::vector<ClusterPart>& parts) {
  const size_t min_part = std::max<size_t>(30, min_points / 8);
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t a = 0; a < parts.size() && !merged; ++a) {
      for (size_t b = 0; b < parts.size() && !merged; ++b) {
        ClusterPart& left = parts[a];
        ClusterPart& right = parts[b];
        if (a == b || left.pixels.size() < min_part || right.pixels.size() < min_part) continue;
        if (left.support != right.support) continue;
        // left must lie left of right: compare the mean column of the rows they share.
        if (left.centroid_C.x() / left.centroid_C.z() >= right.centroid_C.x() / right.centroid_C.z()) {
          continue;
        }
        if (std::abs(left.top_height_m - right.top_height_m) > kTopHeightAgreement_m) continue;
        if ((left.mean_rgb - right.mean_rgb).norm() > kColourAgreement) continue;
        if (!SplitByOccluder(cloud, left, right)) continue;
        const size_t na = left.pixels.size(), nb = right.pixels.size();
        left.pixels.insert(left.pixels.end(), right.pixels.begin(), right.pixels.end());
        right.pixels.clear();
        const float wa = static_cast<float>(na) / static_cast<float>(na + nb);
        left.mean_rgb = wa * left.mean_rgb + (1.f - wa) * right.mean_rgb;
        left.top_height_m = std::max(left.top_height_m, right.top_height_m);
        // Row extents and centroid from the union.
        std::vector<SupportPlane> no_planes;
        const float top = left.top_height_m;
        const Eigen::Vector3f colour = left.mean_rgb;
        const int support = left.support;
        ComputePartStats(cloud, nullptr, no_planes, left);
        left.top_height_m = top;
        left.mean_rgb = colour;
        left.support = support;
        right.row_max = -1;
        merged = true;
      }
    }
  }
}

}  // namespace sherlock
