#include "annotators/segmentation/support_planes.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <utility>
#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "annotators/common/convex_polygon.h"
#include "annotators/common/depth_continuity.h"
#include "annotators/common/union_find.h"
#include "annotators/segmentation/object_tops.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

constexpr float kDegToRad = static_cast<float>(M_PI / 180.0);
constexpr size_t kMinSamples = 30;  // fewest samples of a candidate plane or a support region
// Tallest object whose top may look like a support (OrganizedClusters' max_height_m default).
constexpr float kMaxObjectHeight_m = 0.5f;

struct Sample {
  int32_t pixel;
  Eigen::Vector3f p_C;
  Eigen::Vector3f n_C;
};

struct PlaneFit {
  Eigen::Vector3f normal_C;
  float offset_m;
  Eigen::Vector3f centroid_C;
};

// Least-squares plane through `points` (PCA), its normal turned towards `up_C`.
PlaneFit FitPlane(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& up_C) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p.cast<double>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Eigen::Vector3f n = solver.eigenvectors().col(0).cast<float>().normalized();
  if (n.dot(up_C) < 0.f) n = -n;
  const Eigen::Vector3f c = mean.cast<float>();
  return {n, -n.dot(c), c};
}

// Bit j of `row` (bits past n clear): whether normal (ax, ay, az) and normal j of x, y, z (n of
// them, padded to whole vectors with zeros) are within the cone. Four pairs at a time with
// GCC/Clang vector extensions; each lane computes Eigen's dot, x + (y + z), bit for bit.
typedef float F4 __attribute__((vector_size(16)));
typedef int32_t I4 __attribute__((vector_size(16)));
void ConeRow(float ax, float ay, float az, const float* x, const float* y, const float* z, size_t n,
             float cos_cone, uint64_t* row) {
  const F4 vx = {ax, ax, ax, ax}, vy = {ay, ay, ay, ay}, vz = {az, az, az, az};
  const F4 limit = {cos_cone, cos_cone, cos_cone, cos_cone};
  for (size_t j0 = 0; j0 < n; j0 += 64) {
    uint64_t bits = 0;
    for (size_t j = j0; j < std::min(n, j0 + 64); j += 4) {
      F4 bx, by, bz;
      std::memcpy(&bx, x + j, sizeof bx);
      std::memcpy(&by, y + j, sizeof by);
      std::memcpy(&bz, z + j, sizeof bz);
      const I4 in = (vx * bx + (vy * by + vz * bz)) > limit;
#if defined(__SSE2__)
      const uint64_t lanes = static_cast<uint64_t>(_mm_movemask_ps(std::bit_cast<__m128>(in)));
#else
      const uint64_t lanes =
          static_cast<uint64_t>((in[0] & 1) | (in[1] & 2) | (in[2] & 4) | (in[3] & 8));
#endif
      bits |= lanes << (j - j0);
    }
    if (n - j0 < 64) bits &= (uint64_t{1} << (n - j0)) - 1;  // padding lanes
    row[j0 / 64] = bits;
  }
}

