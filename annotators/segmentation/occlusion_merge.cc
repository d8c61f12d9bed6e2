#include "annotators/segmentation/occlusion_merge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "annotators/common/union_find.h"

namespace sherlock {
namespace {

constexpr float kInFrontMargin_m = 0.02f;  // the occluder is at least this much nearer
// The two edges either side of the occluder lie on one surface: on the mOSD learn scenes the joined
// halves' edges differ by 2 cm at most (mean over their rows); two cans one facing apart on a shelf
// floor, 6.6 cm one behind the other, by 4 cm and more.
constexpr float kEdgeDepthAgreement_m = 0.03f;
constexpr float kTopHeightAgreement_m = 0.04f;
constexpr float kTopHeightClose_m = 0.015f;  // tops this close need no colour agreement
constexpr float kColourAgreement = 70.f;     // Euclidean distance of mean RGB, 0..255
constexpr float kMaxGap_m = 0.3f;
constexpr double kMinRowShare = 0.4;
// Most rows where the gap between the parts shows something further away than both of them: one
// solid object there would hide it. Two products of a shelf row seen past the one in front of them
// and through the slots either side of it.
constexpr double kMaxSeeThroughShare = 0.2;
constexpr int kMinRows = 3;
constexpr float kFootprintShare = 1.5f;  // centres closer than this share of the summed radii
constexpr float kRimAgreement_m = 0.02f;
constexpr float kMaxObjectRadius_m = 0.15f;  // OrganizedClusters' max_footprint_radius_m default

// Whether, on enough of the rows both parts cover, `left` and `right` are separated by an
// occluder, and on few of them the gap between them shows what lies behind them both.
bool SplitByOccluder(const OrganizedCloud& cloud, const ClusterPart& left,
                     const ClusterPart& right) {
  const int r0 = std::max(left.row_min, right.row_min), r1 = std::min(left.row_max, right.row_max);
  const int smaller = std::min(left.row_max - left.row_min, right.row_max - right.row_min) + 1;
  if (r1 - r0 + 1 < std::max(kMinRows, smaller / 3)) return false;
  int checked = 0, split = 0, see_through = 0;
  for (int r = r0; r <= r1; r += 2) {
    const int xa = left.max_x[r - left.row_min], xb = right.min_x[r - right.row_min];
    if (xa < 0 || xb < 0) continue;
    ++checked;
    if (xb <= xa + 1) continue;
    const Eigen::Vector3f& pa = cloud.at(xa, r);
    const Eigen::Vector3f& pb = cloud.at(xb, r);
    if (std::abs(pa.z() - pb.z()) > kEdgeDepthAgreement_m || (pa - pb).norm() > kMaxGap_m) continue;
    const float front_z = std::min(pa.z(), pb.z()) - kInFrontMargin_m;
    const float beyond_z = std::max(pa.z(), pb.z()) + kInFrontMargin_m;
    int front = 0, behind = 0, beyond = 0;
    for (int x = xa + 1; x < xb; ++x) {
      const Eigen::Vector3f& p = cloud.at(x, r);
      if (!OrganizedCloud::Valid(p)) continue;
      if (p.z() < front_z) {
        ++front;
      } else {
        ++behind;
        if (p.z() > beyond_z) ++beyond;
      }
    }
    if (front > 0 && 3 * behind <= front) ++split;
    if (beyond >= 2) ++see_through;  // one pixel may be a mixed edge
  }
  return checked > 0 && split >= kMinRows && split >= kMinRowShare * checked &&
         see_through <= kMaxSeeThroughShare * checked;
}

constexpr float kChromaAgreement = 0.035f;  // normalised r, g distance of one object's parts
// Of a fragment below a quarter of the fragment size and the part it joins (there was no limit:
// grey and red differ by 0.3, magenta and white by 0.15).
constexpr float kTinyChromaAgreement = 0.1f;

Eigen::Vector2f Chroma(const Eigen::Vector3f& rgb) {
  const float sum = std::max(1.f, rgb.sum());
  return {rgb.x() / sum, rgb.y() / sum};
}

// Recomputes centroid and row extents after a merge, keeping the support-relative figures.
void RefreshPixelStats(const OrganizedCloud& cloud, ClusterPart& part) {
  const float top = part.top_height_m, bottom = part.bottom_height_m;
  const Eigen::Vector2f footprint = part.footprint_uv_m;
  const float radius = part.footprint_radius_m;
  const Eigen::Vector3f mean_rgb = part.mean_rgb;
  const int support = part.support;
  ComputePartStats(cloud, nullptr, {}, part);
  part.top_height_m = top;
  part.bottom_height_m = bottom;
  part.footprint_uv_m = footprint;
  part.footprint_radius_m = radius;
  part.mean_rgb = mean_rgb;
  part.support = support;
}

// Parts whose pixel stats (centroid, row extents) are stale after a merge. A merge step that does
// not read those stats refreshes each grown part once at its end (or just before the part itself is
// absorbed), which leaves every part as refreshing after each merge would: the stats are a
// function of the pixel list alone.
class StaleStats {
 public:
  explicit StaleStats(size_t parts) : stale_(parts, 0) {}
  void Mark(size_t p) { stale_[p] = 1; }
  void RefreshIfStale(const OrganizedCloud& cloud, std::vector<ClusterPart>& parts, size_t p) {
    if (!stale_[p]) return;
    RefreshPixelStats(cloud, parts[p]);
    stale_[p] = 0;
  }
  void RefreshAll(const OrganizedCloud& cloud, std::vector<ClusterPart>& parts) {
    for (size_t p = 0; p < parts.size(); ++p) RefreshIfStale(cloud, parts, p);
  }

