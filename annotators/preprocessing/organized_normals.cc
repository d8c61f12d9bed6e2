#include "annotators/preprocessing/organized_normals.h"

#include <cmath>
#include <limits>

#include "engine/cas/views.h"

namespace sherlock {

const AnnotatorDescriptor& OrganizedNormalsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "OrganizedNormals",
      .doc = "per-pixel surface normals from image-neighbour differences of the organized cloud",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = false,
      .input_views = {kCloudView},
      .outputs = {{kNormalsView, true, {}}},
      .capabilities = {"depth"},
      .parameters = {{"window", ParameterType::kInt, int64_t{3},
                      "neighbour distance in pixels on each side"},
                     {"max_depth_jump_ratio", ParameterType::kDouble, 0.05,
                      "neighbours whose depth differs by more than this share are not used"}},
      .cost_ms = 3.0,
  };
  return d;
}

OrganizedNormalsAnnotator::OrganizedNormalsAnnotator(const ParameterMap& params)
    : window_(static_cast<int>(params.GetInt("window"))),
      max_depth_jump_ratio_(params.GetDouble("max_depth_jump_ratio")) {}

Status OrganizedNormalsAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return FailedPrecondition("OrganizedNormals: no cloud view");
  if (window_ < 1) return InvalidArgument("OrganizedNormals: window must be at least 1");
  const int w = cloud->width, h = cloud->height, r = window_;
  auto normals = std::make_shared<NormalMap>();
  normals->width = w;
  normals->height = h;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  normals->normals_C.assign(static_cast<size_t>(w) * h, Eigen::Vector3f(nan, nan, nan));
  const float ratio = static_cast<float>(max_depth_jump_ratio_);
  const auto& pts = cloud->points_C;
  for (int y = r; y < h - r; ++y) {
    if ((y & 31) == 0 && context.ShouldStop()) return Cancelled("OrganizedNormals: told to stop");
    for (int x = r; x < w - r; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const Eigen::Vector3f& p = pts[i];
      if (!OrganizedCloud::Valid(p)) continue;
      const float jump = ratio * p.z();
      const Eigen::Vector3f& l = pts[i - r];
      const Eigen::Vector3f& rt = pts[i + r];
      const Eigen::Vector3f& u = pts[i - static_cast<size_t>(r) * w];
      const Eigen::Vector3f& d = pts[i + static_cast<size_t>(r) * w];
      // Use the one-sided difference when one neighbour is missing or across an edge.
      auto ok = [&](const Eigen::Vector3f& q) {
        return OrganizedCloud::Valid(q) && std::abs(q.z() - p.z()) < jump;
      };
      const bool lo = ok(l), ro = ok(rt), uo = ok(u), dn = ok(d);
      if (!(lo || ro) || !(uo || dn)) continue;
      const Eigen::Vector3f dx = (ro ? rt : p) - (lo ? l : p);
      const Eigen::Vector3f dy = (dn ? d : p) - (uo ? u : p);
      Eigen::Vector3f n = dy.cross(dx);
      const float norm = n.norm();
      if (!(norm > 0.f)) continue;
      n /= norm;
      if (n.dot(p) > 0.f) n = -n;  // towards the camera
      normals->normals_C[i] = n;
    }
  }
  cas.SetView<NormalMap>(kNormalsView, std::move(normals));
  return Status::Ok();
}

}  // namespace sherlock