// The normal mode that points most against the image y axis: the up direction of a camera held
// roughly upright. Modes are found greedily among up to 600 normals (12 degree cones). Which
// normals share a cone is tested once per pair into bit rows, so each round counts a cone's free
// members with popcounts instead of repeating every dot product.
Eigen::Vector3f EstimateUp(const std::vector<Sample>& samples, const RunContext& context) {
  const size_t stride = std::max<size_t>(1, samples.size() / 600);
  std::vector<Eigen::Vector3f> normals;
  for (size_t i = 0; i < samples.size(); i += stride) normals.push_back(samples[i].n_C);
  const float cos_cone = std::cos(12.f * kDegToRad);
  const size_t n = normals.size(), words = (n + 63) / 64;
  const size_t min_mode = std::max<size_t>(10, n / 20);
  std::vector<float> x(n + 4, 0.f), y(n + 4, 0.f), z(n + 4, 0.f);  // padded to whole vectors
  for (size_t j = 0; j < n; ++j)
    x[j] = normals[j].x(), y[j] = normals[j].y(), z[j] = normals[j].z();
  std::vector<uint64_t> cone(n * words, 0);  // bit j of row i: normals i and j share a cone
  // Rows apart, on both cores.
  context.ParallelFor(0, static_cast<int>(n), 64, [&](int i0, int i1) {
    for (int i = i0; i < i1; ++i) {
      ConeRow(x[i], y[i], z[i], x.data(), y.data(), z.data(), n, cos_cone, &cone[i * words]);
    }
  });
  std::vector<uint64_t> free_bits(words, ~uint64_t{0});  // not yet taken by a mode
  if (n % 64 != 0) free_bits.back() = (uint64_t{1} << (n % 64)) - 1;
  auto free_in_cone = [&](size_t i) {
    size_t count = 0;
    for (size_t k = 0; k < words; ++k) {
      count += static_cast<size_t>(std::popcount(cone[i * words + k] & free_bits[k]));
    }
    return count;
  };
  auto is_free = [&](size_t j) { return (free_bits[j / 64] >> (j % 64)) & 1; };
  Eigen::Vector3f best_up = -Eigen::Vector3f::UnitY();
  float best_score = -2.f;
  for (int round = 0; round < 5; ++round) {
    size_t best_i = 0, best_count = 0;
    for (size_t i = 0; i < n; ++i) {
      if (!is_free(i)) continue;
      const size_t count = free_in_cone(i);
      if (count > best_count) best_count = count, best_i = i;
    }
    if (best_count < min_mode) break;
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (size_t j = 0; j < n; ++j) {
      if (is_free(j) && ((cone[best_i * words + j / 64] >> (j % 64)) & 1)) {
        mean += normals[j];
        free_bits[j / 64] &= ~(uint64_t{1} << (j % 64));
      }
    }
    mean.normalize();
    if (-mean.y() > best_score) best_score = -mean.y(), best_up = mean;
  }
  return best_up;
}

// Candidate planes: peaks of the height histogram (1 cm bins) of the samples facing `up`, fitted
// by least squares, best first.
std::vector<PlaneFit> FindCandidates(const std::vector<Sample>& samples, const Eigen::Vector3f& up,
                                     float cos_tilt, int max_candidates) {
  std::vector<PlaneFit> candidates;
  std::vector<const Sample*> facing;
  float h_min = 1e9f, h_max = -1e9f;
  for (const auto& s : samples) {
    if (s.n_C.dot(up) < cos_tilt) continue;
    facing.push_back(&s);
    const float height = up.dot(s.p_C);
    h_min = std::min(h_min, height);
    h_max = std::max(h_max, height);
  }
  if (facing.size() >= kMinSamples) {
    const int bins = static_cast<int>((h_max - h_min) / 0.01f) + 1;
    std::vector<int> hist(bins, 0);
    for (const Sample* s : facing) ++hist[static_cast<int>((up.dot(s->p_C) - h_min) / 0.01f)];
    std::vector<int> smooth(bins, 0);
    for (int b = 0; b < bins; ++b) {
      smooth[b] = 2 * hist[b] + (b > 0 ? hist[b - 1] : 0) + (b + 1 < bins ? hist[b + 1] : 0);
    }
    for (int round = 0; round < max_candidates; ++round) {
      const int peak =
          static_cast<int>(std::max_element(smooth.begin(), smooth.end()) - smooth.begin());
      if (smooth[peak] < static_cast<int>(4 * kMinSamples)) break;
      for (int b = std::max(0, peak - 3); b <= std::min(bins - 1, peak + 3); ++b) smooth[b] = 0;
      const float center = h_min + (static_cast<float>(peak) + 0.5f) * 0.01f;
      std::vector<Eigen::Vector3f> members;
      for (const Sample* s : facing) {
        if (std::abs(up.dot(s->p_C) - center) < 0.02f) members.push_back(s->p_C);
      }
      if (members.size() < kMinSamples) continue;
      PlaneFit fit = FitPlane(members, up);
      if (fit.normal_C.dot(up) < cos_tilt) continue;
      candidates.push_back(fit);
    }
  }
  return candidates;
}

// The hull of `points` in coordinates of the plane with normal `n`.
std::vector<cv::Point2f> HullInPlane(const std::vector<Eigen::Vector3f>& points,
                                     const Eigen::Vector3f& n) {
  const Eigen::Vector3f seed =
      std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = n.cross(seed).normalized(), v = n.cross(u);
  std::vector<cv::Point2f> uv;
  uv.reserve(points.size());
  for (const auto& p : points) uv.emplace_back(u.dot(p), v.dot(p));
  return ConvexHullOf(uv);
}