 private:
  std::vector<char> stale_;
};

// `upper` stands on `lower`: it begins where `lower` ends (within kStackTolerance_m) and its
// footprint's centre is over `lower`'s. A white bowl on a white plate meets it at a crease and
// agrees in colour, yet it is another object; the inside and outside of one mug overlap in height.
constexpr float kStackTolerance_m = 0.008f;

bool StandsOn(const ClusterPart& upper, const ClusterPart& lower) {
  return upper.bottom_height_m >= lower.top_height_m - kStackTolerance_m &&
         (upper.footprint_uv_m - lower.footprint_uv_m).norm() < lower.footprint_radius_m;
}

// RMS radius about their joint centre of the footprints of `a` and `b` taken together, from each
// one's radius and offset (the parallel-axis rule).
float JointRadius(const ClusterPart& a, const ClusterPart& b) {
  const float na = static_cast<float>(a.pixels.size()), nb = static_cast<float>(b.pixels.size());
  const float wa = na / std::max(1.f, na + nb), wb = 1.f - wa;
  const float d2 = (a.footprint_uv_m - b.footprint_uv_m).squaredNorm();
  return std::sqrt(wa * a.footprint_radius_m * a.footprint_radius_m +
                   wb * b.footprint_radius_m * b.footprint_radius_m + wa * wb * d2);
}

// A fragment cut off at a crease is a piece of the part it joins only when it lies within that
// part's footprint or at its edge: a mug's inside widens its footprint (RMS radius) by millimetres;
// a shelf's product separator, a thin plate running past a product from the floor's front edge to
// its back, widened a tea box's by 1.2 cm.
constexpr float kMaxFragmentGrowth_m = 0.01f;

bool WithinFootprint(const ClusterPart& fragment, const ClusterPart& host) {
  return JointRadius(fragment, host) <= host.footprint_radius_m + kMaxFragmentGrowth_m;
}

// The footprints of `a` and `b` nearly share a centre: closer than kFootprintShare of their summed
// RMS radii (the inside of a bowl and its outside).
bool FootprintsShareACentre(const ClusterPart& a, const ClusterPart& b) {
  return (a.footprint_uv_m - b.footprint_uv_m).norm() <=
         kFootprintShare * (a.footprint_radius_m + b.footprint_radius_m);
}

// `upper` crowns `lower`: it begins where `lower` ends, is narrower and its footprint is centred
// over `lower`'s: a bottle's neck and cap above its shoulder, cut from the body by the depth jump
// at the shoulder.
constexpr float kCrownWidth = 0.6f;  // of the RMS radii: a cap 0.5 of its bottle's
// ... and no narrower than this: a neck is 0.4 of its bottle, while a tube standing in the middle
// of its rack, centred over the rack's footprint too, is an eighth of it (the rack then held the
// tube, measured 15 cm tall, and a region search above its believed top found nothing).
constexpr float kMinCrownWidth = 0.25f;
// A crown rises this much at least: a neck with its cap 6-7 cm, not a sliver of noisy pixels along
// a box's top edge (3 mm, which made a tea box 5 mm too tall).
constexpr float kMinCrownHeight_m = 0.015f;

// ... and it may begin this much below `lower`'s top: the neck's lowest pixels lie on the
// shoulder's slope, above the depth jump, while the body's highest lie on the shoulder too. Loose
// necks began 1.0 and 1.1 cm below their bodies' tops (detergent#5 and #2, seed 105) and stayed
// extra hypotheses; 2 to 4 cm give the same figures on the tuning seeds, 1.5 cm fewer right sizes.
// On check seed 196 detergent#0's neck began 2.2 cm below its body's top (0.176 against 0.198) and
// the bottle came out medium: 3 cm (seeds 101-140 one extra fewer; 141-200 three fewer, two sizes
// more right; mOSD unchanged).
constexpr float kCrownOverlap_m = 0.03f;

bool Crowns(const ClusterPart& upper, const ClusterPart& lower) {
  return upper.bottom_height_m >= lower.top_height_m - kCrownOverlap_m &&
         upper.bottom_height_m <= lower.top_height_m + kStackTolerance_m &&
         upper.top_height_m - upper.bottom_height_m >= kMinCrownHeight_m &&
         upper.footprint_radius_m < kCrownWidth * lower.footprint_radius_m &&
         upper.footprint_radius_m > kMinCrownWidth * lower.footprint_radius_m &&
         (upper.footprint_uv_m - lower.footprint_uv_m).norm() < lower.footprint_radius_m;
}

// The image columns a part spans, over all its rows.
std::pair<int, int> ColumnSpan(const ClusterPart& part) {
  int lo = std::numeric_limits<int>::max(), hi = -1;
  for (size_t r = 0; r < part.min_x.size(); ++r) {
    if (part.min_x[r] < 0) continue;
    lo = std::min(lo, part.min_x[r]);
    hi = std::max(hi, part.max_x[r]);
  }
  return {lo, hi};
}

// The narrower part's columns lie mostly (kWithinShare) within the wider one's.
constexpr float kWithinShare = 0.6f;

bool SeenWithin(const ClusterPart& a, const ClusterPart& b) {
  const auto [a_lo, a_hi] = ColumnSpan(a);
  const auto [b_lo, b_hi] = ColumnSpan(b);
  if (a_hi < 0 || b_hi < 0) return false;
  const int shared = std::min(a_hi, b_hi) - std::max(a_lo, b_lo) + 1;
  const int narrower = std::min(a_hi - a_lo, b_hi - b_lo) + 1;
  return shared >= kWithinShare * static_cast<float>(narrower);
}

// What a part showed before AbsorbNearbyFragments gave it any fragment: its image columns and its
// farthest depth. A part that takes in pieces one after another is judged against its own outline,
// not the pieces': the can beside a deeper facing took the tops of that facing's cans one by one,
// each widening it towards the next.
struct Outline {
  std::pair<int, int> columns{0, -1};
  float back_z_m = 0.f;  // the farthest point's depth, camera frame
};

Outline OutlineOf(const OrganizedCloud& cloud, const ClusterPart& part) {
  Outline outline;
  outline.columns = ColumnSpan(part);
  outline.back_z_m = -std::numeric_limits<float>::infinity();
  for (int32_t i : part.pixels)
    outline.back_z_m = std::max(outline.back_z_m, cloud.points_C[i].z());
  return outline;
}

// Whether `fragment` is seen past a nearer surface that is not `host`'s: on at least half of its
// rows, the first pixel with depth left or right of it (within 2 px) is kInFrontMargin_m nearer
// than the fragment's edge there and held by no part of `host`. A neighbouring product seen
// between the front product of its own facing and the part is (a can of the deeper facing beside
// a can), a mug's handle is not (beside it lie the mug and what is behind them both).
// `holder[p]` is the part now holding the pixels part p came with; `owner` the part each pixel
// came with (-1 for none). REQUIRES: the fragment's row extents are fresh.
bool SeenPastANearerSurface(const OrganizedCloud& cloud, const ClusterPart& fragment, int host,
                            const std::vector<int32_t>& owner, const std::vector<int>& holder) {
  constexpr int kLook = 2;
  auto nearer_beside = [&](int x_edge, int y, int step) {
    const Eigen::Vector3f& edge = cloud.at(x_edge, y);
    for (int k = 1; k <= kLook; ++k) {
      const int x = x_edge + step * k;
      if (x < 0 || x >= cloud.width) return false;
      const Eigen::Vector3f& p = cloud.at(x, y);
      if (!OrganizedCloud::Valid(p)) continue;
      const int32_t o = owner[static_cast<size_t>(y) * cloud.width + x];
      if (o >= 0 && holder[o] == host) return false;
      return p.z() < edge.z() - kInFrontMargin_m;
    }
    return false;
  };
  int rows = 0, occluded = 0;
  for (int r = fragment.row_min; r <= fragment.row_max; ++r) {
    const int lo = fragment.min_x[r - fragment.row_min], hi = fragment.max_x[r - fragment.row_min];
    if (lo < 0) continue;
    ++rows;
    if (nearer_beside(lo, r, -1) || nearer_beside(hi, r, +1)) ++occluded;
  }
  return rows > 0 && 2 * occluded >= rows;
}

// A fragment is no piece of `host` when it lies beside it, its columns less than half within the
// host's, and is seen past a nearer surface, or when more than half of it lies beyond the host's
// farthest point by kBeyondHost_m. A cup's inside, 3 radii from the visible front's footprint
// centre, lies within the cup's columns and nearer than its rim's back; a mug's handle lies beside
// it in the open. On the shelf a can's hypothesis held the cans of the deeper facing beside it,
// seen between their own front can and the can, and the front can of a row the tops of those
// behind it (beyond its back): their footprints, 3 radii off, made the can's "box".
constexpr float kMinColumnShare = 0.5f;
constexpr float kBeyondHost_m = 0.01f;
constexpr float kMaxBeyondShare = 0.5f;
// The test is asked of hosts of a product's width: footprints of RMS radius below this (a can's 2
// cm, a cup's 2.4, a detergent bottle's 3 to 4.5, a tea box's 3.7). Wider parts, a shelf separator
// seen along its length (6 to 14 cm) or a piece of a panel, gather the pieces of the separators and
// panels beside them as before and are dropped with them as furniture: asked of them too, each of
// four separators stayed apart and was an extra hypothesis on the tuning seeds (4 cm to 6 cm give
// the same figures there).
constexpr float kMaxPieceHostRadius_m = 0.05f;

bool SeenAsPieceOf(const OrganizedCloud& cloud, const ClusterPart& fragment,
                   const Outline& fragment_outline, const ClusterPart& host_part, int host,
                   const Outline& host_outline, const std::vector<int32_t>& owner,
                   const std::vector<int>& holder) {
  if (host_part.footprint_radius_m >= kMaxPieceHostRadius_m) return true;
  const auto [f_lo, f_hi] = fragment_outline.columns;
  const auto [h_lo, h_hi] = host_outline.columns;
  const int shared = std::min(f_hi, h_hi) - std::max(f_lo, h_lo) + 1;
  if (shared < kMinColumnShare * static_cast<float>(f_hi - f_lo + 1) &&
      SeenPastANearerSurface(cloud, fragment, host, owner, holder)) {
    return false;
  }
  size_t beyond = 0;
  for (int32_t i : fragment.pixels) {
    if (cloud.points_C[i].z() > host_outline.back_z_m + kBeyondHost_m) ++beyond;
  }
  return beyond <= kMaxBeyondShare * static_cast<float>(fragment.pixels.size());
}

}  // namespace

void ComputePartStats(const OrganizedCloud& cloud, const RgbImage* rgb,
                      const std::vector<SupportPlane>& planes, ClusterPart& part) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), colour = Eigen::Vector3d::Zero();
  float top = -1e9f, bottom = 1e9f;
  Eigen::Vector2d uv_sum = Eigen::Vector2d::Zero();
  double uv_sq = 0.0;
  // Rows grow with the index, so the extreme rows are those of the extreme indices: one division
  // each instead of two per pixel.
  int row_min = cloud.height, row_max = -1;
  if (!part.pixels.empty()) {
    const auto [lowest, highest] = std::minmax_element(part.pixels.begin(), part.pixels.end());
    row_min = *lowest / cloud.width;
    row_max = *highest / cloud.width;
  }
  part.row_min = row_min;
  part.row_max = row_max;
  part.min_x.assign(std::max(0, row_max - row_min + 1), -1);
  part.max_x.assign(part.min_x.size(), -1);
  const SupportPlane* plane = part.support >= 0 && part.support < static_cast<int>(planes.size())
                                  ? &planes[part.support]
                                  : nullptr;
  // The row of the previous pixel is kept: pixels come in runs along rows, so a division is only
  // needed when a pixel leaves the row of the one before it.
  int32_t row_start = 0, row = 0;
  bool row_known = false;
  for (int32_t i : part.pixels) {
    const Eigen::Vector3f& p = cloud.points_C[i];
    sum += p.cast<double>();
    if (plane != nullptr) {
      const float height = plane->HeightOf(p);
      top = std::max(top, height);
      bottom = std::min(bottom, height);
      const Eigen::Vector2d uv = plane->PlaneCoordinates(p).cast<double>();
      uv_sum += uv;
      uv_sq += uv.squaredNorm();
    }
    if (rgb != nullptr) {
      const Rgb8& c = (*rgb)[i];
      colour += Eigen::Vector3d(c.r, c.g, c.b);
    }
    if (!row_known || i < row_start || i - row_start >= cloud.width) {
      row = i / cloud.width;
      row_start = row * cloud.width;
      row_known = true;
    }
    const int x = i - row_start, r = row - row_min;
    if (part.min_x[r] < 0 || x < part.min_x[r]) part.min_x[r] = x;
    part.max_x[r] = std::max(part.max_x[r], x);
  }
  const double count = std::max<double>(1.0, static_cast<double>(part.pixels.size()));
  part.centroid_C = (sum / count).cast<float>();
  part.mean_rgb = (colour / count).cast<float>();
  if (plane != nullptr) {
    part.top_height_m = top;
    part.bottom_height_m = bottom;
    const Eigen::Vector2d mean_uv = uv_sum / count;
    part.footprint_uv_m = mean_uv.cast<float>();
    part.footprint_radius_m =
        static_cast<float>(std::sqrt(std::max(0.0, uv_sq / count - mean_uv.squaredNorm())));
  }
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
        if (left.centroid_C.x() / left.centroid_C.z() >=
            right.centroid_C.x() / right.centroid_C.z()) {
          continue;
        }
        // Printed boxes show different colours either side of an occluder, so colour is only
        // asked for when the tops agree loosely.
        const float top_difference = std::abs(left.top_height_m - right.top_height_m);
        if (top_difference > kTopHeightAgreement_m) continue;
        if (top_difference > kTopHeightClose_m &&
            (left.mean_rgb - right.mean_rgb).norm() > kColourAgreement) {
          continue;
        }
        // One object is no wider than OrganizedClusters keeps: two products either side of the
        // one in front of them (a shelf row pushed back beside a full one) stay two.
        const float joint_radius = JointRadius(left, right);
        if (joint_radius > kMaxObjectRadius_m) continue;
        if (!SplitByOccluder(cloud, left, right)) continue;
        const size_t na = left.pixels.size(), nb = right.pixels.size();
        const float wl = static_cast<float>(na) / static_cast<float>(na + nb), wr = 1.f - wl;
        left.pixels.insert(left.pixels.end(), right.pixels.begin(), right.pixels.end());
        right.pixels.clear();
        left.mean_rgb = wl * left.mean_rgb + wr * right.mean_rgb;
        left.top_height_m = std::max(left.top_height_m, right.top_height_m);
        left.bottom_height_m = std::min(left.bottom_height_m, right.bottom_height_m);
        left.footprint_uv_m = wl * left.footprint_uv_m + wr * right.footprint_uv_m;
        left.footprint_radius_m = joint_radius;
        RefreshPixelStats(cloud, left);
        right.row_max = -1;
        merged = true;
      }
    }
  }
}

