#include "annotators/annotation/shape_annotator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "annotators/common/support_of.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

constexpr size_t kMaxPoints = 400;

// The fits count their inliers four points at a time with GCC/Clang vector extensions (SSE2 on
// x86-64, NEON on arm64, plain code elsewhere). Each lane does exactly the scalar arithmetic of
// the per-point test (Eigen's for these 2-vectors: x then y, no fused multiply-add), so the counts
// are those of a loop over the points.
typedef float F4 __attribute__((vector_size(16)));
typedef int32_t I4 __attribute__((vector_size(16)));

F4 Splat(float v) { return F4{v, v, v, v}; }
F4 Abs(F4 v) { return std::bit_cast<F4>(std::bit_cast<I4>(v) & 0x7fffffff); }
#if defined(__SSE2__)
F4 Sqrt(F4 v) { return _mm_sqrt_ps(v); }
#else
F4 Sqrt(F4 v) { return F4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])}; }
#endif
int Lanes(I4 mask) { return -(mask[0] + mask[1] + mask[2] + mask[3]); }  // true lanes are -1

// The points and their normals, four to a block; `in` marks the lanes that hold a point (the last
// block's padding is zero and out). BestLine narrows `in` to the points not yet used.
struct Blocks {
  std::vector<F4> x, y, nx, ny;
  std::vector<I4> in;
  bool has_normals = false;

  Blocks(const std::vector<Eigen::Vector2f>& uv, const std::vector<Eigen::Vector2f>& normals)
      : has_normals(!normals.empty()) {
    const size_t n = (uv.size() + 3) / 4;
    x.assign(n, Splat(0.f)), y.assign(n, Splat(0.f)), nx.assign(n, Splat(0.f));
    ny.assign(n, Splat(0.f)), in.assign(n, I4{0, 0, 0, 0});
    for (size_t k = 0; k < uv.size(); ++k) {
      x[k / 4][k % 4] = uv[k].x(), y[k / 4][k % 4] = uv[k].y(), in[k / 4][k % 4] = -1;
      if (has_normals) nx[k / 4][k % 4] = normals[k].x(), ny[k / 4][k % 4] = normals[k].y();
    }
  }
  void Unused(const std::vector<char>& used) {
    for (size_t k = 0; k < used.size(); ++k) in[k / 4][k % 4] = used[k] ? 0 : -1;
  }
};