// Distance between two convex polygons: 0 when they overlap, else the nearest vertex-to-outline
// distance either way.
float HullGap(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  float gap = 1e9f;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& from = pass == 0 ? a : b;
    const auto& to = pass == 0 ? b : a;
    for (const auto& q : from) {
      const double d = cv::pointPolygonTest(to, q, /*measureDist=*/true);
      if (d >= 0.0) return 0.f;
      gap = std::min(gap, static_cast<float>(-d));
    }
  }
  return gap;
}

// Whether what the camera sees between two regions of one plane stands on it: the samples that
// project into the hull of both regions but into neither lie above the plane (bottles on a shelf
// floor hide it), not below it (the table seen between a cereal box's top and a shelf at the same
// height: the plane does not go on there).
bool GapIsOccluded(const PlaneFit& plane, const std::vector<Sample>& samples, float below_m,
                   const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  const Eigen::Vector3f& n = plane.normal_C;
  const Eigen::Vector3f seed =
      std::abs(n.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = n.cross(seed).normalized(), v = n.cross(u);
  std::vector<cv::Point2f> both(a), joint;
  both.insert(both.end(), b.begin(), b.end());
  cv::convexHull(both, joint, /*clockwise=*/false);
  // A cheap box test first: most samples lie outside the joint hull.
  float u0 = 1e9f, v0 = 1e9f, u1 = -1e9f, v1 = -1e9f;
  for (const auto& q : joint) {
    u0 = std::min(u0, q.x), v0 = std::min(v0, q.y), u1 = std::max(u1, q.x), v1 = std::max(v1, q.y);
  }
  const ConvexPolygon in_joint(joint), in_a(a), in_b(b);
  size_t in_gap = 0, below = 0;
  for (const Sample& s : samples) {
    const cv::Point2f q(u.dot(s.p_C), v.dot(s.p_C));
    if (q.x < u0 || q.y < v0 || q.x > u1 || q.y > v1) continue;
    if (!in_joint.InsideOrOn(q) || in_a.InsideOrOn(q) || in_b.InsideOrOn(q)) continue;
    ++in_gap;
    if (n.dot(s.p_C) + plane.offset_m < -below_m) ++below;
  }
  return 10 * below <= in_gap;
}

// Regions of one candidate plane that objects standing on it cut apart (a shelf floor seen between
// a row of bottles) are one support: regions of the same plane whose hulls come closer than
// kFragmentGap_m are joined in `regions`. Far apart ones (the room floor either side of a shelf)
// stay separate supports. Returns whether anything was joined.
template <typename CellPoint>
bool JoinNearbyFragments(const std::vector<PlaneFit>& candidates,
                         const std::vector<Sample>& samples, float below_m,
                         const std::vector<int8_t>& cell_label, const CellPoint& cell_point,
                         UnionFind& regions, const std::vector<std::vector<int>>& region_cells,
                         const RunContext& context) {
  constexpr float kFragmentGap_m = 0.2f;
  struct Fragment {
    int root;
    int8_t label;
    std::vector<cv::Point2f> hull;
  };
  std::vector<Fragment> fragments;
  for (size_t root = 0; root < region_cells.size(); ++root) {
    if (region_cells[root].size() >= kMinSamples / 2) {
      fragments.push_back({static_cast<int>(root), cell_label[root], {}});
    }
  }
  // Each fragment's hull on its own, on both cores.
  context.ParallelFor(0, static_cast<int>(fragments.size()), 1, [&](int f0, int f1) {
    for (int f = f0; f < f1; ++f) {
      const auto& cells = region_cells[fragments[f].root];
      std::vector<Eigen::Vector3f> members;
      members.reserve(cells.size());
      for (int c : cells) members.push_back(cell_point(c));
      fragments[f].hull = HullInPlane(members, candidates[fragments[f].label].normal_C);
    }
  });
  // The pairs are judged apart, on both cores, and joined in pair order.
  std::vector<std::pair<int, int>> pairs;
  for (size_t a = 0; a < fragments.size(); ++a) {
    for (size_t b = a + 1; b < fragments.size(); ++b) {
      if (fragments[a].label == fragments[b].label) pairs.emplace_back(a, b);
    }
  }
  std::vector<char> join(pairs.size(), 0);
  context.ParallelFor(0, static_cast<int>(pairs.size()), 1, [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      const Fragment& a = fragments[pairs[k].first];
      const Fragment& b = fragments[pairs[k].second];
      join[k] = HullGap(a.hull, b.hull) < kFragmentGap_m &&
                GapIsOccluded(candidates[a.label], samples, below_m, a.hull, b.hull);
    }
  });
  bool joined = false;
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!join[k]) continue;
    regions.Join(fragments[pairs[k].first].root, fragments[pairs[k].second].root);
    joined = true;
  }
  return joined;
}

