#include "annotators/experts/cap_detector.h"

#include <algorithm>
#include <cmath>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

struct Slice {
  std::vector<int32_t> pixels;
  std::vector<double> radii;
  std::vector<int> r, g, b;
};

template <typename T>
T MedianOf(std::vector<T> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

Eigen::Vector3d MedianColor(const Slice& s) {
  return {static_cast<double>(MedianOf(s.r)), static_cast<double>(MedianOf(s.g)),
          static_cast<double>(MedianOf(s.b))};
}

}  // namespace

const AnnotatorDescriptor& CapDetectorAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "CapDetector",
      .doc =
          "lids and caps: the top part of a cylinder fit that differs from the body below in "
          "colour or radius",
      // An annotator of the container (after the fitter) that adds its part as a hypothesis.
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView, kCloudView},
      .input_annotations = {"ModelFit"},
      // No Cluster: the cylinder fitter reads Clusters, and this expert runs after it. No Pose
      // either, though each part hypothesis it adds carries its own: declared, it made the planner
      // take CapDetector for the pose of any object asked `:pose` (PlannerTest.InspectKeywords).
      .outputs = {{"Detection", false, {"cap", "lid"}}, {"Classification", false, {"Cap", "Lid"}}},
      .capabilities = {"depth", "color"},
      .parameters = {{"slice_m", ParameterType::kDouble, 0.004, "height of a slice"},
                     {"search_share", ParameterType::kDouble, 0.35,
                      "share of the height, from the top, the part is looked for in"},
                     {"min_color_step", ParameterType::kDouble, 60.0,
                      "RGB distance of a part's colour from the body's"},
                     {"min_radius_step", ParameterType::kDouble, 0.2,
                      "radius step, as a share of the body radius, of a part of the body colour"},
                     {"lid_share", ParameterType::kDouble, 0.8,
                      "a part at least this share of the body radius is a lid, else a cap"},
                     {"min_step_radius_m", ParameterType::kDouble, 0.015,
                      "narrowest body whose radius steps are looked for (thin tubes are noise)"},
                     {"min_points", ParameterType::kInt, int64_t{8}, "points of a slice"}},
      .cost_ms = 0.2,
  };
  return d;
}

CapDetectorAnnotator::CapDetectorAnnotator(const ParameterMap& params)
    : slice_m_(params.GetDouble("slice_m")),
      search_share_(params.GetDouble("search_share")),
      min_color_step_(params.GetDouble("min_color_step")),
      min_radius_step_(params.GetDouble("min_radius_step")),
      lid_share_(params.GetDouble("lid_share")),
      min_step_radius_m_(params.GetDouble("min_step_radius_m")),
      min_points_(static_cast<int>(params.GetInt("min_points"))) {}