void MergeCreaseFragments(const OrganizedCloud& cloud, float depth_jump_1m_m,
                          size_t fragment_points, std::vector<int32_t>& part_of_pixel,
                          std::vector<ClusterPart>& parts) {
  constexpr int kMinSharedBoundary = 12;
  const int w = cloud.width, h = cloud.height;
  std::map<std::pair<int, int>, int> shared;
  // Each pixel of a part against its right and lower neighbours (the last row and column are left
  // out); most pixels belong to no part and are passed over at the first test.
  auto touch = [&](int pa, size_t a, size_t b) {
    const int pb = part_of_pixel[b];
    if (pb < 0 || pa == pb) return;
    const float z = cloud.points_C[a].z();
    if (std::abs(z - cloud.points_C[b].z()) > std::max(0.004f, depth_jump_1m_m * z * z)) return;
    ++shared[{std::min(pa, pb), std::max(pa, pb)}];
  };
  for (int y = 0; y + 1 < h; ++y) {
    const size_t row = static_cast<size_t>(y) * w;
    const int32_t* row_part = part_of_pixel.data() + row;
    for (int x = 0; x + 1 < w; ++x) {
      const int pa = row_part[x];
      if (pa < 0) continue;
      touch(pa, row + x, row + x + 1);
      touch(pa, row + x, row + x + w);
    }
  }
  // Parts of a product's width that agree in colour join across a crease only when their
  // footprints nearly share a centre (kFootprintShare of the summed RMS radii): the inside of a
  // bowl or mug and its outside do, the shoulders of two bottles standing one behind the other in a
  // shelf row (touching, depth continuous at the crease between them) lie a bottle's diameter
  // apart. Those of four back-row detergent bottles made one extra hypothesis on seed 105. Wider
  // parts, pieces of walls and panels dropped together as furniture, join as before.
  constexpr float kMaxProductRadius_m = 0.05f;
  auto share_footprint = [](const ClusterPart& a, const ClusterPart& b) {
    return std::max(a.footprint_radius_m, b.footprint_radius_m) >= kMaxProductRadius_m ||
           FootprintsShareACentre(a, b);
  };
  UnionFind groups(static_cast<int>(parts.size()));
  for (const auto& [pair, count] : shared) {
    if (count < kMinSharedBoundary) continue;
    const ClusterPart& a = parts[pair.first];
    const ClusterPart& b = parts[pair.second];
    if (a.support != b.support) continue;
    const bool a_smaller = a.pixels.size() < b.pixels.size();
    const bool fragment = std::min(a.pixels.size(), b.pixels.size()) < fragment_points &&
                          (a_smaller ? WithinFootprint(a, b) : WithinFootprint(b, a));
    const bool same_colour = (Chroma(a.mean_rgb) - Chroma(b.mean_rgb)).norm() < kChromaAgreement;
    if (fragment || (same_colour && share_footprint(a, b) && !StandsOn(a, b) && !StandsOn(b, a))) {
      groups.Join(pair.first, pair.second);
    }
  }
  std::vector<char> grown(parts.size(), 0);
  for (size_t p = 0; p < parts.size(); ++p) {
    const int root = groups.Find(static_cast<int>(p));
    if (root == static_cast<int>(p)) continue;
    ClusterPart& target = parts[root];
    ClusterPart& source = parts[p];
    const float wt = static_cast<float>(target.pixels.size());
    const float ws = static_cast<float>(source.pixels.size());
    const float sum = std::max(1.f, wt + ws);
    target.mean_rgb = (wt * target.mean_rgb + ws * source.mean_rgb) / sum;
    target.top_height_m = std::max(target.top_height_m, source.top_height_m);
    target.bottom_height_m = std::min(target.bottom_height_m, source.bottom_height_m);
    // The union's footprint: its centre is the weighted mean, and its RMS radius about that
    // centre follows from each piece's radius and offset (the parallel-axis rule), exactly.
    target.footprint_radius_m = JointRadius(target, source);
    target.footprint_uv_m = (wt * target.footprint_uv_m + ws * source.footprint_uv_m) / sum;
    grown[root] = 1;
    for (int32_t i : source.pixels) part_of_pixel[i] = root;
    target.pixels.insert(target.pixels.end(), source.pixels.begin(), source.pixels.end());
    source.pixels.clear();
    source.row_max = -1;
  }
  // Parts that took in no other keep the stats they came with (the same as a refresh would give).
  for (size_t p = 0; p < parts.size(); ++p) {
    if (grown[p] && !parts[p].pixels.empty()) RefreshPixelStats(cloud, parts[p]);
  }
}

