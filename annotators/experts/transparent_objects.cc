#include "annotators/experts/transparent_objects.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

const AnnotatorDescriptor& TransparentObjectsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "TransparentObjects",
      .doc =
          "transparent objects: regions of invalid depth on a support, surrounded by it and "
          "confirmed in the colour image (after Lysenkov et al.)",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kRgbView, kCloudView, kPlanesView},
      .outputs = {{"Cluster", false, {}},
                  {"Detection", false, {"transparent"}},
                  {"Classification", false, {"Glass"}}},
      .capabilities = {"color", "depth"},
      .parameters = {{"min_pixels", ParameterType::kInt, int64_t{150}, "smallest region"},
                     {"max_pixels", ParameterType::kInt, int64_t{20000}, "largest region"},
                     {"clearance_px", ParameterType::kInt, int64_t{4},
                      "regions this close to an existing hypothesis are its depth shadow"},
                     {"min_support_share", ParameterType::kDouble, 0.4,
                      "share of the valid pixels around the region that lie on the support"},
                     {"min_contrast", ParameterType::kDouble, 2.0,
                      "grey levels by which the region must differ from its surroundings"},
                     {"min_aspect", ParameterType::kDouble, 0.25,
                      "narrowest bounding box side as a share of the longest"}},
      .cost_ms = 3.0,
  };
  return d;
}

TransparentObjectsAnnotator::TransparentObjectsAnnotator(const ParameterMap& params)
    : min_pixels_(static_cast<int>(params.GetInt("min_pixels"))),
      max_pixels_(static_cast<int>(params.GetInt("max_pixels"))),
      clearance_px_(static_cast<int>(params.GetInt("clearance_px"))),
      min_support_share_(params.GetDouble("min_support_share")),
      min_contrast_(params.GetDouble("min_contrast")),
      min_aspect_(params.GetDouble("min_aspect")) {}

Status TransparentObjectsAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (rgb == nullptr || cloud == nullptr || planes == nullptr) {
    return FailedPrecondition("TransparentObjects: needs the rgb, cloud and planes views");
  }
  const int w = cloud->width, h = cloud->height;
  cv::Mat taken = cv::Mat::zeros(h, w, CV_8U);
  for (const Hypothesis& hyp : cas.hypotheses()) {
    for (int32_t i : hyp.pixels()) taken.data[i] = 1;
  }
  const int k = 2 * clearance_px_ + 1;
  cv::dilate(taken, taken, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(k, k)));
  cv::Mat grey(h, w, CV_8U);
  for (int i = 0; i < w * h; ++i) {
    const Rgb8& p = (*rgb)[i];
    grey.data[i] = static_cast<uint8_t>((p.r * 77 + p.g * 150 + p.b * 29) >> 8);
  }
  cv::Mat edges;
  cv::Laplacian(grey, edges, CV_16S, 3);
  for (size_t s = 0; s < planes->planes.size(); ++s) {
    if (context.ShouldStop()) return Cancelled("TransparentObjects: told to stop");
    const SupportPlane& plane = planes->planes[s];
    cv::Mat on_support = cv::Mat::zeros(h, w, CV_8U);
    for (int32_t i : plane.inlier_pixels) on_support.data[i] = 1;
    const Roi& r = plane.roi;
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8U);
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        const int i = y * w + x;
        if (!OrganizedCloud::Valid(cloud->points_C[i]) && !taken.data[i]) mask.data[i] = 255;
      }
    }
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    for (int l = 1; l < count; ++l) {
      const int area = stats.at<int32_t>(l, cv::CC_STAT_AREA);
      if (area < min_pixels_ || area > max_pixels_) continue;
      // Glasses and bottles are compact; long slivers are depth shadows along edges.
      const double bw = stats.at<int32_t>(l, cv::CC_STAT_WIDTH);
      const double bh = stats.at<int32_t>(l, cv::CC_STAT_HEIGHT);
      if (std::min(bw, bh) < min_aspect_ * std::max(bw, bh)) continue;
      const cv::Mat component = labels == l;
      cv::Mat ring;
      cv::dilate(component, ring, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(7, 7)));
      ring &= ~component;
      int around = 0, on = 0;
      double ring_grey = 0, inside_grey = 0, edge = 0;
      std::vector<int32_t> pixels;
      const int x0 = std::max(0, stats.at<int32_t>(l, cv::CC_STAT_LEFT) - 4);
      const int y0 = std::max(0, stats.at<int32_t>(l, cv::CC_STAT_TOP) - 4);
      const int x1 = std::min(w, x0 + stats.at<int32_t>(l, cv::CC_STAT_WIDTH) + 8);
      const int y1 = std::min(h, y0 + stats.at<int32_t>(l, cv::CC_STAT_HEIGHT) + 8);
      int lowest_y = -1;
      double lowest_x = 0;
      int lowest_n = 0;
      for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
          const int i = y * w + x;
          if (component.data[i]) {
            pixels.push_back(i);
            inside_grey += grey.data[i];
            if (y > lowest_y) lowest_y = y, lowest_x = 0, lowest_n = 0;
            if (y == lowest_y) lowest_x += x, ++lowest_n;
          } else if (ring.data[i]) {
            edge += std::abs(edges.at<int16_t>(y, x));
            if (!OrganizedCloud::Valid(cloud->points_C[i])) continue;
            ++around;
            on += on_support.data[i];
            ring_grey += grey.data[i];
          }
        }
      }
      if (around == 0 || on < min_support_share_ * around) continue;
      const double contrast = std::abs(inside_grey / area - ring_grey / around);
      const double edge_strength = edge / std::max(1, cv::countNonZero(ring)) / 8.0;
      if (std::max(contrast, edge_strength) < min_contrast_) continue;
      // The foot: where the ray through the middle of the lowest row meets the support.
      const Intrinsics& kk = cas.frame().intrinsics;
      const Eigen::Vector3f ray(static_cast<float>((lowest_x / lowest_n - kk.cx) / kk.fx),
                                static_cast<float>((lowest_y - kk.cy) / kk.fy), 1.f);
      const float denominator = plane.normal_C.dot(ray);
      if (std::abs(denominator) < 1e-6f) continue;
      const float t = -plane.offset_m / denominator;
      if (t <= 0) continue;
      Hypothesis& hyp = cas.AddHypothesis(std::move(pixels));
      Cluster cluster;
      cluster.source = "TransparentObjects";
      cluster.centroid_C = (ray * t).cast<double>();
      cluster.support_index = static_cast<int>(s);
      hyp.Add(std::move(cluster));
      Detection detection;
      detection.source = "TransparentObjects";
      detection.name = "transparent";
      hyp.Add(std::move(detection));
      Classification cls;
      cls.source = "TransparentObjects";
      cls.class_name = "Glass";
      cls.confidence = static_cast<double>(on) / around;
      hyp.Add(std::move(cls));
    }
  }
  return Status::Ok();
}

}  // namespace sherlock
