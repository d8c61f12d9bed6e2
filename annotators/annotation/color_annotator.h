#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/frame/image.h"

namespace sherlock {

/// Semantic colour and a colour histogram of each hypothesis's pixels, from HSV.
///
/// Every pixel gets one colour word: black when value < 0.2; else white (value > 0.75) or grey
/// when saturation < 0.2; else brown for hues 10-45 degrees with value < 0.6; else by hue: red
/// (< 12 or >= 340), orange (< 45), yellow (< 70), green (< 160), cyan (< 200), blue (< 260),
/// magenta (< 340). SemanticColor.shares holds the share of every word (all eleven, summing to 1)
/// and color the most frequent one. ColorHistogram has 8 hue x 4 saturation x 4 value bins
/// (index (h * 4 + s) * 4 + v), summing to 1. With `white_balance` the words are taken after a
/// white-patch correction of a mildly tinted frame (the histogram stays on the raw pixels).
///
/// Inputs: view rgb, the hypotheses. Outputs: SemanticColor, ColorHistogram.
/// Thread-safety: Process() is reentrant.
class ColorAnnotator final : public Annotator {
 public:
  static constexpr std::array<std::string_view, 11> kWords = {"red",  "orange", "yellow",  "green",
                                                              "cyan", "blue",   "magenta", "white",
                                                              "grey", "black",  "brown"};

  static const AnnotatorDescriptor& Descriptor();
  explicit ColorAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// The index into kWords of the colour word of one pixel.
  static int WordOf(const Rgb8& pixel);
  /// Per-channel gains that turn the frame's brightest pixels grey, when they are only mildly
  /// tinted; ones otherwise.
  static Eigen::Vector3f WhiteBalanceGains(const RgbImage& rgb);

 private:
  bool white_balance_;
};

}  // namespace sherlock
