#include "server/daemon/snapshot_image.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"

namespace sherlock {
namespace {

// BGR colours that stand out on a kitchen scene; hypotheses take them in turn.
const cv::Scalar kPalette[] = {{0, 0, 255},   {0, 200, 0},   {255, 80, 0},
                               {0, 200, 255}, {255, 0, 255}, {255, 255, 0}};

cv::Mat BgrOf(const Frame& f) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  if (f.rgb.empty()) return cv::Mat(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  // Rgb8 is three packed bytes, so the image is a CV_8UC3 Mat in RGB order.
  const cv::Mat rgb(f.rgb.height(), f.rgb.width(), CV_8UC3,
                    const_cast<Rgb8*>(f.rgb.data()));  // read only: converted into a new Mat
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void DrawLabel(cv::Mat& image, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  constexpr double kScale = 0.45;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, kScale, 1, &baseline);
  at.x = std::clamp(at.x, 0, std::max(0, image.cols - size.width));
  at.y = std::clamp(at.y, size.height + 2, std::max(size.height + 2, image.rows - baseline));
  cv::rectangle(image, cv::Point(at.x, at.y - size.height - 2),
                cv::Point(at.x + size.width, at.y + baseline), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, kScale, colour, 1, cv::LINE_AA);
}

}  // namespace

std::string SnapshotLabel(const Hypothesis& h, const std::string& object_id) {
  std::string label = object_id.empty() ? "h" + std::to_string(h.id()) : "#" + object_id;
  const auto add = [&label](const std::string& word) {
    if (!word.empty()) label += " " + word;
  };
  if (const auto* c = h.Get<Classification>()) add(c->class_name);
  if (const auto* c = h.Get<SemanticColor>()) add(c->color);
  if (const auto* s = h.Get<Shape>()) add(s->shape);
  if (const auto* s = h.Get<SemanticSize>()) add(s->size);
  return label;
}

Result<SnapshotImage> RenderSnapshot(const Cas& cas,
                                     const std::vector<std::pair<int, std::string>>& assignments) {
  const Frame& f = cas.frame();
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  if (w <= 0 || h <= 0) return FailedPrecondition("the latest frame has no size");
  if (!f.rgb.empty() && (f.rgb.width() != w || f.rgb.height() != h)) {
    return FailedPrecondition("the latest frame's colour image is not of its intrinsics' size");
  }
  cv::Mat image = BgrOf(f);
  int k = 0;
  for (const Hypothesis& hyp : cas.hypotheses()) {
    const cv::Scalar colour = kPalette[k++ % std::size(kPalette)];
    cv::Mat mask(h, w, CV_8UC1, cv::Scalar(0));
    for (int32_t p : hyp.pixels()) {
      if (p >= 0 && p < w * h) mask.at<uint8_t>(p / w, p % w) = 255;
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(image, contours, -1, colour, 1);
    const Roi& r = hyp.roi();
    cv::rectangle(image, cv::Rect(r.x, r.y, r.width, r.height), colour, 2);
    std::string object_id;
    for (const auto& [hypothesis, id] : assignments) {
      if (hypothesis == hyp.id()) object_id = id;
    }
    DrawLabel(image, SnapshotLabel(hyp, object_id), cv::Point(r.x, r.y - 4), colour);
  }
  SnapshotImage out;
  if (!cv::imencode(".png", image, out.png)) return Internal("PNG encoding of the snapshot failed");
  out.width = static_cast<uint32_t>(w);
  out.height = static_cast<uint32_t>(h);
  out.stamp_ns = f.stamp_ns;
  out.hypotheses = static_cast<uint32_t>(cas.hypotheses().size());
  return out;
}

}  // namespace sherlock
