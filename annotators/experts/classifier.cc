#include "annotators/experts/classifier.h"

#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& ClassifierAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "Classifier",
      .doc =
          "object class from VFH, colour histogram and box size (OpenCV ml k-NN, SVM or "
          "random forest)",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_annotations = {"VfhDescriptor", "ColorHistogram", "Geometry"},
      .outputs = {{"Classification", false, {}}},
      .parameters = {{"model_file", ParameterType::kString, std::string("scenes-rf.yml"),
                      "model written by `sherlock train` (relative: in config/models)"},
                     {"min_confidence", ParameterType::kDouble, 0.0,
                      "classifications below this confidence are not added"}},
      .cost_ms = 1.0,  // experts_bench: tens of microseconds per hypothesis
  };
  return d;
}

std::string ClassifierAnnotator::ModelsDir() { return SHERLOCK_MODELS_DIR; }

ClassifierAnnotator::ClassifierAnnotator(const ParameterMap& params)
    : min_confidence_(params.GetDouble("min_confidence")) {
  std::string path = params.GetString("model_file");
  if (!path.empty() && path.front() != '/') path = ModelsDir() + "/" + path;
  auto loaded = experts::TrainedClassifier::Load(path);
  if (loaded.ok()) {
    model_ = std::move(loaded).value();
  } else {
    load_status_ = loaded.status().WithContext("Classifier");
  }
}

Status ClassifierAnnotator::Process(Cas& cas, const RunContext& context) {
  if (!model_) return load_status_;
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("Classifier: told to stop");
    const experts::LabelledExample example = experts::ExampleOf(hyp);
    auto prediction = model_->Predict(example);
    if (!prediction.ok()) continue;  // no descriptor: too few points to describe
    if (prediction->confidence < min_confidence_) continue;
    Classification cls;
    cls.source = "Classifier";
    cls.class_name = prediction->label;
    cls.confidence = prediction->confidence;
    hyp.Add(std::move(cls));
  }
  return Status::Ok();
}

}  // namespace sherlock
