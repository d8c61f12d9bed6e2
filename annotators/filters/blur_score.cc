#include "annotators/filters/blur_score.h"

#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

const AnnotatorDescriptor& BlurScoreAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "BlurScore",
      .doc = "frame sharpness: variance of the Laplacian of the grey image",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = false,
      .input_views = {kRgbView},
      .outputs = {{"BlurScore", false, {}}},
      .capabilities = {"color"},
      .parameters = {{"stride", ParameterType::kInt, int64_t{1},
                      "use every stride-th pixel (1: full resolution)"}},
      .cost_ms = 1.0,
  };
  return d;
}

BlurScoreAnnotator::BlurScoreAnnotator(const ParameterMap& params)
    : stride_(static_cast<int>(params.GetInt("stride"))) {}

Status BlurScoreAnnotator::Process(Cas& cas, const RunContext& /*context*/) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  if (rgb == nullptr || rgb->empty()) return FailedPrecondition("BlurScore: no rgb view");
  if (stride_ < 1) return InvalidArgument("BlurScore: stride must be at least 1");
  const cv::Mat colour(rgb->height(), rgb->width(), CV_8UC3,
                       const_cast<Rgb8*>(rgb->data()));  // read only
  cv::Mat grey;
  cv::cvtColor(colour, grey, cv::COLOR_RGB2GRAY);
  if (stride_ > 1) {
    cv::resize(grey, grey, cv::Size(), 1.0 / stride_, 1.0 / stride_, cv::INTER_NEAREST);
  }
  cv::Mat laplacian;
  cv::Laplacian(grey, laplacian, CV_16S, 3);
  cv::Scalar mean, stddev;
  cv::meanStdDev(laplacian, mean, stddev);
  BlurScore score;
  score.source = "BlurScore";
  score.laplacian_variance = stddev[0] * stddev[0];
  cas.scene().Add(std::move(score));
  return Status::Ok();
}

}  // namespace sherlock
