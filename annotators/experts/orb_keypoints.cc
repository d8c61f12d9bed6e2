#include "annotators/experts/orb_keypoints.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// ORB's descriptor patch is 31 pixels wide: corners closer than this to the crop's border get
// no descriptor, so the crop reaches this far beyond the region where the image allows.
constexpr int kPatchMargin_px = 32;

}  // namespace

const AnnotatorDescriptor& OrbKeypointsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "OrbKeypoints",
      .doc = "ORB keypoints and binary descriptors (OpenCV) in each hypothesis's image region",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView},
      .input_annotations = {"Cluster"},
      .outputs = {{"Keypoints", false, {}}},
      .capabilities = {"color"},
      .parameters = {{"max_keypoints", ParameterType::kInt, int64_t{200},
                      "most keypoints kept per hypothesis (strongest first)"},
                     {"fast_threshold", ParameterType::kInt, int64_t{12},
                      "FAST corner threshold in grey levels"},
                     {"min_pixels", ParameterType::kInt, int64_t{100},
                      "smallest hypothesis described, in pixels"}},
      .cost_ms = 2.0,  // experts_bench: ~0.4 ms CPU per hypothesis
  };
  return d;
}

OrbKeypointsAnnotator::OrbKeypointsAnnotator(const ParameterMap& params)
    : max_keypoints_(static_cast<int>(params.GetInt("max_keypoints"))),
      fast_threshold_(static_cast<int>(params.GetInt("fast_threshold"))),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))) {}

Status OrbKeypointsAnnotator::Process(Cas& cas, const RunContext& context) {
  const RgbImage& rgb = cas.frame().rgb;
  if (rgb.empty()) return FailedPrecondition("OrbKeypoints: needs the rgb view");
  const int width = rgb.width(), height = rgb.height();
  cv::Ptr<cv::ORB> orb = cv::ORB::create(max_keypoints_, 1.2f, 4, 31, 0, 2, cv::ORB::HARRIS_SCORE,
                                         31, fast_threshold_);
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("OrbKeypoints: told to stop");
    if (static_cast<int>(hyp.pixels().size()) < min_pixels_) continue;
    const Roi& roi = hyp.roi();
    const int x0 = std::max(0, roi.x - kPatchMargin_px), y0 = std::max(0, roi.y - kPatchMargin_px);
    const int x1 = std::min(width, roi.x + roi.width + kPatchMargin_px);
    const int y1 = std::min(height, roi.y + roi.height + kPatchMargin_px);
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
    orb->detectAndCompute(grey, mask, keypoints, descriptors);
    Keypoints out;
    out.source = "OrbKeypoints";
    out.descriptor_bytes = descriptors.empty() ? 32 : descriptors.cols;
    for (size_t k = 0; k < keypoints.size(); ++k) {
      const cv::KeyPoint& kp = keypoints[k];
      out.points_px.emplace_back(kp.pt.x + static_cast<float>(x0),
                                 kp.pt.y + static_cast<float>(y0));
      out.sizes_px.push_back(kp.size);
      out.angles_deg.push_back(kp.angle);
      const uint8_t* row = descriptors.ptr<uint8_t>(static_cast<int>(k));
      out.descriptors.insert(out.descriptors.end(), row, row + descriptors.cols);
    }
    hyp.Add(std::move(out));
  }
  return Status::Ok();
}

}  // namespace sherlock
