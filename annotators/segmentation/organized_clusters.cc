#include "annotators/segmentation/organized_clusters.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "annotators/common/convex_polygon.h"
#include "annotators/common/union_find.h"
#include "annotators/segmentation/occlusion_merge.h"
#include "annotators/segmentation/support_inliers.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// The `decile`-th tenth of a part's heights above `plane` (the value at index size * decile / 10
// of them sorted), nullopt when none of its points has depth.
std::optional<float> HeightDecile(const OrganizedCloud& cloud, const SupportPlane& plane,
                                  const ClusterPart& part, int decile) {
  std::vector<float> heights;
  heights.reserve(part.pixels.size());
  for (int32_t i : part.pixels) {
    const Eigen::Vector3f& p = cloud.points_C[i];
    if (OrganizedCloud::Valid(p)) heights.push_back(plane.HeightOf(p));
  }
  if (heights.empty()) return std::nullopt;
  const auto at = heights.begin() +
                  static_cast<std::ptrdiff_t>(heights.size() * static_cast<size_t>(decile) / 10);
  std::nth_element(heights.begin(), at, heights.end());
  return *at;
}

// The 90th percentile of a part's heights above its support, for the flat-thing test: the
// highest point of a knife 12 mm thick lying on the table is 15-16 mm up at a metre (depth noise),
// its 90th percentile 13.5 mm, a spoon's (15 mm) 16.6 mm. Parts clearly above the threshold keep
// their highest point: their percentile is not needed.
float RobustTop(const OrganizedCloud& cloud, const SupportPlane& support, const ClusterPart& part,
                float needed_below_m) {
  if (part.top_height_m >= needed_below_m) return part.top_height_m;
  return HeightDecile(cloud, support, part, 9).value_or(part.top_height_m);
}

// Whether `plane` is the underside of a board seen from below (SupportPlanes raises such a plane
// to the board's top): most of its inliers face down.
bool SeenFromBelow(const SupportPlane& plane, const NormalMap& normals, const Eigen::Vector3f& up) {
  size_t down = 0, level = 0;
  const size_t step = std::max<size_t>(1, plane.inlier_pixels.size() / 200);
  for (size_t k = 0; k < plane.inlier_pixels.size(); k += step) {
    const float along = normals.normals_C[plane.inlier_pixels[k]].dot(up);
    if (along < -0.7f) ++down;
    if (along > 0.7f) ++level;
  }
  return down > level;
}

// Thin plates standing on edge, low, and seen along their length: a shelf's product separators
// (plates 5 cm tall from a floor's front edge to its back, between two facings), one or several
// that a part joined across the products between them. Each piece of the part that is connected
// in the image (but a few stray pixels) has a line for a footprint on the support: across it the
// points spread (sd) under kPlateSpread_m, along it over kPlateLength_m and kPlateAspect times
// the spread across, and it runs away from the camera (within 45 degrees of the view's direction
// on the support; a box seen face-on, only its front in view, has a line of a footprint too, but
// across the view). Objects that low and that thin lie flat
// (cutlery), which the height test has dropped already; a spoon lying along the view spreads
// just over 1 cm across. A blob of 69 px off a separator (seed 112) is no plate, and no object.
constexpr float kPlateHeight_m = 0.07f;
constexpr float kPlateSpread_m = 0.01f;
constexpr float kPlateLength_m = 0.02f;
constexpr float kPlateAspect = 3.f;     // along / across, at least
constexpr double kPieceShare = 0.05;    // smaller pieces (a few stray pixels) say nothing,
constexpr size_t kStrayPiece_px = 100;  // nor do pieces this small

bool PlateAlongTheView(const OrganizedCloud& cloud, const SupportPlane& support,
                       const std::vector<int32_t>& piece) {
  Eigen::Vector2f mean = Eigen::Vector2f::Zero();
  Eigen::Matrix2f second = Eigen::Matrix2f::Zero();
  size_t count = 0;
  const size_t step = std::max<size_t>(1, piece.size() / 500);
  for (size_t k = 0; k < piece.size(); k += step) {
    const Eigen::Vector3f& p = cloud.points_C[piece[k]];
    if (!OrganizedCloud::Valid(p)) continue;
    const Eigen::Vector2f uv = support.PlaneCoordinates(p);
    mean += uv;
    second += uv * uv.transpose();
    ++count;
  }
  if (count < 10) return false;
  mean /= static_cast<float>(count);
  const Eigen::Matrix2f covariance = second / static_cast<float>(count) - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2f> axes(covariance);
  const float across = std::sqrt(std::max(0.f, axes.eigenvalues()(0)));
  const float along = std::sqrt(std::max(0.f, axes.eigenvalues()(1)));
  if (across >= kPlateSpread_m || along <= kPlateLength_m || along < kPlateAspect * across) {
    return false;
  }
  // The view's direction on the support: from the camera (the origin) to the piece's centroid.
  const Eigen::Vector2f view =
      (mean - support.PlaneCoordinates(Eigen::Vector3f::Zero())).normalized();
  return std::abs(view.dot(axes.eigenvectors().col(1))) > std::sqrt(0.5f);
}