bool Circle(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2f& c,
            Eigen::Vector2f& center, float& radius) {
  const float d =
      2.f * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if (std::abs(d) < 1e-9f) return false;
  const float a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = c.squaredNorm();
  center = {(a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / d,
            (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / d};
  radius = (a - center).norm();
  return true;
}

// Best line by RANSAC among the points not yet `used`; marks its inliers used, returns their count
// and its unit normal in `normal`. With `across` set, only lines at right angles to the line whose
// normal it is (within kCornerToleranceDeg) count: the visible faces of a box meet at a right
// angle, while two lines that follow an arc meet at a shallow one and would otherwise out-score the
// circle on the short arc a cylinder shows from the front.
constexpr float kCornerToleranceDeg = 25.f;

// With normals, a point counts for a line only when its own normal (projected onto the support)
// is within kLineNormalDeg of the line's: a box face's points share its normal, while the points
// of a cylinder's arc that lie near a chord turn through the arc's whole angle. A point counts
// for a circle only when its normal is within kCircleNormalDeg of the radius through it.
constexpr float kLineNormalDeg = 20.f;
constexpr float kCircleNormalDeg = 30.f;

float CosOfDeg(float deg) { return std::cos(deg * static_cast<float>(M_PI) / 180.f); }

// Whether point k's normal agrees with direction `d` (unit), either way round; always true
// without normals.
bool Agrees(const std::vector<Eigen::Vector2f>& normals, size_t k, const Eigen::Vector2f& d,
            float min_cos) {
  return normals.empty() || std::abs(normals[k].dot(d)) >= min_cos;
}

size_t BestLine(const std::vector<Eigen::Vector2f>& uv, const std::vector<Eigen::Vector2f>& normals,
                Blocks& blocks, std::vector<char>& used, float inlier, int iterations,
                std::mt19937& rng, const Eigen::Vector2f* across, Eigen::Vector2f& normal) {
  static const float kMinNormalCos = CosOfDeg(kLineNormalDeg);
  static const float kMaxCos = std::sin(kCornerToleranceDeg * static_cast<float>(M_PI) / 180.f);
  std::uniform_int_distribution<size_t> pick(0, uv.size() - 1);
  blocks.Unused(used);
  const F4 in_dist = Splat(inlier), min_cos = Splat(kMinNormalCos);
  size_t best = 0;
  Eigen::Vector2f best_p = Eigen::Vector2f::Zero(), best_n = Eigen::Vector2f::Zero();
  for (int it = 0; it < iterations; ++it) {
    const size_t i = pick(rng), j = pick(rng);
    if (i == j || used[i] || used[j]) continue;
    const Eigen::Vector2f dir = uv[j] - uv[i];
    if (dir.norm() < 1e-4f) continue;
    const Eigen::Vector2f n = Eigen::Vector2f(-dir.y(), dir.x()).normalized();
    if (across != nullptr && std::abs(n.dot(*across)) > kMaxCos) continue;
    // Per point: !used[k] && |n.(uv[k] - uv[i])| < inlier && Agrees(normals, k, n, ...).
    const F4 n0 = Splat(n.x()), n1 = Splat(n.y()), p0 = Splat(uv[i].x()), p1 = Splat(uv[i].y());
    size_t count = 0;
    for (size_t b = 0; b < blocks.x.size(); ++b) {
      I4 ok = blocks.in[b] & (Abs(n0 * (blocks.x[b] - p0) + n1 * (blocks.y[b] - p1)) < in_dist);
      if (blocks.has_normals) ok &= Abs(blocks.nx[b] * n0 + blocks.ny[b] * n1) >= min_cos;
      count += static_cast<size_t>(Lanes(ok));
    }
    if (count > best) best = count, best_p = uv[i], best_n = n;
  }
  for (size_t k = 0; k < uv.size() && best > 0; ++k) {
    if (!used[k] && std::abs(best_n.dot(uv[k] - best_p)) < inlier &&
        Agrees(normals, k, best_n, kMinNormalCos)) {
      used[k] = 1;
    }
  }
  normal = best_n;
  return best;
}

}  // namespace

ShapeAnnotator::Fits ShapeAnnotator::FitPrimitives(const std::vector<Eigen::Vector2f>& uv,
                                                   const std::vector<Eigen::Vector2f>& normals,
                                                   double inlier_m, int iterations, unsigned seed) {
  static const float kMinRadialCos = CosOfDeg(kCircleNormalDeg);
  Fits fits;
  if (uv.size() < 10 || (!normals.empty() && normals.size() != uv.size())) return fits;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, uv.size() - 1);
  const float inlier = static_cast<float>(inlier_m);
  Blocks blocks(uv, normals);
  const F4 in_dist = Splat(inlier), min_cos = Splat(kMinRadialCos);
  size_t best = 0;
  for (int it = 0; it < iterations; ++it) {
    Eigen::Vector2f center;
    float radius;
    if (!Circle(uv[pick(rng)], uv[pick(rng)], uv[pick(rng)], center, radius)) continue;
    if (radius < 0.01f || radius > 0.3f) continue;
    // Per point, r = uv[k] - center and d = |r|: |d - radius| < inlier && d > 0 &&
    // Agrees(normals, k, r / d, ...).
    const F4 c0 = Splat(center.x()), c1 = Splat(center.y()), rad = Splat(radius);
    size_t count = 0;
    for (size_t b = 0; b < blocks.x.size(); ++b) {
      const F4 r0 = blocks.x[b] - c0, r1 = blocks.y[b] - c1;
      const F4 d = Sqrt(r0 * r0 + r1 * r1);
      I4 ok = blocks.in[b] & (Abs(d - rad) < in_dist) & (d > Splat(0.f));
      if (blocks.has_normals)
        ok &= Abs(blocks.nx[b] * (r0 / d) + blocks.ny[b] * (r1 / d)) >= min_cos;
      count += static_cast<size_t>(Lanes(ok));
    }
    if (count > best) best = count, fits.circle_radius_m = radius;
  }
  const double n = static_cast<double>(uv.size());
  fits.circle = static_cast<double>(best) / n;
  std::vector<char> used(uv.size(), 0);
  Eigen::Vector2f first_n, second_n;
  const size_t first =
      BestLine(uv, normals, blocks, used, inlier, iterations, rng, nullptr, first_n);
  const size_t second =
      first > 0 ? BestLine(uv, normals, blocks, used, inlier, iterations, rng, &first_n, second_n)
                : 0;
  fits.lines = static_cast<double>(first + second) / n;
  return fits;
}

