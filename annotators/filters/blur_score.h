#pragma once

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Frame fact: sharpness as the variance of the Laplacian of the grey image (OpenCV, 3x3
/// aperture), on every `stride`-th pixel of each row and column. Higher is sharper; what counts as
/// blurred is the belief state's threshold.
/// Inputs: view rgb. Outputs: scene BlurScore. Thread-safety: Process() is reentrant.
class BlurScoreAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit BlurScoreAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  int stride_;
};

}  // namespace sherlock
