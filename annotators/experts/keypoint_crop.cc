#include "annotators/experts/keypoint_crop.h"

#include <algorithm>

namespace sherlock {

std::optional<KeypointCrop> CropForKeypoints(const RgbImage& rgb, const Hypothesis& hyp,
                                             int margin_px) {
  const int width = rgb.width(), height = rgb.height();
  const Roi& roi = hyp.roi();
  const int x0 = std::max(0, roi.x - margin_px), y0 = std::max(0, roi.y - margin_px);
  const int x1 = std::min(width, roi.x + roi.width + margin_px);
  const int y1 = std::min(height, roi.y + roi.height + margin_px);
  if (x1 <= x0 || y1 <= y0) return std::nullopt;
  KeypointCrop crop{cv::Mat(y1 - y0, x1 - x0, CV_8UC1), cv::Mat::zeros(y1 - y0, x1 - x0, CV_8UC1),
                    x0, y0};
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

void AddKeypointPlace(const KeypointCrop& crop, const cv::KeyPoint& kp, Keypoints& out) {
  out.points_px.emplace_back(kp.pt.x + static_cast<float>(crop.x0),
                             kp.pt.y + static_cast<float>(crop.y0));
  out.sizes_px.push_back(kp.size);
  out.angles_deg.push_back(kp.angle);
}

}  // namespace sherlock