// How far the top of a board seen from below (a shelf floor above the camera) lies above `plane`,
// fitted to its underside: the median over the image columns of the highest point of its front
// face, the vertical surface seen rising, depth continuous, from the underside's front edge (its
// topmost inliers in the image). Columns whose face rises further than kMaxBoardThickness_m show
// something else (a product flush with the edge); 0 when fewer than kMinFaceColumns tell.
float BoardThickness(const SupportPlane& plane, const std::vector<Eigen::Vector3f>& pts,
                     const std::vector<Eigen::Vector3f>& nrm, int w, const Eigen::Vector3f& up) {
  constexpr float kMaxBoardThickness_m = 0.05f;
  constexpr float kFaceCos = 0.5f;  // a normal this far from up (60 degrees) is on the front face
  constexpr size_t kMinFaceColumns = 8;
  std::vector<int> top(w, -1);
  for (int32_t i : plane.inlier_pixels) {
    if (top[i % w] < 0) top[i % w] = i / w;  // ascending: the first of a column is its topmost
  }
  auto on_face = [&](size_t i) { return std::abs(nrm[i].dot(up)) < kFaceCos; };  // NaN: false
  std::vector<float> rises;
  for (int x = 0; x < w; ++x) {
    if (top[x] < 0) continue;
    size_t i = static_cast<size_t>(top[x]) * w + x;
    bool face = on_face(i);
    float rise = face ? plane.HeightOf(pts[i]) : 0.f;
    for (int y = top[x] - 1; y >= 0; --y) {
      const size_t j = static_cast<size_t>(y) * w + x;
      if (!OrganizedCloud::Valid(pts[j]) || !on_face(j) || !NeighboursContinuous(pts[i], pts[j]))
        break;
      rise = std::max(rise, plane.HeightOf(pts[j]));
      face = true;
      i = j;
    }
    if (face && rise > 0.f && rise <= kMaxBoardThickness_m) rises.push_back(rise);
  }
  if (rises.size() < kMinFaceColumns) return 0.f;
  const auto middle = rises.begin() + static_cast<std::ptrdiff_t>(rises.size() / 2);
  std::nth_element(rises.begin(), middle, rises.end());
  return *middle;
}

}  // namespace

const AnnotatorDescriptor& SupportPlanesAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "SupportPlanes",
      .doc =
          "horizontal supporting surfaces (table, counter, shelf floors) from the organized "
          "cloud, using the camera pose's up direction when known",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = false,
      .input_views = {kCloudView, kNormalsView},
      .outputs = {{kPlanesView, true, {}}},
      .capabilities = {"depth"},
      .parameters = {{"sample_step", ParameterType::kInt, int64_t{4},
                      "pixel stride of the samples used to find planes and their regions"},
                     {"max_tilt_deg", ParameterType::kDouble, 15.0,
                      "largest angle between a support's normal and up, degrees"},
                     {"inlier_distance_m", ParameterType::kDouble, 0.012,
                      "plane distance of inliers at 1 m; grows with the square of the depth"},
                     {"min_area_m2", ParameterType::kDouble, 0.04,
                      "smallest support area (convex hull of its inliers), square metres"},
                     {"max_planes", ParameterType::kInt, int64_t{8},
                      "most supports reported per frame"}},
      .cost_ms = 1.5,
  };
  return d;
}

SupportPlanesAnnotator::SupportPlanesAnnotator(const ParameterMap& params)
    : sample_step_(static_cast<int>(params.GetInt("sample_step"))),
      max_tilt_deg_(params.GetDouble("max_tilt_deg")),
      inlier_distance_m_(params.GetDouble("inlier_distance_m")),
      min_area_m2_(params.GetDouble("min_area_m2")),
      max_planes_(static_cast<int>(params.GetInt("max_planes"))) {}