Status CapDetectorAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return FailedPrecondition("CapDetector: needs the cloud view");
  const RgbImage& rgb = cas.frame().rgb;
  if (rgb.width() != cloud->width || rgb.height() != cloud->height) {
    return FailedPrecondition("CapDetector: the colour image and the cloud differ in size");
  }
  struct Part {
    std::vector<int32_t> pixels;
    Eigen::Vector3d center_C, axis_C;
    bool lid = false;
    double confidence = 0;
  };
  std::vector<Part> parts;  // added after the loop: adding hypotheses moves them
  for (const Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("CapDetector: told to stop");
    const ModelFit* fit = hyp.Get<ModelFit>();
    if (fit == nullptr || fit->model != "cylinder" || fit->height_m <= 0) continue;
    const Eigen::Vector3d axis = fit->axis_C.normalized();
    double top = -1e9;
    for (int32_t i : hyp.pixels()) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      if (OrganizedCloud::Valid(p))
        top = std::max(top, (p.cast<double>() - fit->center_C).dot(axis));
    }
    const int n_slices = static_cast<int>(fit->height_m * search_share_ / slice_m_);
    if (n_slices < 3) continue;
    std::vector<Slice> slices(n_slices);
    Slice body;
    for (int32_t i : hyp.pixels()) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      if (!OrganizedCloud::Valid(p)) continue;
      const Eigen::Vector3d d = p.cast<double>() - fit->center_C;
      const double t = d.dot(axis);
      Slice* s = nullptr;
      if (t < 0) {
        s = &body;  // the lower half
      } else if (const int k = static_cast<int>((top - t) / slice_m_); k >= 0 && k < n_slices) {
        s = &slices[k];
      }
      if (s == nullptr) continue;
      const Rgb8& c = rgb.data()[i];
      s->pixels.push_back(i);
      s->radii.push_back((d - axis * t).norm());
      s->r.push_back(c.r), s->g.push_back(c.g), s->b.push_back(c.b);
    }
    if (static_cast<int>(body.pixels.size()) < min_points_) continue;
    const Eigen::Vector3d body_color = MedianColor(body);
    const double body_radius = fit->radius_m;
    // The part by colour: the top slices unlike the body.
    int k = 0;
    while (k < n_slices && static_cast<int>(slices[k].pixels.size()) >= min_points_ &&
           (MedianColor(slices[k]) - body_color).norm() > min_color_step_) {
      ++k;
    }
    // A radius step needs a body wide enough for the sensor to measure a fifth of its radius.
    if (k == 0 && body_radius >= min_step_radius_m_) {
      // By radius: the top slices whose radius differs from the slice below the run.
      auto radius = [&](int j) { return MedianOf(slices[j].radii); };
      int j = 0;
      while (j + 1 < n_slices && static_cast<int>(slices[j].pixels.size()) >= min_points_ &&
             static_cast<int>(slices[j + 1].pixels.size()) >= min_points_ &&
             std::abs(radius(j) - radius(j + 1)) < min_radius_step_ * body_radius) {
        ++j;
      }
      if (j + 1 < n_slices && j >= 1 &&
          static_cast<int>(slices[j + 1].pixels.size()) >= min_points_ &&
          std::abs(radius(j) - radius(j + 1)) >= min_radius_step_ * body_radius) {
        k = j + 1;
      }
    }
    if (k == 0 || k == n_slices) continue;  // no part, or no body colour below it
    Part part;
    std::vector<double> radii;
    for (int j = 0; j < k; ++j) {
      part.pixels.insert(part.pixels.end(), slices[j].pixels.begin(), slices[j].pixels.end());
      radii.insert(radii.end(), slices[j].radii.begin(), slices[j].radii.end());
    }
    std::sort(part.pixels.begin(), part.pixels.end());
    const double height = k * slice_m_;
    // Seen from one side, the points lie on the near half: the axis point is the part's centre.
    const Eigen::Vector3d on_axis = fit->center_C + axis * (top - height / 2);
    part.center_C = on_axis;
    part.axis_C = axis;
    part.lid = MedianOf(radii) >= lid_share_ * body_radius;
    part.confidence = std::min(1.0, static_cast<double>(part.pixels.size()) / 60.0);
    parts.push_back(std::move(part));
  }
  for (Part& part : parts) {
    Hypothesis& hyp = cas.AddHypothesis(std::move(part.pixels));
    Pose pose;
    pose.source = "CapDetector";
    pose.X_CO.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), part.axis_C)
                             .toRotationMatrix();
    pose.X_CO.translation() = part.center_C;
    if (cas.frame().X_WC) {
      pose.has_world = true;
      pose.X_WO = *cas.frame().X_WC * pose.X_CO;
    }
    hyp.Add(std::move(pose));
    Detection detection;
    detection.source = "CapDetector";
    detection.name = part.lid ? "lid" : "cap";
    hyp.Add(std::move(detection));
    Classification cls;
    cls.source = "CapDetector";
    cls.class_name = part.lid ? "Lid" : "Cap";
    cls.confidence = part.confidence;
    hyp.Add(std::move(cls));
  }
  return Status::Ok();
}

}  // namespace sherlock
