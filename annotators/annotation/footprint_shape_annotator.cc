#include "annotators/annotation/footprint_shape_annotator.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "annotators/common/support_of.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// Hull and rectangle from at most about this many points: their shape does not need more.
constexpr size_t kMaxPoints = 2000;
// A disc fills pi/4 of its square, a box all of it.
constexpr double kDiscFill = M_PI / 4.0;

}  // namespace

const AnnotatorDescriptor& FootprintShapeAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "FootprintShape",
      .doc = "primitive shape (box, round, flat) from how the footprint fills its rectangle",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kPlanesView},
      .input_annotations = {"Geometry"},
      .outputs = {{"Shape", false, {"box", "round", "flat"}}},
      .capabilities = {"depth"},
      .parameters = {{"flat_ratio", ParameterType::kDouble, 0.2,
                      "objects lower than this share of their larger footprint side are flat"},
                     {"round_below", ParameterType::kDouble, 0.89,
                      "hull / rectangle area below which the footprint is round"}},
      .cost_ms = 1.2,  // above Shape's: the planner picks the RANSAC expert first
  };
  return d;
}

FootprintShapeAnnotator::FootprintShapeAnnotator(const ParameterMap& params)
    : flat_ratio_(params.GetDouble("flat_ratio")), round_below_(params.GetDouble("round_below")) {}

double FootprintShapeAnnotator::FootprintFill(const std::vector<Eigen::Vector2f>& uv) {
  if (uv.size() < 3) return 0.0;
  std::vector<cv::Point2f> points;
  points.reserve(uv.size());
  for (const Eigen::Vector2f& q : uv) points.emplace_back(q.x(), q.y());
  std::vector<cv::Point2f> hull;
  cv::convexHull(points, hull);
  const double rect_area = static_cast<double>(cv::minAreaRect(points).size.area());
  if (rect_area <= 1e-12) return 0.0;
  return std::clamp(cv::contourArea(hull) / rect_area, 0.0, 1.0);
}

Status FootprintShapeAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || planes == nullptr) {
    return FailedPrecondition("FootprintShape: needs the cloud and planes views");
  }
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("FootprintShape: told to stop");
    const Geometry* geometry = hyp.Get<Geometry>();
    const SupportPlane* plane = SupportOf(hyp, *planes);
    if (geometry == nullptr || plane == nullptr) continue;
    Shape shape;
    shape.source = "FootprintShape";
    const double footprint = std::max(geometry->extent_m.x(), geometry->extent_m.y());
    if (geometry->extent_m.z() < flat_ratio_ * footprint) {
      shape.shape = "flat";
      shape.scores = {{"flat", 1.0}, {"box", 0.0}, {"round", 0.0}};
      hyp.Add(std::move(shape));
      continue;
    }
    std::vector<Eigen::Vector2f> uv;
    const size_t stride = std::max<size_t>(1, hyp.pixels().size() / kMaxPoints);
    for (size_t k = 0; k < hyp.pixels().size(); k += stride) {
      const Eigen::Vector3f& p = cloud->points_C[hyp.pixels()[k]];
      if (!OrganizedCloud::Valid(p)) continue;
      const Eigen::Vector2f q = plane->PlaneCoordinates(p);
      uv.push_back(q);
    }
    if (uv.size() < 10) continue;
    const double fill = FootprintFill(uv);
    if (fill <= 0.0) continue;
    // Scores: 1 at the ideal fill of each shape, falling linearly to 0 at the other's.
    const double box = std::clamp((fill - kDiscFill) / (1.0 - kDiscFill), 0.0, 1.0);
    shape.shape = fill < round_below_ ? "round" : "box";
    shape.scores = {{"flat", 0.0}, {"box", box}, {"round", 1.0 - box}};
    shape.confidence =
        std::clamp(0.5 + std::abs(fill - round_below_) / (1.0 - kDiscFill), 0.0, 1.0);
    hyp.Add(std::move(shape));
  }
  return Status::Ok();
}

}  // namespace sherlock
