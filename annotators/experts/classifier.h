#pragma once

#include <optional>
#include <string>

#include "annotators/experts/classifier_model.h"
#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Classifies each hypothesis from its VFH descriptor, colour histogram and oriented box with a
/// model trained by `sherlock train` (k-NN, SVM or random forest from OpenCV's ml module; the file
/// says which and which features it reads). Gives a Classification with the model's confidence (see
/// experts::Prediction); the belief state fuses it with the other experts' Classification votes.
/// A relative `model_file` is read from config/models. A model that cannot be read fails every
/// Process() with the file's error (the annotator is built before any frame, and must not throw).
///
/// Task-specific: in the registry, planned for inspect :class. Inputs: VfhDescriptor,
/// ColorHistogram, Geometry (a model that reads no box ignores it). Outputs: Classification (open
/// domain: the model's classes).
/// Thread-safety: Process() is reentrant (the model is immutable).
class ClassifierAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ClassifierAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// Where a relative model file is looked for (the source tree's config/models).
  static std::string ModelsDir();

 private:
  std::optional<experts::TrainedClassifier> model_;
  Status load_status_;
  double min_confidence_;
};

}  // namespace sherlock
