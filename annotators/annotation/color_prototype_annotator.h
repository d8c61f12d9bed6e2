#pragma once

#include <array>
#include <string_view>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/frame/image.h"

namespace sherlock {

/// A second colour expert, independent of Color's per-pixel hue rules: the mean CIE L*a*b* colour
/// of each hypothesis's pixels, named by the nearest of eleven prototype colours (the same words
/// as Color). Lightness counts `lightness_weight` times as much as the chroma axes in the
/// distance, because shading changes lightness far more than it changes chroma. Mean colour and
/// per-pixel majority fail differently (a mean is pulled by background pixels at a mask's edge; a
/// majority flips between two hues on a shaded object), which is what makes fusing them pay.
/// SemanticColor.shares holds a softmax over the prototype distances (temperature
/// `temperature`, in L*a*b* units), color the nearest word, confidence its share.
///
/// Inputs: view rgb, the hypotheses. Outputs: SemanticColor (source "ColorPrototype").
/// Thread-safety: Process() is reentrant.
class ColorPrototypeAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ColorPrototypeAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// The prototype word nearest to a mean L*a*b* colour (L in [0, 100], a and b about [-128, 127]).
  static std::string_view NearestWord(double l, double a, double b, double lightness_weight);

 private:
  double lightness_weight_;
  double temperature_;
};

}  // namespace sherlock