Status SupportPlanesAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  if (cloud == nullptr || normals == nullptr) {
    return FailedPrecondition("SupportPlanes: needs the cloud and normals views");
  }
  if (sample_step_ < 1) return InvalidArgument("SupportPlanes: sample_step must be at least 1");
  const int w = cloud->width, h = cloud->height, step = sample_step_;
  const auto& pts = cloud->points_C;
  const auto& nrm = normals->normals_C;

  std::vector<Sample> samples;
  samples.reserve(static_cast<size_t>(w / step + 1) * (h / step + 1));
  for (int y = step / 2; y < h; y += step) {
    for (int x = step / 2; x < w; x += step) {
      const int32_t i = y * w + x;
      if (OrganizedCloud::Valid(pts[i]) && nrm[i].z() == nrm[i].z()) {
        samples.push_back({i, pts[i], nrm[i]});
      }
    }
  }
  auto result = std::make_shared<SupportPlanes>();
  const std::optional<Eigen::Isometry3d>& X_WC = cas.frame().X_WC;
  if (X_WC) {
    result->up_C = (X_WC->rotation().transpose() * Eigen::Vector3d::UnitZ()).cast<float>();
    result->up_from_pose = true;
  } else {
    result->up_C = EstimateUp(samples, context);
  }
  const float cos_tilt = std::cos(static_cast<float>(max_tilt_deg_) * kDegToRad);
  std::vector<PlaneFit> candidates;
  // An estimated up is refined once by the normal of the best candidate plane.
  for (int round = 0; round < (result->up_from_pose ? 1 : 2); ++round) {
    candidates = FindCandidates(samples, result->up_C, cos_tilt, 2 * max_planes_);
    if (candidates.empty() || result->up_from_pose) break;
    result->up_C = candidates.front().normal_C;
  }
  const Eigen::Vector3f up = result->up_C;
  // Floors above the camera show their underside (facing down) and their front edge, not their
  // top: the shelf's top floor seen from a robot's camera. Objects standing on one are seen above
  // its front edge; without it they would stand on the floor below, far under their lowest point.
  // Such a plane is found among the samples facing down, above the camera, and raised to the
  // board's top (BoardThickness) once its inliers are known.
  const size_t from_above = candidates.size();
  for (PlaneFit fit : FindCandidates(samples, -up, cos_tilt, max_planes_)) {
    fit.normal_C = -fit.normal_C;
    fit.offset_m = -fit.offset_m;
    if (up.dot(fit.centroid_C) > 0.f) candidates.push_back(fit);
  }

  if (context.ShouldStop()) return Cancelled("SupportPlanes: told to stop");

  // A pixel's label is the first candidate plane it lies on. Only the sample pixels of the grid
  // are labelled here; the others are tested below, and only within cells of a support.
  const int gw = (w + step - 1) / step, gh = (h + step - 1) / step;
  const float base = static_cast<float>(inlier_distance_m_);
  const size_t candidate_count = candidates.size();
  const PlaneFit* const candidate_list = candidates.data();
  auto on_candidate = [&](const Eigen::Vector3f& p, float thr, size_t c) {
    return std::abs(candidate_list[c].normal_C.dot(p) + candidate_list[c].offset_m) < thr;
  };
  auto label_of = [&](const Eigen::Vector3f& p) -> int8_t {
    if (!OrganizedCloud::Valid(p)) return -1;
    const float thr = base * (0.5f + 0.5f * p.z() * p.z());
    for (size_t c = 0; c < candidate_count; ++c) {
      if (on_candidate(p, thr, c)) return static_cast<int8_t>(c);
    }
    return -1;
  };
  // Connected regions of each plane on the sample grid; cell_label is the label of each cell's
  // sample pixel.
  std::vector<int8_t> cell_label(static_cast<size_t>(gw) * gh);
  for (int gy = 0; gy < gh; ++gy) {
    const int y = std::min(h - 1, gy * step + step / 2);
    for (int gx = 0; gx < gw; ++gx) {
      const int x = std::min(w - 1, gx * step + step / 2);
      cell_label[gy * gw + gx] = label_of(pts[static_cast<size_t>(y) * w + x]);
    }
  }
  auto grid_label = [&](int gx, int gy) { return cell_label[gy * gw + gx]; };
  UnionFind regions(gw * gh);
  for (int gy = 0; gy < gh; ++gy) {
    for (int gx = 0; gx < gw; ++gx) {
      const int8_t l = grid_label(gx, gy);
      if (l < 0) continue;
      if (gx + 1 < gw && grid_label(gx + 1, gy) == l) regions.Join(gy * gw + gx, gy * gw + gx + 1);
      if (gy + 1 < gh && grid_label(gx, gy + 1) == l)
        regions.Join(gy * gw + gx, (gy + 1) * gw + gx);
    }
  }
  std::vector<std::vector<int>> region_cells(gw * gh);
  for (int c = 0; c < gw * gh; ++c) {
    if (cell_label[c] >= 0) region_cells[regions.Find(c)].push_back(c);
  }
  auto cell_point = [&](int c) -> const Eigen::Vector3f& {
    const int x = std::min(w - 1, (c % gw) * step + step / 2);
    const int y = std::min(h - 1, (c / gw) * step + step / 2);
    return pts[static_cast<size_t>(y) * w + x];
  };
  auto cell_normal = [&](int c) -> const Eigen::Vector3f& {
    const int x = std::min(w - 1, (c % gw) * step + step / 2);
    const int y = std::min(h - 1, (c / gw) * step + step / 2);
    return nrm[static_cast<size_t>(y) * w + x];
  };
  if (JoinNearbyFragments(candidates, samples, 2.f * static_cast<float>(inlier_distance_m_),
                          cell_label, cell_point, regions, region_cells, context)) {
    for (auto& cells : region_cells) cells.clear();
    for (int c = 0; c < gw * gh; ++c) {
      if (cell_label[c] >= 0) region_cells[regions.Find(c)].push_back(c);
    }
  }
  std::vector<int> support_of_root(gw * gh, -1);
  std::vector<SupportPlane> planes;
  std::vector<char> seen_from_below;  // per plane: fitted to an underside
  for (int root = 0; root < gw * gh; ++root) {
    const auto& cells = region_cells[root];
    if (cells.size() < kMinSamples) continue;
    std::vector<Eigen::Vector3f> members;
    members.reserve(cells.size());
    for (int c : cells) members.push_back(cell_point(c));
    // An underside is fitted to its samples facing down: within the inlier distance of it lies the
    // board's front face, which tilts the fit (2 degrees on the shelf's top floor, 4 cm of level a
    // metre off) and is no part of the underside.
    const bool underside = static_cast<size_t>(cell_label[root]) >= from_above;
    std::vector<Eigen::Vector3f> facing_down;
    for (size_t k = 0; underside && k < cells.size(); ++k) {
      if (cell_normal(cells[k]).dot(up) < -cos_tilt) facing_down.push_back(members[k]);
    }
    const PlaneFit fit = FitPlane(facing_down.size() >= kMinSamples ? facing_down : members, up);
    if (fit.normal_C.dot(up) < cos_tilt) continue;
    SupportPlane plane;
    plane.normal_C = fit.normal_C;
    plane.offset_m = fit.offset_m;
    plane.centroid_C = fit.centroid_C;
    const Eigen::Vector3f seed =
        std::abs(fit.normal_C.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
    plane.axis_u_C = fit.normal_C.cross(seed).normalized();
    plane.axis_v_C = fit.normal_C.cross(plane.axis_u_C);
    std::vector<cv::Point2f> uv;
    uv.reserve(members.size());
    for (const auto& p : members) {
      const Eigen::Vector2f q = plane.PlaneCoordinates(p);
      uv.emplace_back(q.x(), q.y());
    }
    const std::vector<cv::Point2f> hull = ConvexHullOf(uv);
    // The area is that of the surface facing up (down, for an underside): the inliers are pixels
    // near the plane, and vertical surfaces crossing its height lie there too. The breakfast
    // counter's three drawer handles, tops at z 0.75 and 2 cm deep, with the drawer fronts' strip
    // 3.5 cm behind them had a hull of 0.04 m^2 (the threshold) on some seeds, and the fronts'
    // strip above it became two "objects" standing on it.
    std::vector<cv::Point2f> facing_uv;
    for (size_t k = 0; k < cells.size(); ++k) {
      const float along = cell_normal(cells[k]).dot(up);
      if (underside ? along < -cos_tilt : along > cos_tilt) facing_uv.push_back(uv[k]);
    }
    if (facing_uv.size() < 3 || cv::contourArea(ConvexHullOf(facing_uv)) < min_area_m2_) continue;
    for (const auto& q : hull) plane.hull_uv_m.emplace_back(q.x, q.y);
    support_of_root[root] = static_cast<int>(planes.size());
    planes.push_back(std::move(plane));
    seen_from_below.push_back(underside ? 1 : 0);
  }
  // Full-resolution inliers: pixels on the plane whose grid cell belongs to the region. The
  // support of each cell is looked up once, not per pixel.
  // Each support's inliers lie in its cells, step x step pixels each: room for them is reserved
  // once, not grown pixel by pixel.
  std::vector<int> cell_support(static_cast<size_t>(gw) * gh, -1);
  std::vector<size_t> support_cells(planes.size(), 0);
  for (int c = 0; c < gw * gh; ++c) {
    if (cell_label[c] < 0) continue;
    cell_support[c] = support_of_root[regions.Find(c)];
    if (cell_support[c] >= 0) ++support_cells[cell_support[c]];
  }
  // A pixel is an inlier when its label is its cell's: it lies on that candidate and on none
  // before it. Cells of no support are skipped whole; cell column gx holds the image columns
  // gx * step .. (gx + 1) * step - 1 (gw = ceil(w / step)). Bands of rows run on both cores,
  // each into inlier lists of its own, joined in band order (ascending pixels, as from one scan).
  const Eigen::Vector3f* const points = pts.data();
  const int band_rows = 8 * step;  // whole cells per band
  const int bands = (h + band_rows - 1) / band_rows;
  std::vector<std::vector<std::vector<int32_t>>> band_inliers(
      bands, std::vector<std::vector<int32_t>>(planes.size()));
  context.ParallelFor(0, bands, 1, [&](int b0, int b1) {
    for (int b = b0; b < b1; ++b) {
      std::vector<std::vector<int32_t>>& found = band_inliers[b];
      for (int y = b * band_rows; y < std::min(h, (b + 1) * band_rows); ++y) {
        const int row_cell = std::min(gh - 1, y / step) * gw;
        const Eigen::Vector3f* row_points = points + static_cast<size_t>(y) * w;
        for (int gx = 0; gx < gw; ++gx) {
          const int cell = row_cell + gx;
          const int s = cell_support[cell];
          if (s < 0) continue;
          const size_t l = static_cast<size_t>(cell_label[cell]);
          std::vector<int32_t>& inliers = found[s];
          for (int x = gx * step; x < std::min(w, (gx + 1) * step); ++x) {
            const Eigen::Vector3f& p = row_points[x];
            if (!OrganizedCloud::Valid(p)) continue;
            const float thr = base * (0.5f + 0.5f * p.z() * p.z());
            size_t c = 0;
            while (c < l && !on_candidate(p, thr, c)) ++c;
            if (c == l && on_candidate(p, thr, l)) {
              inliers.push_back(static_cast<int32_t>(y * w + x));
            }
          }
        }
      }
    }
  });
  for (size_t s = 0; s < planes.size(); ++s) {
    planes[s].inlier_pixels.reserve(support_cells[s] * static_cast<size_t>(step) * step);
    for (const auto& found : band_inliers) {
      planes[s].inlier_pixels.insert(planes[s].inlier_pixels.end(), found[s].begin(),
                                     found[s].end());
    }
  }
  // Undersides are raised to their boards' tops. They are no objects' tops (below them the
  // camera sees what stands on the floor beneath, the back panel running down to it), so only the
  // others are judged.
  std::vector<SupportPlane> undersides;
  size_t kept = 0;
  for (size_t s = 0; s < planes.size(); ++s) {
    if (seen_from_below[s]) {
      SupportPlane& plane = planes[s];
      const float thickness = BoardThickness(plane, pts, nrm, w, up);
      plane.offset_m -= thickness;
      plane.centroid_C += thickness * plane.normal_C;
      undersides.push_back(std::move(plane));
    } else {
      if (kept != s) planes[kept] = std::move(planes[s]);
      ++kept;
    }
  }
  planes.resize(kept);
  DropObjectTops(pts, w, up, kMaxObjectHeight_m, planes);
  for (auto& plane : undersides) planes.push_back(std::move(plane));
  std::sort(planes.begin(), planes.end(), [](const SupportPlane& a, const SupportPlane& b) {
    return a.inlier_pixels.size() > b.inlier_pixels.size();
  });
  if (static_cast<int>(planes.size()) > max_planes_) planes.resize(max_planes_);
  for (auto& plane : planes) plane.roi = RoiOfPixels(plane.inlier_pixels, w);
  result->planes = std::move(planes);
  cas.SetView<SupportPlanes>(kPlanesView, std::move(result));
  return Status::Ok();
}

}  // namespace sherlock