// REQUIRES: part.pixels ascending (step 6 restores the order).
bool PlatesAlongTheView(const OrganizedCloud& cloud, const SupportPlane& support,
                        const ClusterPart& part) {
  const std::vector<int32_t>& pixels = part.pixels;
  if (part.top_height_m >= kPlateHeight_m || pixels.size() < 10) return false;
  // The part's pieces connected in the image (4-neighbours), by a union-find over its pixels. The
  // pixels ascend, so the left neighbour is the one before, and a second cursor, never ahead of
  // the first, finds the one above: one pass.
  const int w = cloud.width;
  std::vector<int32_t> parent(pixels.size());
  for (size_t k = 0; k < parent.size(); ++k) parent[k] = static_cast<int32_t>(k);
  auto find = [&](int32_t k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  auto unite = [&](size_t a, size_t b) {
    parent[find(static_cast<int32_t>(a))] = find(static_cast<int32_t>(b));
  };
  size_t above = 0;
  for (size_t k = 0; k < pixels.size(); ++k) {
    const int32_t i = pixels[k];
    if (k > 0 && i % w > 0 && pixels[k - 1] == i - 1) unite(k, k - 1);
    if (i < w) continue;
    while (pixels[above] < i - w) ++above;
    if (pixels[above] == i - w) unite(k, above);
  }
  std::vector<int32_t> piece_of(pixels.size(), -1);  // by root
  std::vector<std::vector<int32_t>> pieces;
  for (size_t k = 0; k < pixels.size(); ++k) {
    int32_t& piece = piece_of[find(static_cast<int32_t>(k))];
    if (piece < 0) {
      piece = static_cast<int32_t>(pieces.size());
      pieces.emplace_back();
    }
    pieces[piece].push_back(pixels[k]);
  }
  size_t plates = 0;
  for (const auto& piece : pieces) {
    if (piece.size() < kStrayPiece_px ||
        static_cast<double>(piece.size()) < kPieceShare * static_cast<double>(pixels.size())) {
      continue;
    }
    if (!PlateAlongTheView(cloud, support, piece)) return false;
    ++plates;
  }
  return plates > 0;
}

// A support's backdrop: the part of a shelf's back panel seen between the products of a floor,
// whose top the floor above hides (a plate some 20 cm tall standing on the floor, its outline all
// depth jumps and the floor). It is one vertical plane: of the part's points (a sample of them)
// higher than kPlateHeight_m (below, the floor's edge in front of it or the foot of a separator
// joined to it would count), kBackdropVerticalShare and more face sideways (|normal . up| under
// kBackdropLevel), their normals agree (the length of the mean of their unit directions on the
// support at least kBackdropAgreement: a bottle's arc has less) and they spread across their plane
// (sd) under kBackdropSpread_m. It stands at the far edge of what is seen of its support: behind it
// (away from the way it faces) the support's hull ends within kBackdropBehind_m of its points'
// centre, which lies within the hull (or kBackdropAhead_m beyond it). A product is thicker than
// that: its front face is 6 cm and more in front of the panel it is pushed against, and the floor
// beside it runs on behind it. A box seen face-on with its back to the support's far edge, its top
// out of view, would pass the test; a box showing its level top (HasTop) is kept by the caller.
constexpr float kBackdropLevel = 0.3f;
constexpr double kBackdropVerticalShare = 0.7;
constexpr float kBackdropAgreement = 0.85f;
constexpr float kBackdropSpread_m = 0.02f;
constexpr float kBackdropBehind_m = 0.02f;
constexpr float kBackdropAhead_m = 0.01f;

bool SupportsBackdrop(const OrganizedCloud& cloud, const NormalMap& normals,
                      const SupportPlane& support, const std::vector<int32_t>& pixels) {
  const size_t step = std::max<size_t>(1, pixels.size() / 500);
  Eigen::Vector2f facing = Eigen::Vector2f::Zero(), centre = Eigen::Vector2f::Zero();
  std::vector<Eigen::Vector2f> uvs;
  uvs.reserve(pixels.size() / step + 1);
  size_t count = 0;
  for (size_t k = 0; k < pixels.size(); k += step) {
    const Eigen::Vector3f& p = cloud.points_C[pixels[k]];
    const Eigen::Vector3f& n = normals.normals_C[pixels[k]];
    if (!OrganizedCloud::Valid(p) || n.z() != n.z() || support.HeightOf(p) < kPlateHeight_m) {
      continue;
    }
    ++count;
    if (std::abs(n.dot(support.normal_C)) >= kBackdropLevel) continue;
    const Eigen::Vector2f sideways(n.dot(support.axis_u_C), n.dot(support.axis_v_C));
    facing += sideways.normalized();
    uvs.push_back(support.PlaneCoordinates(p));
    centre += uvs.back();
  }
  if (uvs.size() < 10 ||
      static_cast<double>(uvs.size()) < kBackdropVerticalShare * static_cast<double>(count) ||
      facing.norm() < kBackdropAgreement * static_cast<float>(uvs.size())) {
    return false;
  }
  const Eigen::Vector2f behind = -facing.normalized();
  centre /= static_cast<float>(uvs.size());
  double sum = 0., square = 0.;
  for (const Eigen::Vector2f& uv : uvs) {
    const double s = (uv - centre).dot(behind);
    sum += s;
    square += s * s;
  }
  const double n_uv = static_cast<double>(uvs.size());
  const double spread = std::sqrt(std::max(0., square / n_uv - (sum / n_uv) * (sum / n_uv)));
  if (spread >= kBackdropSpread_m) return false;
  std::vector<cv::Point2f> hull;
  for (const Eigen::Vector2f& v : support.hull_uv_m) hull.emplace_back(v.x(), v.y());
  if (hull.size() < 3) return false;
  const ConvexPolygon inside(hull);
  const Eigen::Vector2f ahead = centre - kBackdropAhead_m * behind,
                        beyond = centre + kBackdropBehind_m * behind;
  return inside.InsideOrOn({ahead.x(), ahead.y()}) && !inside.InsideOrOn({beyond.x(), beyond.y()});
}

// The 10th percentile of a part's heights above `plane`: where its lowest points are, robust to
// noise and to a few pixels of what it stands in front of.
float LowHeight(const OrganizedCloud& cloud, const SupportPlane& plane, const ClusterPart& part) {
  return HeightDecile(cloud, plane, part, 1).value_or(-1e9f);
}

constexpr float kSameSurfaceCos = 0.8f;   // normals within ~37 degrees: one wall or panel
constexpr float kLevelCos = 0.7f;         // a normal this close to up is a level surface
constexpr float kRowTopMargin_m = 0.01f;  // products of a row behind one rise no higher than it
// A part shows a level top when this share of its pixels face up within kTopBand_m of its top.
constexpr float kTopBand_m = 0.02f;
constexpr double kMinTopShare = 0.05;

// The convex hull of a support rasterised in its plane coordinates, for a cheap inside test.
class HullRaster {
 public:
  static constexpr float kCell = 0.01f;    // metres
  static constexpr float kMargin = 0.05f;  // metres around the hull

  explicit HullRaster(const SupportPlane& plane) {
    if (plane.hull_uv_m.size() < 3) return;
    u0_ = v0_ = 1e9f;
    float u1 = -1e9f, v1 = -1e9f;
    for (const auto& q : plane.hull_uv_m) {
      u0_ = std::min(u0_, q.x());
      v0_ = std::min(v0_, q.y());
      u1 = std::max(u1, q.x());
      v1 = std::max(v1, q.y());
    }
    u0_ -= kMargin;
    v0_ -= kMargin;
    cols_ = static_cast<int>((u1 - u0_ + kMargin) / kCell) + 2;
    rows_ = static_cast<int>((v1 - v0_ + kMargin) / kCell) + 2;
    mask_ = cv::Mat::zeros(rows_, cols_, CV_8U);
    std::vector<cv::Point> poly;
    for (const auto& q : plane.hull_uv_m) {
      poly.emplace_back(static_cast<int>(std::lround((q.x() - u0_) / kCell)),
                        static_cast<int>(std::lround((q.y() - v0_) / kCell)));
    }
    cv::fillConvexPoly(mask_, poly, cv::Scalar(1));
    // Objects standing at the far edge of what is seen of a support (boxes pushed against a
    // shelf's back panel hide the floor behind them) reach a little beyond its hull.
    const int margin = static_cast<int>(std::lround(kMargin / kCell));
    cv::dilate(
        mask_, mask_,
        cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * margin + 1, 2 * margin + 1)));
  }
  bool Inside(const Eigen::Vector2f& uv) const {
    if (cols_ == 0) return false;  // no hull (cv::Mat::empty() is not inlined: once per pixel)
    const int c = static_cast<int>((uv.x() - u0_) / kCell),
              r = static_cast<int>((uv.y() - v0_) / kCell);
    return c >= 0 && r >= 0 && c < cols_ && r < rows_ && mask_.at<uint8_t>(r, c) != 0;
  }

 private:
  float u0_ = 0.f, v0_ = 0.f;
  int cols_ = 0, rows_ = 0;
  cv::Mat mask_;
};

}  // namespace

