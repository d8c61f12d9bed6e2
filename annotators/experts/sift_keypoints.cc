#include "annotators/experts/sift_keypoints.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// A SIFT descriptor covers 4 x 4 cells of 3 keypoint sigmas each around the keypoint: keypoints
// of the region's largest scales need this much image beyond the region's rectangle.
constexpr int kSupportMargin_px = 40;
constexpr int kSiftBytes = 128;

}  // namespace

const AnnotatorDescriptor& SiftKeypointsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "SiftKeypoints",
      .doc =
          "SIFT keypoints and descriptors (OpenCV) in each hypothesis's image region: "
          "invariant to rotation and scale",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView},
      .input_annotations = {"Cluster"},
      .outputs = {{"Keypoints", false, {}}},
      .capabilities = {"color"},
      .parameters = {{"max_keypoints", ParameterType::kInt, int64_t{200},
                      "most keypoints kept per hypothesis (strongest first)"},
                     {"contrast_threshold", ParameterType::kDouble, 0.03,
                      "SIFT's contrast threshold: weaker extrema are dropped"},
                     {"min_pixels", ParameterType::kInt, int64_t{100},
                      "smallest hypothesis described, in pixels"}},
      .cost_ms = 120.0,  // experts_bench: ~25 ms CPU per hypothesis (40x ORB), 5 on breakfast
  };
  return d;
}

SiftKeypointsAnnotator::SiftKeypointsAnnotator(const ParameterMap& params)
    : max_keypoints_(static_cast<int>(params.GetInt("max_keypoints"))),
      contrast_threshold_(params.GetDouble("contrast_threshold")),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))) {}

Status SiftKeypointsAnnotator::Process(Cas& cas, const RunContext& context) {
  const RgbImage& rgb = cas.frame().rgb;
  if (rgb.empty()) return FailedPrecondition("SiftKeypoints: needs the rgb view");
  const int width = rgb.width(), height = rgb.height();
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(max_keypoints_, 3, contrast_threshold_);
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("SiftKeypoints: told to stop");
    if (static_cast<int>(hyp.pixels().size()) < min_pixels_) continue;
    const Roi& roi = hyp.roi();
    const int x0 = std::max(0, roi.x - kSupportMargin_px);
    const int y0 = std::max(0, roi.y - kSupportMargin_px);
    const int x1 = std::min(width, roi.x + roi.width + kSupportMargin_px);
    const int y1 = std::min(height, roi.y + roi.height + kSupportMargin_px);
    if (x1 <= x0 || y1 <= y0) continue;
    cv::Mat grey(y1 - y0, x1 - x0, CV_8UC1);
    for (int y = y0; y < y1; ++y) {
      uint8_t* row = grey.ptr<uint8_t>(y - y0);
      for (int x = x0; x < x1; ++x) {
        const Rgb8& p = rgb.at(x, y);
        row[x - x0] = static_cast<uint8_t>((77 * p.r + 150 * p.g + 29 * p.b) >> 8);
      }
    }
    cv::Mat mask = cv::Mat::zeros(grey.size(), CV_8UC1);
    for (int32_t i : hyp.pixels()) mask.at<uint8_t>(i / width - y0, i % width - x0) = 255;
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    sift->detectAndCompute(grey, mask, keypoints, descriptors);
    Keypoints out;
    out.source = "SiftKeypoints";
    out.descriptor_bytes = kSiftBytes;
    for (size_t k = 0; k < keypoints.size() && static_cast<int>(k) < descriptors.rows; ++k) {
      const cv::KeyPoint& kp = keypoints[k];
      out.points_px.emplace_back(kp.pt.x + static_cast<float>(x0),
                                 kp.pt.y + static_cast<float>(y0));
      out.sizes_px.push_back(kp.size);
      out.angles_deg.push_back(kp.angle);
      const float* row = descriptors.ptr<float>(static_cast<int>(k));
      for (int j = 0; j < kSiftBytes; ++j) {
        out.descriptors.push_back(
            static_cast<uint8_t>(std::clamp(std::lround(row[j]), long{0}, long{255})));
      }
    }
    hyp.Add(std::move(out));
  }
  return Status::Ok();
}

}  // namespace sherlock
