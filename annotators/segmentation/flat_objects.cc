#include "annotators/segmentation/flat_objects.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

Eigen::Vector2f Chroma(const Rgb8& p) {
  const float sum = std::max(1.f, static_cast<float>(p.r + p.g + p.b));
  return {p.r / sum, p.g / sum};
}

}  // namespace

const AnnotatorDescriptor& FlatObjectsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "FlatObjects",
      .doc =
          "image-space segmentation of flat things on a support (knife, cutlery, paper) by "
          "their colour against the support's",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kRgbView, kCloudView, kPlanesView},
      .outputs = {{"Cluster", false, {}}},
      .capabilities = {"color", "depth"},
      .parameters = {{"chroma_distance", ParameterType::kDouble, 0.05,
                      "normalised (r, g) distance from the support's median colour"},
                     {"dark_ratio", ParameterType::kDouble, 0.35,
                      "pixels darker than this share of the support's brightness are foreground"},
                     {"min_pixels", ParameterType::kInt, int64_t{120}, "smallest flat object"},
                     {"max_pixels", ParameterType::kInt, int64_t{20000}, "largest flat object"},
                     {"clearance_px", ParameterType::kInt, int64_t{6},
                      "components this close to an existing hypothesis are its base or shadow"}},
      .cost_ms = 2.0,
  };
  return d;
}

FlatObjectsAnnotator::FlatObjectsAnnotator(const ParameterMap& params)
    : chroma_distance_(params.GetDouble("chroma_distance")),
      dark_ratio_(params.GetDouble("dark_ratio")),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))),
      max_pixels_(static_cast<int>(params.GetInt("max_pixels"))),
      clearance_px_(static_cast<int>(params.GetInt("clearance_px"))) {}

Status FlatObjectsAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (rgb == nullptr || cloud == nullptr || planes == nullptr) {
    return FailedPrecondition("FlatObjects: needs the rgb, cloud and planes views");
  }
  const int w = rgb->width(), h = rgb->height();
  cv::Mat taken = cv::Mat::zeros(h, w, CV_8U);
  for (const Hypothesis& hyp : cas.hypotheses()) {
    for (int32_t i : hyp.pixels()) taken.data[i] = 1;
  }
  if (clearance_px_ > 0) {
    cv::dilate(taken, taken,
               cv::getStructuringElement(cv::MORPH_RECT,
                                         cv::Size(2 * clearance_px_ + 1, 2 * clearance_px_ + 1)));
  }
  const float chroma_distance = static_cast<float>(chroma_distance_);
  for (size_t s = 0; s < planes->planes.size(); ++s) {
    if (context.ShouldStop()) return Cancelled("FlatObjects: told to stop");
    const SupportPlane& plane = planes->planes[s];
    if (plane.inlier_pixels.empty()) continue;
    // The support's colour: per-channel medians of a sample of its inliers.
    std::vector<uint8_t> r, g, b;
    for (size_t k = 0; k < plane.inlier_pixels.size(); k += 7) {
      const Rgb8& p = (*rgb)[plane.inlier_pixels[k]];
      r.push_back(p.r);
      g.push_back(p.g);
      b.push_back(p.b);
    }
    auto median = [](std::vector<uint8_t>& v) {
      std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
      return v[v.size() / 2];
    };
    const Rgb8 support_colour{median(r), median(g), median(b)};
    const Eigen::Vector2f support_chroma = Chroma(support_colour);
    const float support_brightness =
        static_cast<float>(support_colour.r + support_colour.g + support_colour.b);
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8U);
    for (int32_t i : plane.inlier_pixels) {
      if (taken.data[i]) continue;
      const Rgb8& p = (*rgb)[i];
      const float brightness = static_cast<float>(p.r + p.g + p.b);
      if ((Chroma(p) - support_chroma).norm() > chroma_distance ||
          brightness < dark_ratio_ * support_brightness) {
        mask.data[i] = 255;
      }
    }
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    std::vector<std::vector<int32_t>> components(count);
    for (int i = 0; i < w * h; ++i) {
      const int l = labels.at<int32_t>(i);
      if (l > 0) components[l].push_back(i);
    }
    for (int l = 1; l < count; ++l) {
      const int area = stats.at<int32_t>(l, cv::CC_STAT_AREA);
      if (area < min_pixels_ || area > max_pixels_) continue;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      int valid = 0;
      for (int32_t i : components[l]) {
        if (!OrganizedCloud::Valid(cloud->points_C[i])) continue;
        sum += cloud->points_C[i].cast<double>();
        ++valid;
      }
      if (valid == 0) continue;
      Hypothesis& hyp = cas.AddHypothesis(std::move(components[l]));
      Cluster cluster;
      cluster.source = "FlatObjects";
      cluster.centroid_C = sum / valid;
      cluster.support_index = static_cast<int>(s);
      hyp.Add(std::move(cluster));
    }
  }
  return Status::Ok();
}

}  // namespace sherlock
