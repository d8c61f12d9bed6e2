#include "annotators/annotation/geometry_annotator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "annotators/common/support_of.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// Support samples around a hypothesis below which its level is the fitted plane's instead.
constexpr size_t kMinLevelSamples = 20;
// A support sample counts for the level when its normal is within about 25 degrees of up: the
// front face of a shelf floor lies within the inlier distance of its top but is not where
// anything stands.
constexpr float kMinLevelNormalCos = 0.9f;

// The top test: a hypothesis's highest points are those within kTopBand_m of its top; from each
// (at most kMaxTopSamples of them) it walks up the image as far as kWalkUp_m along world up
// would go, looking for a jump in depth of kDepthJump_m or more.
constexpr float kTopBand_m = 0.01f;
constexpr float kWalkUp_m = 0.06f;
constexpr float kDepthJump_m = 0.03f;
constexpr size_t kMaxTopSamples = 200;

}  // namespace

bool GeometryAnnotator::TopOccluded(const std::vector<int32_t>& pixels, const OrganizedCloud& cloud,
                                    const Intrinsics& intrinsics, const Eigen::Vector3f& up_C,
                                    float top_level) {
  std::vector<int32_t> highest;
  for (int32_t i : pixels) {
    const Eigen::Vector3f& p = cloud.points_C[i];
    if (OrganizedCloud::Valid(p) && up_C.dot(p) >= top_level - kTopBand_m) highest.push_back(i);
  }
  const size_t step = std::max<size_t>(1, highest.size() / kMaxTopSamples);
  int hidden = 0, open = 0;
  for (size_t k = 0; k < highest.size(); k += step) {
    const Eigen::Vector3f& p = cloud.points_C[highest[k]];
    const Eigen::Vector3f end = p + kWalkUp_m * up_C;
    if (end.z() <= 0.f) continue;
    const Eigen::Vector2f from(static_cast<float>(highest[k] % cloud.width),
                               static_cast<float>(highest[k] / cloud.width));
    const Eigen::Vector2f to = intrinsics.Project(end);
    const int steps = static_cast<int>(std::ceil((to - from).norm()));
    // Walk up the image from the point over whatever continues its surface (the rest of the
    // hypothesis, a neck the segmenter left apart), until the depth jumps: nearer is an occluder,
    // farther is what is behind an open top.
    float depth = p.norm();
    for (int n = 1; n <= steps; ++n) {
      const Eigen::Vector2f at = from + (to - from) * (static_cast<float>(n) / steps);
      const int x = static_cast<int>(std::lround(at.x())),
                y = static_cast<int>(std::lround(at.y()));
      if (x < 0 || y < 0 || x >= cloud.width || y >= cloud.height) {
        ++hidden;  // the frame's edge cuts it
        break;
      }
      const Eigen::Vector3f& q = cloud.points_C[static_cast<size_t>(y) * cloud.width + x];
      if (!OrganizedCloud::Valid(q)) continue;  // a depth shadow says nothing
      const float d = q.norm();
      if (d < depth - kDepthJump_m) {
        ++hidden;
        break;
      }
      if (d > depth + kDepthJump_m) {
        ++open;
        break;
      }
      depth = d;
    }
  }
  return hidden > open;
}

float GeometryAnnotator::SupportLevel(const SupportPlane& plane, const OrganizedCloud& cloud,
                                      const NormalMap& normals, const Roi& roi,
                                      const Eigen::Vector3f& up_C, const Eigen::Vector3f& near_C) {
  const int margin = std::max(10, std::max(roi.width, roi.height) / 2);
  const int x0 = std::max(0, roi.x - margin),
            x1 = std::min(cloud.width, roi.x + roi.width + margin);
  const int y0 = std::max(0, roi.y - margin);
  const int y1 = std::min(cloud.height, roi.y + roi.height + margin);
  // At most about 48 x 48 samples: a median needs no more, and a plate's surroundings hold 100k.
  const int step = std::max(1, std::max(x1 - x0, y1 - y0) / 48);
  std::vector<float> levels;
  const std::vector<int32_t>& inliers = plane.inlier_pixels;
  for (int y = y0; y < y1 && x0 < x1; y += step) {
    const int32_t first = y * cloud.width + x0, last = y * cloud.width + x1;
    const size_t begin = static_cast<size_t>(
        std::lower_bound(inliers.begin(), inliers.end(), first) - inliers.begin());
    for (size_t k = begin; k < inliers.size() && inliers[k] < last; k += step) {
      const Eigen::Vector3f& p = cloud.points_C[inliers[k]];
      const Eigen::Vector3f& n = normals.normals_C[inliers[k]];
      if (!OrganizedCloud::Valid(p) || !(n.dot(up_C) > kMinLevelNormalCos)) continue;
      levels.push_back(up_C.dot(p));
    }
  }
  if (levels.size() >= kMinLevelSamples) {
    const auto middle = levels.begin() + static_cast<std::ptrdiff_t>(levels.size() / 2);
    std::nth_element(levels.begin(), middle, levels.end());
    return *middle;
  }
  // The fitted plane where a line along up through `near_C` meets it.
  const float along = plane.normal_C.dot(up_C);
  return up_C.dot(near_C) - plane.HeightOf(near_C) / along;
}

