#include "annotators/experts/cup_handle.h"

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

const AnnotatorDescriptor& CupHandleAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "CupHandle",
      .doc = "the handle of a cup: the points protruding off its cylinder fit",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView},
      .input_annotations = {"ModelFit"},
      .outputs = {{"GraspPoints", false, {"handle"}}, {"Detection", false, {"cup handle"}}},
      .capabilities = {"depth"},
      .parameters = {{"min_out_m", ParameterType::kDouble, 0.007,
                      "nearest a handle point lies outside the fitted radius"},
                     {"max_out_m", ParameterType::kDouble, 0.05,
                      "farthest a handle point lies outside the fitted radius"},
                     {"min_height_share", ParameterType::kDouble, 0.1,
                      "lowest handle point, as a share of the cylinder's height from its foot"},
                     {"min_points", ParameterType::kInt, int64_t{25}, "fewest handle points"}},
      .cost_ms = 0.1,
  };
  return d;
}

CupHandleAnnotator::CupHandleAnnotator(const ParameterMap& params)
    : min_out_m_(params.GetDouble("min_out_m")),
      max_out_m_(params.GetDouble("max_out_m")),
      min_height_share_(params.GetDouble("min_height_share")),
      min_points_(static_cast<int>(params.GetInt("min_points"))) {}

Status CupHandleAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return FailedPrecondition("CupHandle: needs the cloud view");
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("CupHandle: told to stop");
    const ModelFit* fit = hyp.Get<ModelFit>();
    if (fit == nullptr || fit->model != "cylinder") continue;
    const Eigen::Vector3d axis = fit->axis_C.normalized();
    // The fit's centre is the middle of the cylinder; its foot half the height below.
    const double foot = -fit->height_m / 2, top = fit->height_m / 2;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int n = 0;
    for (int32_t i : hyp.pixels()) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      if (!OrganizedCloud::Valid(p)) continue;
      const Eigen::Vector3d d = p.cast<double>() - fit->center_C;
      const double t = d.dot(axis);
      const double out = (d - axis * t).norm() - fit->radius_m;
      if (t < foot + min_height_share_ * fit->height_m || t > top) continue;
      if (out < min_out_m_ || out > max_out_m_) continue;
      sum += p.cast<double>();
      ++n;
    }
    if (n < min_points_) continue;
    const Eigen::Vector3d handle = sum / n;
    Eigen::Vector3d radial = handle - fit->center_C;
    radial -= axis * radial.dot(axis);
    GraspPoints grasp;
    grasp.source = "CupHandle";
    grasp.on = "handle";
    grasp.confidence = std::min(1.0, n / (2.0 * min_points_));
    grasp.points_C.push_back(handle);
    grasp.approach_C.push_back(-radial.normalized());
    hyp.Add(std::move(grasp));
    Detection detection;
    detection.source = "CupHandle";
    detection.name = "cup handle";
    hyp.Add(std::move(detection));
  }
  return Status::Ok();
}

}  // namespace sherlock