const AnnotatorDescriptor& OrganizedClustersAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "OrganizedClusters",
      .doc =
          "object hypotheses above each support: connected components of the organized cloud "
          "cut at depth jumps and concave creases, occluded parts joined",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView, kPlanesView, kRgbView},
      .outputs = {{"Cluster", false, {}}},
      .capabilities = {"depth"},
      .parameters =
          {{"min_height_m", ParameterType::kDouble, 0.008,
            "lowest height above the support of an object point, metres"},
           {"max_height_m", ParameterType::kDouble, 0.5,
            "highest height above the support of an object point, metres"},
           {"depth_jump_m", ParameterType::kDouble, 0.01,
            "neighbours further apart in depth are not joined (at 1 m; grows with depth squared)"},
           {"concavity", ParameterType::kDouble, 0.15,
            "a concave crease this strong (normal change along the step) cuts the cluster"},
           {"crease_offset_px", ParameterType::kInt, int64_t{3},
            "pixels either side compared for the crease test"},
           {"min_points", ParameterType::kInt, int64_t{300}, "smallest cluster, in pixels"},
           {"min_object_height_m", ParameterType::kDouble, 0.015,
            "clusters whose top (the 90th percentile of their heights above the support) is "
            "lower are dropped, metres"},
           {"merge_creases", ParameterType::kBool, true,
            "join parts cut by a concave crease that agree in colour, and small fragments"},
           {"fragment_points", ParameterType::kInt, int64_t{1500},
            "parts smaller than this, in pixels, join the part they share a crease with; parts "
            "below twice this join a nearby larger part"},
           {"max_footprint_radius_m", ParameterType::kDouble, 0.15,
            "clusters spread wider on the support (RMS radius, metres) are walls or furniture"},
           {"merge_occluded", ParameterType::kBool, true,
            "join the parts of one object split by a nearer occluder"},
           {"furniture_boundary_share", ParameterType::kDouble, 0.2,
            "clusters whose outline runs on, depth continuous, into surface above max_height_m "
            "or on another support along more than this share are furniture (walls, panels)"}},
      .cost_ms = 3.0,
  };
  return d;
}

