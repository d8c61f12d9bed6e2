#include "annotators/annotation/color_annotator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

constexpr int kHueBins = 8, kSatBins = 4, kValBins = 4;

struct Hsv {
  float h_deg, s, v;  // [0, 360), [0, 1], [0, 1]
};

Hsv ToHsv(const Rgb8& p) {
  const float r = p.r / 255.f, g = p.g / 255.f, b = p.b / 255.f;
  const float mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  float h = 0.f;
  if (d > 0.f) {
    if (mx == r) {
      h = 60.f * std::fmod((g - b) / d, 6.f);
    } else if (mx == g) {
      h = 60.f * ((b - r) / d + 2.f);
    } else {
      h = 60.f * ((r - g) / d + 4.f);
    }
    if (h < 0.f) h += 360.f;
  }
  return {h, mx > 0.f ? d / mx : 0.f, mx};
}

int WordOfHsv(const Hsv& c) {
  if (c.v < 0.2f) return 9;                                        // black
  if (c.s < 0.2f) return c.v > 0.75f ? 7 : 8;                      // white : grey
  if (c.h_deg >= 10.f && c.h_deg < 45.f && c.v < 0.6f) return 10;  // brown
  if (c.h_deg < 12.f || c.h_deg >= 340.f) return 0;
  if (c.h_deg < 45.f) return 1;
  if (c.h_deg < 70.f) return 2;
  if (c.h_deg < 160.f) return 3;
  if (c.h_deg < 200.f) return 4;
  if (c.h_deg < 260.f) return 5;
  return 6;
}

std::vector<std::string> Domain() {
  std::vector<std::string> out;
  for (auto w : ColorAnnotator::kWords) out.emplace_back(w);
  return out;
}

}  // namespace

int ColorAnnotator::WordOf(const Rgb8& pixel) { return WordOfHsv(ToHsv(pixel)); }

const AnnotatorDescriptor& ColorAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "Color",
      .doc = "semantic colour (share of each colour word) and an HSV histogram per hypothesis",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView},
      .outputs = {{"SemanticColor", false, Domain()}, {"ColorHistogram", false, {}}},
      .capabilities = {"color"},
      .parameters = {{"white_balance", ParameterType::kBool, true,
                      "correct a mild tint of the frame from its brightest pixels first"}},
      .cost_ms = 0.5,
  };
  return d;
}

ColorAnnotator::ColorAnnotator(const ParameterMap& params)
    : white_balance_(params.GetBool("white_balance")) {}

Eigen::Vector3f ColorAnnotator::WhiteBalanceGains(const RgbImage& rgb) {
  // White patch: the brightest 3% of a sample of pixels is taken for white when its tint is mild
  // (a warm lamp, a camera's auto white balance); a saturated bright patch is a coloured object.
  // The brightest are those of the highest r + g + b, ties going to the later pixel; found from
  // a histogram of r + g + b instead of selecting among the samples (a third of Color's time).
  constexpr size_t kEvery = 7;
  std::array<int, 3 * 255 + 1> count{};
  size_t samples = 0;
  for (size_t i = 0; i < rgb.size(); i += kEvery, ++samples) {
    const Rgb8& p = rgb[i];
    ++count[p.r + p.g + p.b];
  }
  if (samples == 0) return Eigen::Vector3f::Ones();
  const size_t top = std::max<size_t>(1, samples * 3 / 100);
  int threshold = 3 * 255;  // all brighter ones are taken, and the latest of this one
  size_t brighter = 0;
  while (brighter + static_cast<size_t>(count[threshold]) < top) brighter += count[threshold--];
  size_t at_threshold = top - brighter;
  // Channel sums are whole numbers far below 2^24: exact in any order, as float sums were.
  int64_t sum[3] = {0, 0, 0};
  for (size_t k = samples; k-- > 0;) {
    const Rgb8& p = rgb[k * kEvery];
    const int lum = p.r + p.g + p.b;
    if (lum < threshold || (lum == threshold && at_threshold == 0)) continue;
    if (lum == threshold) --at_threshold;
    sum[0] += p.r, sum[1] += p.g, sum[2] += p.b;
  }
  Eigen::Vector3f mean(static_cast<float>(sum[0]), static_cast<float>(sum[1]),
                       static_cast<float>(sum[2]));
  mean /= static_cast<float>(top);
  const float mx = mean.maxCoeff(), mn = mean.minCoeff();
  if (mx <= 0.f || (mx - mn) / mx > 0.3f) return Eigen::Vector3f::Ones();
  return Eigen::Vector3f(mx / std::max(1.f, mean.x()), mx / std::max(1.f, mean.y()),
                         mx / std::max(1.f, mean.z()));
}

Status ColorAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto rgb = cas.View<RgbImage>(kRgbView);
  if (rgb == nullptr) return FailedPrecondition("Color: no rgb view");
  const Eigen::Vector3f gains = white_balance_ ? WhiteBalanceGains(*rgb) : Eigen::Vector3f::Ones();
  // The balanced value of each channel value, looked up instead of computed per pixel.
  std::array<uint8_t, 256> gain_r, gain_g, gain_b;
  for (int v = 0; v < 256; ++v) {
    gain_r[v] = static_cast<uint8_t>(std::min(255.f, static_cast<float>(v) * gains.x()));
    gain_g[v] = static_cast<uint8_t>(std::min(255.f, static_cast<float>(v) * gains.y()));
    gain_b[v] = static_cast<uint8_t>(std::min(255.f, static_cast<float>(v) * gains.z()));
  }
  auto balanced = [&](const Rgb8& p) { return Rgb8{gain_r[p.r], gain_g[p.g], gain_b[p.b]}; };
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("Color: told to stop");
    std::array<double, kWords.size()> counts{};
    std::vector<double> bins(kHueBins * kSatBins * kValBins, 0.0);
    for (int32_t i : hyp.pixels()) {
      if (i < 0 || static_cast<size_t>(i) >= rgb->size()) continue;
      const Rgb8 p = balanced((*rgb)[i]);
      const Hsv c = ToHsv(p);
      counts[WordOfHsv(c)] += 1.0;
      const int hb = std::min(kHueBins - 1, static_cast<int>(c.h_deg / 360.f * kHueBins));
      const int sb = std::min(kSatBins - 1, static_cast<int>(c.s * kSatBins));
      const int vb = std::min(kValBins - 1, static_cast<int>(c.v * kValBins));
      bins[(hb * kSatBins + sb) * kValBins + vb] += 1.0;
    }
    const double total = static_cast<double>(hyp.pixels().size());
    if (total <= 0.0) continue;
    SemanticColor color;
    color.source = "Color";
    size_t best = 0;
    for (size_t w = 0; w < kWords.size(); ++w) {
      color.shares[std::string(kWords[w])] = counts[w] / total;
      if (counts[w] > counts[best]) best = w;
    }
    color.color = std::string(kWords[best]);
    color.confidence = counts[best] / total;
    ColorHistogram histogram;
    histogram.source = "Color";
    for (double& b : bins) b /= total;
    histogram.bins = std::move(bins);
    hyp.Add(std::move(color));
    hyp.Add(std::move(histogram));
  }
  return Status::Ok();
}

}  // namespace sherlock