const AnnotatorDescriptor& ShapeAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "Shape",
      .doc =
          "primitive shape (box, round, flat) from RANSAC circle and line fits on the "
          "projection onto the support",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView, kPlanesView},
      .input_annotations = {"Geometry"},
      .outputs = {{"Shape", false, {"box", "round", "flat"}}},
      .capabilities = {"depth"},
      .parameters = {{"flat_height_m", ParameterType::kDouble, 0.03,
                      "objects lower than this (and than a fifth of their footprint) are flat"},
                     {"inlier_m", ParameterType::kDouble, 0.004, "RANSAC inlier distance, metres"},
                     {"round_margin", ParameterType::kDouble, 0.05,
                      "share of points the circle must explain beyond the two lines"},
                     {"iterations", ParameterType::kInt, int64_t{100},
                      "RANSAC iterations per fit"}},
      .cost_ms = 1.0,
  };
  return d;
}

ShapeAnnotator::ShapeAnnotator(const ParameterMap& params)
    : flat_height_m_(params.GetDouble("flat_height_m")),
      inlier_m_(params.GetDouble("inlier_m")),
      round_margin_(params.GetDouble("round_margin")),
      iterations_(static_cast<int>(params.GetInt("iterations"))) {}

Status ShapeAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || normals == nullptr || planes == nullptr) {
    return FailedPrecondition("Shape: needs the cloud, normals and planes views");
  }
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("Shape: told to stop");
    const Geometry* geometry = hyp.Get<Geometry>();
    const SupportPlane* plane = SupportOf(hyp, *planes);
    if (geometry == nullptr || plane == nullptr) continue;
    Shape shape;
    shape.source = "Shape";
    const double height = geometry->extent_m.z();
    const double footprint = std::max(geometry->extent_m.x(), geometry->extent_m.y());
    if (height < flat_height_m_ && height < 0.2 * footprint) {
      shape.shape = "flat";
      shape.scores = {{"flat", 1.0}, {"box", 0.0}, {"round", 0.0}};
      hyp.Add(std::move(shape));
      continue;
    }
    std::vector<Eigen::Vector2f> sides, side_normals;
    const size_t stride = std::max<size_t>(1, hyp.pixels().size() / (4 * kMaxPoints));
    for (size_t k = 0; k < hyp.pixels().size(); k += stride) {
      const int32_t i = hyp.pixels()[k];
      const Eigen::Vector3f& p = cloud->points_C[i];
      const Eigen::Vector3f& n = normals->normals_C[i];
      if (!OrganizedCloud::Valid(p) || n.z() != n.z() || std::abs(n.dot(plane->normal_C)) > 0.5f) {
        continue;
      }
      sides.push_back(plane->PlaneCoordinates(p));
      side_normals.push_back(
          Eigen::Vector2f(plane->axis_u_C.dot(n), plane->axis_v_C.dot(n)).normalized());
    }
    if (sides.size() > kMaxPoints) {
      std::vector<Eigen::Vector2f> thinned, thinned_normals;
      const double step = static_cast<double>(sides.size()) / kMaxPoints;
      for (size_t k = 0; k < kMaxPoints; ++k) {
        thinned.push_back(sides[static_cast<size_t>(k * step)]);
        thinned_normals.push_back(side_normals[static_cast<size_t>(k * step)]);
      }
      sides.swap(thinned);
      side_normals.swap(thinned_normals);
    }
    const Fits fits = FitPrimitives(sides, side_normals, inlier_m_, iterations_, 1234u + hyp.id());
    const bool plausible = fits.circle_radius_m < 0.75 * footprint + 0.01;
    const bool round = plausible && fits.circle > fits.lines + round_margin_;
    shape.shape = round ? "round" : "box";
    shape.scores = {{"flat", 0.0}, {"box", fits.lines}, {"round", plausible ? fits.circle : 0.0}};
    shape.confidence = std::clamp(0.5 + std::abs(fits.circle - fits.lines), 0.0, 1.0);
    hyp.Add(std::move(shape));
  }
  return Status::Ok();
}

}  // namespace sherlock