OrganizedClustersAnnotator::OrganizedClustersAnnotator(const ParameterMap& params)
    : min_height_m_(params.GetDouble("min_height_m")),
      max_height_m_(params.GetDouble("max_height_m")),
      depth_jump_m_(params.GetDouble("depth_jump_m")),
      concavity_(params.GetDouble("concavity")),
      crease_offset_px_(static_cast<int>(params.GetInt("crease_offset_px"))),
      min_points_(static_cast<int>(params.GetInt("min_points"))),
      min_object_height_m_(params.GetDouble("min_object_height_m")),
      merge_creases_(params.GetBool("merge_creases")),
      fragment_points_(static_cast<int>(params.GetInt("fragment_points"))),
      max_footprint_radius_m_(params.GetDouble("max_footprint_radius_m")),
      merge_occluded_(params.GetBool("merge_occluded")),
      foreign_share_(params.GetDouble("furniture_boundary_share")) {}

Status OrganizedClustersAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || normals == nullptr || planes == nullptr) {
    return FailedPrecondition("OrganizedClusters: needs the cloud, normals and planes views");
  }
  const int w = cloud->width, h = cloud->height;
  const size_t n = static_cast<size_t>(w) * h;
  const auto& pts = cloud->points_C;
  const auto& nrm = normals->normals_C;
  if (planes->planes.empty()) return Status::Ok();

  // 1. Candidates: the lowest support each point stands on, if any.
  std::vector<HullRaster> hulls;
  for (const auto& plane : planes->planes) hulls.emplace_back(plane);
  // Boards seen from below (the shelf's top floor above the camera) take no candidates: what is
  // seen above one is judged as it stands on the support beneath, as before, and a part found
  // there moves to the board only in step 6 (their separators and side panels, seen from below
  // along their length, join the board's front face there, and are dropped with it).
  std::vector<char> from_below(planes->planes.size(), 0);
  for (size_t s = 0; s < planes->planes.size(); ++s) {
    from_below[s] = SeenFromBelow(planes->planes[s], *normals, planes->up_C) ? 1 : 0;
  }
  const char* const below_list = from_below.data();
  std::vector<int8_t> support(n, -1);
  const float lo = static_cast<float>(min_height_m_), hi = static_cast<float>(max_height_m_);
  // Sizes and pointers held in locals and one store per pixel: a store through int8_t may alias
  // anything, so the compiler would reload the plane list after each one.
  const size_t plane_count = planes->planes.size();
  const SupportPlane* const plane_list = planes->planes.data();
  const HullRaster* const hull_list = hulls.data();
  const Eigen::Vector3f* const points = pts.data();
  // Each pixel on its own, so bands of rows run on both cores; so do the creases below.
  constexpr int kBand = 32;  // rows per chunk
  int8_t* const support_of = support.data();
  context.ParallelFor(0, h, kBand, [&](int y0, int y1) {
    for (size_t i = static_cast<size_t>(y0) * w; i < static_cast<size_t>(y1) * w; ++i) {
      const Eigen::Vector3f& p = points[i];
      if (!OrganizedCloud::Valid(p)) continue;
      float best = hi;
      int8_t on = -1;
      for (size_t s = 0; s < plane_count; ++s) {
        if (below_list[s]) continue;
        const SupportPlane& plane = plane_list[s];
        const float height = plane.HeightOf(p);
        if (height < lo || height >= best) continue;
        if (!hull_list[s].Inside(plane.PlaneCoordinates(p))) continue;
        best = height;
        on = static_cast<int8_t>(s);
      }
      support_of[i] = on;
    }
  });
  // The rows that hold candidates: the scans below skip the others.
  size_t first_candidate = n, last_candidate = 0;
  for (size_t i = 0; i < n; ++i) {
    if (support[i] >= 0) {
      first_candidate = i;
      break;
    }
  }
  for (size_t i = n; i-- > first_candidate;) {
    if (support[i] >= 0) {
      last_candidate = i;
      break;
    }
  }
  if (first_candidate == n) return Status::Ok();  // nothing stands on a support
  const int y_first = static_cast<int>(first_candidate / w),
            y_last = static_cast<int>(last_candidate / w);
  if (context.ShouldStop()) return Cancelled("OrganizedClusters: told to stop");

  const float jump_1m = static_cast<float>(depth_jump_m_);
  auto continuous = [&](size_t a, size_t b, float scale) {
    const float z = pts[a].z();
    return std::abs(pts[a].z() - pts[b].z()) < scale * std::max(0.004f, jump_1m * z * z);
  };
  // 2. Concave creases: pixels whose neighbours k pixels either side turn towards each other.
  const int k = std::max(1, crease_offset_px_);
  const float concavity = static_cast<float>(concavity_);
  // Creases, components and labels are of candidates only: they span the candidates' pixels
  // (index i - first_candidate).
  const size_t span = last_candidate - first_candidate + 1;
  std::vector<char> crease(span, 0);
  std::vector<size_t> pending;  // the crease pixels, in scan order, for step 4
  auto concave = [&](size_t a, size_t b) {
    if (support[a] < 0 || support[b] < 0) return false;
    const Eigen::Vector3f& na = nrm[a];
    const Eigen::Vector3f& nb = nrm[b];
    if (na.z() != na.z() || nb.z() != nb.z()) return false;
    if (!continuous(a, b, static_cast<float>(2 * k))) return false;
    const Eigen::Vector3f d = pts[b] - pts[a];
    const float len = d.norm();
    return len > 0.f && (nb - na).dot(d) < -concavity * len;
  };
  {
    const int crease_y0 = std::max(k, y_first), crease_y1 = std::min(h - k, y_last + 1);
    // Each band's crease pixels apart, joined in band order: the scan order.
    std::vector<std::vector<size_t>> band_pending(
        static_cast<size_t>(std::max(0, crease_y1 - crease_y0) + kBand - 1) / kBand);
    context.ParallelFor(crease_y0, crease_y1, kBand, [&](int y0, int y1) {
      std::vector<size_t>& found = band_pending[(y0 - crease_y0) / kBand];
      for (int y = y0; y < y1; ++y) {
        for (int x = k; x < w - k; ++x) {
          const size_t i = static_cast<size_t>(y) * w + x;
          if (support[i] < 0) continue;
          if (concave(i - k, i + k) ||
              concave(i - static_cast<size_t>(k) * w, i + static_cast<size_t>(k) * w)) {
            crease[i - first_candidate] = 1;
            found.push_back(i);
          }
        }
      }
    });
    for (const auto& band : band_pending) pending.insert(pending.end(), band.begin(), band.end());
  }
  // 3. Connected components of the candidates off the creases. Bands of rows are joined on both
  // cores, each within itself (its joins touch only its own pixels' entries), then each band to
  // the next along their border. Roots come out the same in any order of joins: the first pixel
  // of the component (union by index).
  UnionFind components(static_cast<int>(span));
  const int offset = static_cast<int>(first_candidate);
  auto join_row = [&](int y, bool right, bool down) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (support[i] < 0 || crease[i - first_candidate]) continue;
      if (right && x + 1 < w && support[i + 1] == support[i] && !crease[i + 1 - first_candidate] &&
          continuous(i, i + 1, 1.f)) {
        components.Join(static_cast<int>(i) - offset, static_cast<int>(i + 1) - offset);
      }
      if (down && y + 1 < h && support[i + w] == support[i] && !crease[i + w - first_candidate] &&
          continuous(i, i + w, 1.f)) {
        components.Join(static_cast<int>(i) - offset, static_cast<int>(i + w) - offset);
      }
    }
  };
  context.ParallelFor(y_first, y_last + 1, kBand, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) join_row(y, true, y + 1 < y1);
  });
  // Each band's last row to the first of the next (below y_last no pixel is a candidate).
  for (int y = y_first + kBand - 1; y < y_last; y += kBand) join_row(y, false, true);
  // label[i - first_candidate]: the root (first pixel) of pixel i's component, -1 for none.
  std::vector<int32_t> label(span, -1);
  auto label_at = [&](size_t i) -> int32_t {
    return i >= first_candidate && i <= last_candidate ? label[i - first_candidate] : -1;
  };
  // Root() only reads, so the bands look up their roots at the same time.
  context.ParallelFor(y_first, y_last + 1, kBand, [&](int y0, int y1) {
    const size_t from = std::max(first_candidate, static_cast<size_t>(y0) * w);
    const size_t to = std::min(last_candidate + 1, static_cast<size_t>(y1) * w);
    for (size_t i = from; i < to; ++i) {
      if (support[i] >= 0 && !crease[i - first_candidate]) {
        label[i - first_candidate] = components.Root(static_cast<int>(i) - offset) + offset;
      }
    }
  });
  // 4. Crease pixels join a continuous neighbouring component, growing inwards from both sides.
  for (int pass = 0; pass <= k + 1 && !pending.empty(); ++pass) {
    std::vector<std::pair<size_t, int32_t>> assigned;
    std::vector<size_t> still;
    for (size_t i : pending) {
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      int32_t found = -1;
      const size_t neighbours[4] = {x > 0 ? i - 1 : i, x + 1 < w ? i + 1 : i, y > 0 ? i - w : i,
                                    y + 1 < h ? i + w : i};
      for (size_t j : neighbours) {
        if (j != i && label_at(j) >= 0 && support[j] == support[i] && continuous(i, j, 1.f)) {
          found = label_at(j);
          break;
        }
      }
      if (found >= 0) {
        assigned.emplace_back(i, found);
      } else {
        still.push_back(i);
      }
    }
    for (const auto& [i, l] : assigned) label[i - first_candidate] = l;
    pending.swap(still);
  }
  if (context.ShouldStop()) return Cancelled("OrganizedClusters: told to stop");

  // 5. Parts: pixels per component, in scan order; small and flat ones dropped.
  // Roots are candidate pixels (a component's first), so the table spans the candidates only.
  std::vector<int32_t> part_of_root(last_candidate - first_candidate + 1, -1);
  std::vector<ClusterPart> parts;
  for (size_t i = first_candidate; i <= last_candidate; ++i) {
    const int32_t root = label[i - first_candidate];
    if (root < 0) continue;
    int32_t& part = part_of_root[static_cast<size_t>(root) - first_candidate];
    if (part < 0) {
      part = static_cast<int32_t>(parts.size());
      parts.emplace_back();
      parts.back().support = support[i];
    }
    parts[part].pixels.push_back(static_cast<int32_t>(i));
  }
  const auto rgb = cas.View<RgbImage>(kRgbView);
  // Parts apart, on both cores (see step 1).
  context.ParallelFor(0, static_cast<int>(parts.size()), 1, [&](int p0, int p1) {
    for (int p = p0; p < p1; ++p) ComputePartStats(*cloud, rgb.get(), planes->planes, parts[p]);
  });
  if (merge_creases_) {
    std::vector<int32_t> part_of_pixel(n, -1);
    for (size_t p = 0; p < parts.size(); ++p) {
      for (int32_t i : parts[p].pixels) part_of_pixel[i] = static_cast<int32_t>(p);
    }
    MergeCreaseFragments(*cloud, jump_1m, static_cast<size_t>(fragment_points_), part_of_pixel,
                         parts);
  }
  if (merge_creases_) MergeSharedFootprints(*cloud, 0.015f, parts);
  if (merge_occluded_) MergeOccludedParts(*cloud, static_cast<size_t>(min_points_), parts);
  if (merge_creases_)
    AbsorbNearbyFragments(*cloud, 2 * static_cast<size_t>(fragment_points_), parts);

  // 6. Furniture: a wall rising behind a floor or a shelf's side and back panels run on, depth
  // continuous, into surface that is neither a support nor a candidate of the same support (above
  // `max_height_m`, or standing on another support). An object ends at its outline: at depth
  // jumps, at its support, at its own top (a support itself when it is large) or at neighbours.
  std::vector<int8_t> inlier_of(n, -1);
  for (size_t s = 0; s < planes->planes.size(); ++s) {
    for (int32_t i : planes->planes[s].inlier_pixels) inlier_of[i] = static_cast<int8_t>(s);
  }
  // Each part's pixels back in ascending order (merges appended them) by one scan of the frame,
  // cheaper than sorting every part.
  // Only the span of the parts' pixels is scanned; owner[i - first] is the part of pixel i.
  int32_t first = static_cast<int32_t>(n), last = -1;
  for (const ClusterPart& part : parts) {
    for (int32_t i : part.pixels) {
      first = std::min(first, i);
      last = std::max(last, i);
    }
  }
  std::vector<int32_t> owner(last >= first ? static_cast<size_t>(last - first + 1) : 0, -1);
  for (size_t p = 0; p < parts.size(); ++p) {
    for (int32_t i : parts[p].pixels) owner[i - first] = static_cast<int32_t>(p);
    parts[p].pixels.clear();
  }
  for (int32_t i = first; i <= last; ++i) {
    if (owner[i - first] >= 0) parts[owner[i - first]].pixels.push_back(i);
  }
  auto in_part = [&](int32_t i) { return i >= first && i <= last && owner[i - first] >= 0; };
  // A wall or panel runs on in its own plane, and it is not level; an object touching one (a box
  // pushed against a shelf's back panel) meets it at a crease, and the level top of a product
  // runs on into the tops of those behind it, beyond what is seen of the floor.
  const Eigen::Vector3f up = planes->up_C;
  auto wall_continues = [&](int32_t i, int32_t j) {
    if (nrm[j].z() != nrm[j].z()) return true;
    return std::abs(nrm[j].dot(up)) < kLevelCos && !(nrm[i].dot(nrm[j]) < kSameSurfaceCos);
  };
  // Beyond what is seen of the support, surface no higher than the top of a part that shows a level
  // top is more of a row of products (the side faces of the boxes behind a shelf's front box, in
  // one plane with its own), not a panel: a panel shows no level top of its own. The front cereal
  // box of a row of three, whose floor is seen only in front of it, counted as furniture (22% of
  // its outline ran on into its row's side faces).
  auto row_behind = [&](const ClusterPart& part, bool has_top, int32_t j) {
    if (!has_top || support[j] >= 0) return false;
    const float height = planes->planes[part.support].HeightOf(pts[j]);
    return height >= lo && height <= part.top_height_m + kRowTopMargin_m;
  };
  // Whether the part shows a level top: pixels facing up within kTopBand_m of its highest point.
  auto HasTop = [&](const ClusterPart& part) {
    const SupportPlane& plane = planes->planes[part.support];
    size_t level = 0;
    for (int32_t i : part.pixels) {
      if (nrm[i].dot(up) > kLevelCos && plane.HeightOf(pts[i]) > part.top_height_m - kTopBand_m) {
        ++level;
      }
    }
    return static_cast<double>(level) >= kMinTopShare * static_cast<double>(part.pixels.size());
  };
  // `candidates_of` is the support whose candidates make the part: the one beneath a board seen
  // from below when the part moved onto the board (StandsOnBoard below); its other candidates
  // around the part (the board's front face) are no surface beyond the part either.
  auto ContinuesBeyondSupport = [&](const ClusterPart& part, int candidates_of) {
    const bool has_top = HasTop(part);
    size_t links = 0, foreign = 0;
    for (int32_t i : part.pixels) {
      const int x = i % w, y = i / w;
      const int32_t neighbours[4] = {x > 0 ? i - 1 : -1, x + 1 < w ? i + 1 : -1, y > 0 ? i - w : -1,
                                     y + 1 < h ? i + w : -1};
      for (int32_t j : neighbours) {
        if (j < 0 || in_part(j)) continue;
        ++links;
        if (!OrganizedCloud::Valid(pts[j]) || inlier_of[j] >= 0 || support[j] == part.support ||
            support[j] == candidates_of || !continuous(i, j, 1.f) || !wall_continues(i, j) ||
            row_behind(part, has_top, j)) {
          continue;
        }
        ++foreign;
      }
    }
    return foreign > static_cast<size_t>(foreign_share_ * static_cast<double>(links));
  };
  // A part whose lowest points lie above the top of a board seen from below, over the board, stands
  // on it, not on the support beneath: the board is between them. (Pasta boxes on the shelf's top
  // floor, above the camera, stood 40 cm above the floor below and came out "big".)
  auto StandsOnBoard = [&](ClusterPart& part) {
    const Eigen::Vector3f& c = part.centroid_C;
    int best = -1;
    float best_low = 0.f;
    for (size_t s = 0; s < planes->planes.size(); ++s) {
      const SupportPlane& board = planes->planes[s];
      if (!from_below[s] || board.HeightOf(c) >= planes->planes[part.support].HeightOf(c)) continue;
      if (!hulls[s].Inside(board.PlaneCoordinates(c))) continue;
      const float low = LowHeight(*cloud, board, part);
      if (low < 0.f || (best >= 0 && low >= best_low)) continue;
      best = static_cast<int>(s);
      best_low = low;
    }
    if (best >= 0) part.support = best;
  };
  // Whether a part is an object: each part is judged on its own (reading only the frame, the
  // owners of the pixels and itself), so the parts are judged on both cores, and the objects are
  // added in part order.
  auto IsObject = [&](ClusterPart& part) {
    if (part.pixels.size() < static_cast<size_t>(min_points_)) return false;
    ComputePartStats(*cloud, rgb.get(), planes->planes, part);  // of the merged part
    const int candidates_of = part.support;
    StandsOnBoard(part);
    // The stats are a function of the pixels and the support: they change only with the support.
    if (part.support != candidates_of) ComputePartStats(*cloud, rgb.get(), planes->planes, part);
    const float needed_m = static_cast<float>(min_object_height_m_);
    if (RobustTop(*cloud, planes->planes[part.support], part, 2 * needed_m) < needed_m) {
      return false;
    }
    if (part.footprint_radius_m > max_footprint_radius_m_) return false;
    if (PlatesAlongTheView(*cloud, planes->planes[part.support], part)) return false;
    if (ContinuesBeyondSupport(part, candidates_of)) return false;
    if (MostlyOnAnotherSupport(part.pixels, part.support, inlier_of)) return false;
    // Boards seen from below show no floor behind what stands on them: their hull is the strip of
    // their front edge.
    return from_below[part.support] ||
           !SupportsBackdrop(*cloud, *normals, planes->planes[part.support], part.pixels) ||
           HasTop(part);
  };
  std::vector<char> is_object(parts.size(), 0);
  context.ParallelFor(0, static_cast<int>(parts.size()), 1, [&](int p0, int p1) {
    for (int p = p0; p < p1; ++p) is_object[p] = IsObject(parts[p]) ? 1 : 0;
  });
  for (size_t p = 0; p < parts.size(); ++p) {
    if (!is_object[p]) continue;
    ClusterPart& part = parts[p];
    Hypothesis& hyp = cas.AddHypothesis(std::move(part.pixels));
    Cluster cluster;
    cluster.source = "OrganizedClusters";
    cluster.centroid_C = part.centroid_C.cast<double>();
    cluster.support_index = part.support;
    hyp.Add(std::move(cluster));
  }
  return Status::Ok();
}

}  // namespace sherlock
