#include "annotators/annotation/geometry_annotator.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "annotators/common/support_of.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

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
      .input_views = {kCloudView, kPlanesView},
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
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || planes == nullptr) {
    return FailedPrecondition("Geometry: needs the cloud and planes views");
  }
  const std::optional<Eigen::Isometry3d>& X_WC = cas.frame().X_WC;
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("Geometry: told to stop");
    const SupportPlane* plane = SupportOf(hyp, *planes);
    if (plane == nullptr) continue;
    std::vector<cv::Point2f> uv;
    uv.reserve(hyp.pixels().size());
    float top = 0.f;
    // The rectangle from at most ~3000 points (its cost grows with the count); the top from all.
    const size_t stride = std::max<size_t>(1, hyp.pixels().size() / 3000);
    for (size_t k = 0; k < hyp.pixels().size(); ++k) {
      const Eigen::Vector3f& p = cloud->points_C[hyp.pixels()[k]];
      if (!OrganizedCloud::Valid(p)) continue;
      top = std::max(top, plane->HeightOf(p));
      if (k % stride != 0) continue;
      const Eigen::Vector2f q = plane->PlaneCoordinates(p);
      uv.emplace_back(q.x(), q.y());
    }
    // Nothing of it above the support (a drawer's handle, below the counter top): it does not
    // stand there, and a box on the support would put it where it is not.
    if (uv.size() < 3 || top <= 0.f) continue;
    const cv::RotatedRect rect = cv::minAreaRect(uv);
    const float angle = static_cast<float>(rect.angle * M_PI / 180.0);
    const Eigen::Vector3f x_C =
        std::cos(angle) * plane->axis_u_C + std::sin(angle) * plane->axis_v_C;
    const Eigen::Vector3f z_C = plane->normal_C;
    const Eigen::Vector3f y_C = z_C.cross(x_C);
    const Eigen::Vector3f base_C =
        plane->centroid_C + rect.center.x * plane->axis_u_C + rect.center.y * plane->axis_v_C;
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
    hyp.Add(std::move(geometry));
    hyp.Add(std::move(pose));
    hyp.Add(std::move(size));
  }
  return Status::Ok();
}

}  // namespace sherlock
