#include "annotators/experts/keypoint_annotation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// What the detector looks at for one hypothesis: the grey image of its rectangle widened by the
// margin, and the mask of the hypothesis's own pixels.
struct Crop {
  cv::Mat grey;  // CV_8UC1
  cv::Mat mask;  // CV_8UC1, 255 on the hypothesis
  int x0 = 0, y0 = 0;
};

std::optional<Crop> CropOf(const RgbImage& rgb, const Hypothesis& hyp, int margin_px) {
  const int width = rgb.width(), height = rgb.height();
  const Roi& roi = hyp.roi();
  const int x0 = std::max(0, roi.x - margin_px), y0 = std::max(0, roi.y - margin_px);
  const int x1 = std::min(width, roi.x + roi.width + margin_px);
  const int y1 = std::min(height, roi.y + roi.height + margin_px);
  if (x1 <= x0 || y1 <= y0) return std::nullopt;
  Crop crop{cv::Mat(y1 - y0, x1 - x0, CV_8UC1), cv::Mat::zeros(y1 - y0, x1 - x0, CV_8UC1), x0, y0};
  for (int y = y0; y < y1; ++y) {
    uint8_t* row = crop.grey.ptr<uint8_t>(y - y0);
    for (int x = x0; x < x1; ++x) {
      const Rgb8& p = rgb.at(x, y);
      row[x - x0] = static_cast<uint8_t>((77 * p.r + 150 * p.g + 29 * p.b) >> 8);  // BT.601 luma
    }
  }
  for (int32_t i : hyp.pixels()) crop.mask.at<uint8_t>(i / width - y0, i % width - x0) = 255;
  return crop;
}

void AddDescriptor(const cv::Mat& descriptors, int row, std::vector<uint8_t>& out) {
  if (descriptors.type() == CV_8U) {
    const uint8_t* d = descriptors.ptr<uint8_t>(row);
    out.insert(out.end(), d, d + descriptors.cols);
    return;
  }
  const float* d = descriptors.ptr<float>(row);
  for (int j = 0; j < descriptors.cols; ++j) {
    out.push_back(static_cast<uint8_t>(std::clamp(std::lround(d[j]), long{0}, long{255})));
  }
}

}  // namespace

Status AnnotateKeypoints(Cas& cas, const RunContext& context, cv::Feature2D& detector,
                         const KeypointRun& run) {
  const RgbImage& rgb = cas.frame().rgb;
  if (rgb.empty()) return FailedPrecondition(std::string(run.source) + ": needs the rgb view");
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled(std::string(run.source) + ": told to stop");
    if (static_cast<int>(hyp.pixels().size()) < run.min_pixels) continue;
    const std::optional<Crop> crop = CropOf(rgb, hyp, run.margin_px);
    if (!crop) continue;
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    detector.detectAndCompute(crop->grey, crop->mask, keypoints, descriptors);
    Keypoints out;
    out.source = run.source;
    out.descriptor_bytes = descriptors.empty() ? run.descriptor_bytes : descriptors.cols;
    for (size_t k = 0; k < keypoints.size() && static_cast<int>(k) < descriptors.rows; ++k) {
      const cv::KeyPoint& kp = keypoints[k];
      out.points_px.emplace_back(kp.pt.x + static_cast<float>(crop->x0),
                                 kp.pt.y + static_cast<float>(crop->y0));
      out.sizes_px.push_back(kp.size);
      out.angles_deg.push_back(kp.angle);
      AddDescriptor(descriptors, static_cast<int>(k), out.descriptors);
    }
    hyp.Add(std::move(out));
  }
  return Status::Ok();
}

}  // namespace sherlock
