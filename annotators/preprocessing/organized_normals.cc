#include "annotators/preprocessing/organized_normals.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/cas/views.h"

namespace sherlock {
namespace {

// One pass of a box average along rows (stride 1) or columns (stride w) over neighbours within
// `radius` that are valid and depth-continuous with the centre; the result is renormalised.
// The depth of each valid normal's point (NaN where the normal is not) makes one comparison test
// both, and the window is clipped to the image once per pixel, so the inner loop has no branch
// but the continuity test (this pass was the pipeline's hottest loop).
void BoxPass(const OrganizedCloud& cloud, int radius, float ratio, bool along_rows,
             const std::vector<Eigen::Vector3f>& in, std::vector<Eigen::Vector3f>& out) {
  const int w = cloud.width, h = cloud.height;
  const int stride = along_rows ? 1 : w, len = along_rows ? w : h;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> z_of(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    z_of[i] = in[i].z() == in[i].z() ? cloud.points_C[i].z() : nan;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int i = y * w + x;
      const float z = z_of[i];
      if (z != z) {
        out[i] = Eigen::Vector3f(nan, nan, nan);
        continue;
      }
      const int pos = along_rows ? x : y;
      const int first = std::max(-radius, -pos), last = std::min(radius, len - 1 - pos);
      const float jump = ratio * z;
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (int d = first; d <= last; ++d) {
        const int j = i + d * stride;
        if (std::abs(z_of[j] - z) < jump) sum += in[j];  // the centre itself passes
      }
      out[i] = sum * (1.f / sum.norm());
    }
  }
}

}  // namespace

void OrganizedNormalsAnnotator::Smooth(const OrganizedCloud& cloud, int radius, float ratio,
                                       NormalMap& normals) {
  std::vector<Eigen::Vector3f> tmp(normals.normals_C.size());
  BoxPass(cloud, radius, ratio, /*along_rows=*/true, normals.normals_C, tmp);
  BoxPass(cloud, radius, ratio, /*along_rows=*/false, tmp, normals.normals_C);
}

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
                      "neighbours whose depth differs by more than this share are not used"},
                     {"smoothing_radius", ParameterType::kInt, int64_t{2},
                      "radius of the separable box average of the normals (0: none), skipping "
                      "neighbours across a depth jump"}},
      .cost_ms = 3.0,
  };
  return d;
}

OrganizedNormalsAnnotator::OrganizedNormalsAnnotator(const ParameterMap& params)
    : window_(static_cast<int>(params.GetInt("window"))),
      max_depth_jump_ratio_(params.GetDouble("max_depth_jump_ratio")),
      smoothing_radius_(static_cast<int>(params.GetInt("smoothing_radius"))) {}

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
  if (smoothing_radius_ > 0) Smooth(*cloud, smoothing_radius_, ratio, *normals);
  cas.SetView<NormalMap>(kNormalsView, std::move(normals));
  return Status::Ok();
}

}  // namespace sherlock