void MergeSharedFootprints(const OrganizedCloud& cloud, float vertical_overlap_m,
                           std::vector<ClusterPart>& parts) {
  StaleStats stale(parts.size());
  for (size_t a = 0; a < parts.size(); ++a) {
    for (size_t b = a + 1; b < parts.size(); ++b) {
      ClusterPart& pa = parts[a];
      ClusterPart& pb = parts[b];
      if (pa.pixels.empty() || pb.pixels.empty() || pa.support != pb.support) continue;
      // Height ranges must overlap by `vertical_overlap_m`: a stacked box starts where the box
      // below it ends, the inside of a bowl reaches below its rim.
      const float overlap = std::min(pa.top_height_m, pb.top_height_m) -
                            std::max(pa.bottom_height_m, pb.bottom_height_m);
      if (overlap < vertical_overlap_m) continue;
      // Rims are level: the inside and outside of a bowl or mug end at the same height.
      if (std::abs(pa.top_height_m - pb.top_height_m) > kRimAgreement_m) continue;
      if (!FootprintsShareACentre(pa, pb)) continue;
      // The inside of a bowl is seen through its opening, between the columns of its outside;
      // two products side by side with level tops are seen next to each other.
      stale.RefreshIfStale(cloud, parts, a);
      stale.RefreshIfStale(cloud, parts, b);
      if (!SeenWithin(pa, pb)) continue;
      const bool keep_a = pa.pixels.size() >= pb.pixels.size();
      ClusterPart& keep = keep_a ? pa : pb;
      ClusterPart& drop = keep_a ? pb : pa;
      stale.RefreshIfStale(cloud, parts, keep_a ? b : a);
      const float wk = static_cast<float>(keep.pixels.size());
      const float wd = static_cast<float>(drop.pixels.size());
      keep.mean_rgb = (wk * keep.mean_rgb + wd * drop.mean_rgb) / (wk + wd);
      keep.footprint_uv_m = (wk * keep.footprint_uv_m + wd * drop.footprint_uv_m) / (wk + wd);
      keep.top_height_m = std::max(keep.top_height_m, drop.top_height_m);
      keep.bottom_height_m = std::min(keep.bottom_height_m, drop.bottom_height_m);
      keep.pixels.insert(keep.pixels.end(), drop.pixels.begin(), drop.pixels.end());
      drop.pixels.clear();
      drop.row_max = -1;
      stale.Mark(keep_a ? a : b);
    }
  }
  stale.RefreshAll(cloud, parts);
}