std::string GeometryAnnotator::SizeOf(double largest_extent_m) {
  if (largest_extent_m < kSmallBelow_m) return "small";
  if (largest_extent_m < kMediumBelow_m) return "medium";
  return "big";
}

const AnnotatorDescriptor& GeometryAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "Geometry",
      .doc = "oriented bounding box on the support, pose, volume and size class per hypothesis",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView, kPlanesView},
      .input_annotations = {"Cluster"},
      .outputs = {{"Geometry", false, {}},
                  {"Pose", false, {}},
                  {"SemanticSize", false, {"small", "medium", "big"}}},
      .capabilities = {"depth"},
      .cost_ms = 0.5,
  };
  return d;
}

GeometryAnnotator::GeometryAnnotator(const ParameterMap& /*params*/) {}

Status GeometryAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || normals == nullptr || planes == nullptr) {
    return FailedPrecondition("Geometry: needs the cloud, normals and planes views");
  }
  const std::optional<Eigen::Isometry3d>& X_WC = cas.frame().X_WC;
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("Geometry: told to stop");
    const SupportPlane* plane = SupportOf(hyp, *planes);
    if (plane == nullptr) continue;
    // Heights along the world's up when the camera pose gives it, else along the support's
    // normal. A support seen as a strip (a shelf floor under its products) is fitted a degree or
    // two off level, which alone put the top of a can 30 cm behind the strip's centroid 12 mm low.
    const Eigen::Vector3f z_C = planes->up_from_pose ? planes->up_C : plane->normal_C;
    const Eigen::Vector3f u_C = (plane->axis_u_C - plane->axis_u_C.dot(z_C) * z_C).normalized();
    const Eigen::Vector3f v_C = z_C.cross(u_C);
    const Cluster* cluster = hyp.Get<Cluster>();
    const Eigen::Vector3f near_C =
        cluster != nullptr ? cluster->centroid_C.cast<float>() : plane->centroid_C;
    const float level = SupportLevel(*plane, *cloud, *normals, hyp.roi(), z_C, near_C);
    std::vector<cv::Point2f> uv;
    uv.reserve(hyp.pixels().size());
    float top = 0.f;
    // The rectangle from at most ~3000 points (its cost grows with the count); the top from all.
    const size_t stride = std::max<size_t>(1, hyp.pixels().size() / 3000);
    for (size_t k = 0; k < hyp.pixels().size(); ++k) {
      const Eigen::Vector3f& p = cloud->points_C[hyp.pixels()[k]];
      if (!OrganizedCloud::Valid(p)) continue;
      top = std::max(top, z_C.dot(p) - level);
      if (k % stride != 0) continue;
      const Eigen::Vector3f d = p - plane->centroid_C;
      uv.emplace_back(u_C.dot(d), v_C.dot(d));
    }
    // Nothing of it above the support (a drawer's handle, below the counter top): it does not
    // stand there, and a box on the support would put it where it is not.
    if (uv.size() < 3 || top <= 0.f) continue;
    const cv::RotatedRect rect = cv::minAreaRect(uv);
    const float angle = static_cast<float>(rect.angle * M_PI / 180.0);
    const Eigen::Vector3f x_C = std::cos(angle) * u_C + std::sin(angle) * v_C;
    const Eigen::Vector3f y_C = z_C.cross(x_C);
    Eigen::Vector3f base_C = plane->centroid_C + rect.center.x * u_C + rect.center.y * v_C;
    base_C += (level - z_C.dot(base_C)) * z_C;
    Geometry geometry;
    geometry.source = "Geometry";
    geometry.center_C = (base_C + 0.5f * top * z_C).cast<double>();
    Eigen::Matrix3d R_CO;
    R_CO << x_C.cast<double>(), y_C.cast<double>(), z_C.cast<double>();
    geometry.orientation_C = Eigen::Quaterniond(R_CO).normalized();
    geometry.extent_m = Eigen::Vector3d(rect.size.width, rect.size.height, top);
    geometry.volume_m3 = geometry.extent_m.prod();
    geometry.height_above_support_m = top;
    Pose pose;
    pose.source = "Geometry";
    pose.X_CO.linear() = R_CO;
    pose.X_CO.translation() = geometry.center_C;
    if (X_WC) {
      pose.has_world = true;
      pose.X_WO = *X_WC * pose.X_CO;
    }
    SemanticSize size;
    size.source = "Geometry";
    size.size = SizeOf(geometry.extent_m.maxCoeff());
    size.scores[size.size] = 1.0;
    // A hidden top makes the height a lower bound: the size may be a class larger than it says
    // (never smaller). The matcher sees both words. The belief state's fusion takes the word
    // alone, and its learned table for Geometry, not the vote's confidence, says how far to trust
    // it.
    if (size.size != "big" &&
        TopOccluded(hyp.pixels(), *cloud, cas.frame().intrinsics, z_C, level + top)) {
      size.confidence = kTopOccludedConfidence;
      size.scores[size.size] = kTopOccludedConfidence;
      size.scores[size.size == "small" ? "medium" : "big"] = 1.0 - kTopOccludedConfidence;
    }
    hyp.Add(std::move(geometry));
    hyp.Add(std::move(pose));
    hyp.Add(std::move(size));
  }
  return Status::Ok();
}

}  // namespace sherlock
