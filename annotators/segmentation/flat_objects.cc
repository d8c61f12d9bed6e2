#include "annotators/segmentation/flat_objects.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "annotators/common/convex_polygon.h"
#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

Eigen::Vector2f Chroma(const Rgb8& p) {
  const float sum = std::max(1.f, static_cast<float>(p.r + p.g + p.b));
  return {p.r / sum, p.g / sum};
}

// Per-channel medians of every `step`th of `pixels`.
Rgb8 MedianColour(const std::vector<int32_t>& pixels, const RgbImage& rgb, size_t step) {
  std::vector<uint8_t> r, g, b;
  for (size_t k = 0; k < pixels.size(); k += step) {
    const Rgb8& p = rgb[pixels[k]];
    r.push_back(p.r);
    g.push_back(p.g);
    b.push_back(p.b);
  }
  auto median = [](std::vector<uint8_t>& v) -> uint8_t {
    if (v.empty()) return 0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  return {median(r), median(g), median(b)};
}

// The pixels that lie on `plane`: its inliers, and the points inside its hull up to
// `max_height_m` above it. A flat thing is about as high as SupportPlanes' inlier distance (the
// knife's 1.2 cm against 1.2 cm): sensor noise puts some of its pixels among the inliers and
// others not, and the inliers alone leave it in pieces or miss it.
std::vector<int32_t> PixelsOnSupport(const SupportPlane& plane, const OrganizedCloud& cloud,
                                     int width, float max_height_m) {
  std::vector<cv::Point2f> hull;
  for (const Eigen::Vector2f& v : plane.hull_uv_m) hull.emplace_back(v.x(), v.y());
  const ConvexPolygon inside(hull);
  std::vector<int32_t> out;
  out.reserve(plane.inlier_pixels.size() * 11 / 10);
  size_t next_inlier = 0;
  for (int y = plane.roi.y; y < plane.roi.y + plane.roi.height; ++y) {
    for (int x = plane.roi.x; x < plane.roi.x + plane.roi.width; ++x) {
      const int32_t i = y * width + x;
      while (next_inlier < plane.inlier_pixels.size() && plane.inlier_pixels[next_inlier] < i) {
        ++next_inlier;
      }
      if (next_inlier < plane.inlier_pixels.size() && plane.inlier_pixels[next_inlier] == i) {
        out.push_back(i);
        continue;
      }
      const Eigen::Vector3f& p_C = cloud.points_C[i];
      if (!OrganizedCloud::Valid(p_C)) continue;
      const float height_m = plane.HeightOf(p_C);
      if (height_m <= 0.f || height_m > max_height_m) continue;
      const Eigen::Vector2f uv = plane.PlaneCoordinates(p_C);
      if (inside.InsideOrOn({uv.x(), uv.y()})) out.push_back(i);
    }
  }
  return out;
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
                      "components this close to an existing hypothesis are its base or shadow"},
                     {"max_height_m", ParameterType::kDouble, 0.025,
                      "points this high above a support (or less) lie on it, metres"}},
      .cost_ms = 2.0,
  };
  return d;
}

FlatObjectsAnnotator::FlatObjectsAnnotator(const ParameterMap& params)
    : chroma_distance_(params.GetDouble("chroma_distance")),
      dark_ratio_(params.GetDouble("dark_ratio")),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))),
      max_pixels_(static_cast<int>(params.GetInt("max_pixels"))),
      clearance_px_(static_cast<int>(params.GetInt("clearance_px"))),
      max_height_m_(params.GetDouble("max_height_m")) {}

Status FlatObjectsAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (rgb == nullptr || cloud == nullptr || planes == nullptr) {
    return FailedPrecondition("FlatObjects: needs the rgb, cloud and planes views");
  }
  const int w = rgb->width(), h = rgb->height();
  // Pixels of a hypothesis, and near one (its base or shadow), are not flat things of their own;
  // but a hypothesis may have swallowed a flat thing lying beside it (3D clustering joins the top
  // of a knife, a few hundred pixels, to the plate it lies next to): its pixels of a clearly
  // other colour than the hypothesis's own stay candidates.
  cv::Mat taken = cv::Mat::zeros(h, w, CV_8U);
  std::vector<int32_t> owner(static_cast<size_t>(w) * h, -1);
  std::vector<Eigen::Vector2f> owner_chroma;
  for (const Hypothesis& hyp : cas.hypotheses()) {
    for (int32_t i : hyp.pixels()) {
      taken.data[i] = 1;
      owner[i] = static_cast<int32_t>(owner_chroma.size());
    }
    owner_chroma.push_back(Chroma(MedianColour(hyp.pixels(), *rgb, 3)));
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
    const Rgb8 support_colour = MedianColour(plane.inlier_pixels, *rgb, 7);
    const Eigen::Vector2f support_chroma = Chroma(support_colour);
    const float support_brightness =
        static_cast<float>(support_colour.r + support_colour.g + support_colour.b);
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8U);
    for (int32_t i : PixelsOnSupport(plane, *cloud, w, static_cast<float>(max_height_m_))) {
      const Rgb8& p = (*rgb)[i];
      if (taken.data[i] &&
          (owner[i] < 0 || (Chroma(p) - owner_chroma[owner[i]]).norm() <= chroma_distance)) {
        continue;
      }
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