void AbsorbNearbyFragments(const OrganizedCloud& cloud, size_t fragment_points,
                           std::vector<ClusterPart>& parts) {
  constexpr float kReach_m = 0.05f;          // beyond twice the larger part's RMS radius
  constexpr float kMaxHostRadius_m = 0.15f;  // OrganizedClusters' max_footprint_radius_m default
  // Smallest first, so that the pieces of a handle gather before the handle joins the body.
  std::vector<size_t> order(parts.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return parts[a].pixels.size() < parts[b].pixels.size();
  });
  StaleStats stale(parts.size());
  std::vector<Outline> outlines;
  outlines.reserve(parts.size());
  for (const ClusterPart& part : parts) outlines.push_back(OutlineOf(cloud, part));
  std::vector<int32_t> owner(cloud.points_C.size(), -1);
  for (size_t p = 0; p < parts.size(); ++p) {
    for (int32_t i : parts[p].pixels) owner[i] = static_cast<int32_t>(p);
  }
  std::vector<int> holder(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) holder[p] = static_cast<int>(p);
  for (size_t f : order) {
    ClusterPart& fragment = parts[f];
    if (fragment.pixels.empty() || fragment.pixels.size() >= fragment_points) continue;
    stale.RefreshIfStale(cloud, parts, f);  // SeenAsPieceOf reads its row extents
    int best = -1;
    float best_distance = 1e9f;
    for (size_t p = 0; p < parts.size(); ++p) {
      const ClusterPart& big = parts[p];
      if (p == f || big.support != fragment.support ||
          big.pixels.size() <= fragment.pixels.size()) {
        continue;
      }
      // A part too wide to be an object (a wall behind the table) hosts only the smaller
      // fragments (its own pieces, dropped with it): the white bottle before the white wall is an
      // object of its own.
      if (big.footprint_radius_m > kMaxHostRadius_m &&
          2 * fragment.pixels.size() >= fragment_points) {
        continue;
      }
      const float overlap = std::min(big.top_height_m, fragment.top_height_m) -
                            std::max(big.bottom_height_m, fragment.bottom_height_m);
      const bool crown = Crowns(fragment, big);
      if (overlap < 0.5f * (fragment.top_height_m - fragment.bottom_height_m) && !crown) continue;
      // A different colour is a different small object (a cup beside a plate); a tiny fragment,
      // whose mean colour its edge pixels blur, may differ more, but not as far as a shelf's grey
      // separator from the red can beside it, or a magenta tea box from the white back panel it
      // stands against.
      const float chroma = (Chroma(big.mean_rgb) - Chroma(fragment.mean_rgb)).norm();
      const bool tiny = 4 * fragment.pixels.size() < fragment_points;
      if (!crown && chroma > (tiny ? kTinyChromaAgreement : kChromaAgreement)) continue;
      const float distance = (big.footprint_uv_m - fragment.footprint_uv_m).norm();
      if (distance >= 2.f * big.footprint_radius_m + kReach_m || distance >= best_distance)
        continue;
      // Last, as it reads every pixel of the fragment.
      if (!crown && !SeenAsPieceOf(cloud, fragment, outlines[f], big, static_cast<int>(p),
                                   outlines[p], owner, holder)) {
        continue;
      }
      best = static_cast<int>(p);
      best_distance = distance;
    }
    if (best < 0) continue;
    ClusterPart& big = parts[best];
    for (int& h : holder) h = h == static_cast<int>(f) ? best : h;
    big.pixels.insert(big.pixels.end(), fragment.pixels.begin(), fragment.pixels.end());
    big.top_height_m = std::max(big.top_height_m, fragment.top_height_m);
    big.bottom_height_m = std::min(big.bottom_height_m, fragment.bottom_height_m);
    fragment.pixels.clear();
    fragment.row_max = -1;
    stale.Mark(static_cast<size_t>(best));
  }
  stale.RefreshAll(cloud, parts);
}

}  // namespace sherlock
