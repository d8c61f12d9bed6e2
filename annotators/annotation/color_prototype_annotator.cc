#include "annotators/annotation/color_prototype_annotator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

struct Prototype {
  std::string_view word;
  uint8_t r, g, b;  // a typical sRGB colour for the word
};

// Canonical colours of the words, as a person would pick them from a palette.
constexpr std::array<Prototype, 11> kPrototypes = {{{"red", 210, 35, 35},
                                                    {"orange", 240, 130, 25},
                                                    {"yellow", 235, 215, 40},
                                                    {"green", 40, 165, 55},
                                                    {"cyan", 35, 190, 205},
                                                    {"blue", 35, 65, 205},
                                                    {"magenta", 195, 45, 185},
                                                    {"white", 245, 245, 245},
                                                    {"grey", 128, 128, 128},
                                                    {"black", 25, 25, 25},
                                                    {"brown", 120, 75, 40}}};

// Lab of an sRGB colour through OpenCV, rescaled from its 8-bit encoding to L in [0, 100].
cv::Vec3d LabOf(const cv::Mat& rgb8) {
  cv::Mat lab;
  cv::cvtColor(rgb8, lab, cv::COLOR_RGB2Lab);
  const cv::Scalar mean = cv::mean(lab);
  return {mean[0] * 100.0 / 255.0, mean[1] - 128.0, mean[2] - 128.0};
}

const std::array<cv::Vec3d, kPrototypes.size()>& PrototypeLab() {
  static const auto lab = [] {
    std::array<cv::Vec3d, kPrototypes.size()> out;
    for (size_t i = 0; i < kPrototypes.size(); ++i) {
      cv::Mat pixel(1, 1, CV_8UC3,
                    cv::Scalar(kPrototypes[i].r, kPrototypes[i].g, kPrototypes[i].b));
      out[i] = LabOf(pixel);
    }
    return out;
  }();
  return lab;
}

double Distance(const cv::Vec3d& lab, const cv::Vec3d& prototype, double lightness_weight) {
  const double dl = lightness_weight * (lab[0] - prototype[0]);
  const double da = lab[1] - prototype[1], db = lab[2] - prototype[2];
  return std::sqrt(dl * dl + da * da + db * db);
}

std::vector<std::string> Domain() {
  std::vector<std::string> out;
  for (const Prototype& p : kPrototypes) out.emplace_back(p.word);
  return out;
}

}  // namespace

const AnnotatorDescriptor& ColorPrototypeAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "ColorPrototype",
      .doc = "semantic colour from the mean L*a*b* colour, named by the nearest prototype colour",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView},
      .outputs = {{"SemanticColor", false, Domain()}},
      .capabilities = {"color"},
      .parameters = {{"lightness_weight", ParameterType::kDouble, 0.5,
                      "weight of the lightness difference against the chroma axes"},
                     {"temperature", ParameterType::kDouble, 10.0,
                      "softmax temperature of the shares, L*a*b* units"}},
      .cost_ms = 0.6,  // above Color's: the planner picks the histogram expert first
  };
  return d;
}

ColorPrototypeAnnotator::ColorPrototypeAnnotator(const ParameterMap& params)
    : lightness_weight_(params.GetDouble("lightness_weight")),
      temperature_(std::max(1e-3, params.GetDouble("temperature"))) {}

std::string_view ColorPrototypeAnnotator::NearestWord(double l, double a, double b,
                                                      double lightness_weight) {
  const auto& prototypes = PrototypeLab();
  size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < prototypes.size(); ++i) {
    const double d = Distance({l, a, b}, prototypes[i], lightness_weight);
    if (d < best_distance) best_distance = d, best = i;
  }
  return kPrototypes[best].word;
}

Status ColorPrototypeAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  if (rgb == nullptr) return FailedPrecondition("ColorPrototype: no rgb view");
  const auto& prototypes = PrototypeLab();
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("ColorPrototype: told to stop");
    cv::Mat pixels(static_cast<int>(hyp.pixels().size()), 1, CV_8UC3);
    int n = 0;
    for (int32_t i : hyp.pixels()) {
      if (i < 0 || static_cast<size_t>(i) >= rgb->size()) continue;
      const Rgb8& p = (*rgb)[i];
      pixels.at<cv::Vec3b>(n++, 0) = cv::Vec3b(p.r, p.g, p.b);
    }
    if (n == 0) continue;
    const cv::Vec3d lab = LabOf(pixels.rowRange(0, n));
    std::array<double, kPrototypes.size()> weight{};
    double nearest = std::numeric_limits<double>::infinity();
    for (size_t w = 0; w < prototypes.size(); ++w) {
      weight[w] = Distance(lab, prototypes[w], lightness_weight_);
      nearest = std::min(nearest, weight[w]);
    }
    double total = 0.0;
    for (double& w : weight) total += (w = std::exp(-(w - nearest) / temperature_));
    SemanticColor color;
    color.source = "ColorPrototype";
    size_t best = 0;
    for (size_t w = 0; w < kPrototypes.size(); ++w) {
      color.shares[std::string(kPrototypes[w].word)] = weight[w] / total;
      if (weight[w] > weight[best]) best = w;
    }
    color.color = std::string(kPrototypes[best].word);
    color.confidence = weight[best] / total;
    hyp.Add(std::move(color));
  }
  return Status::Ok();
}

}  // namespace sherlock
