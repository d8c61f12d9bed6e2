#pragma once

// A trained object classifier (k-NN, SVM or random forest from OpenCV's ml module) over a
// hypothesis's VFH descriptor, colour histogram and oriented box, with its class names and
// feature scaling, saved to and loaded from one file. OpenCV stays inside classifier_model.cc.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {
class Hypothesis;
}

namespace sherlock::experts {

enum class ClassifierKind { kKnn, kSvm, kRandomForest };
/// "knn", "svm", "rf".
std::string_view ClassifierKindName(ClassifierKind kind);
Result<ClassifierKind> ParseClassifierKind(std::string_view name);
inline constexpr ClassifierKind kAllClassifierKinds[] = {ClassifierKind::kKnn, ClassifierKind::kSvm,
                                                         ClassifierKind::kRandomForest};

/// Which features a classifier reads: the VFH descriptor, the colour histogram, both
/// concatenated, or both and the size of the oriented box (BoxFeatures). Names "vfh", "color",
/// "vfh+color", "vfh+color+box". The VFH is normalised and so blind to size: a 16 x 3.5 cm
/// spoon and an 18 x 2 cm knife, both blue and flat, differ in their box alone.
enum class FeatureSet { kVfh, kColor, kVfhColor, kVfhColorBox };
std::string_view FeatureSetName(FeatureSet features);
Result<FeatureSet> ParseFeatureSet(std::string_view name);
inline constexpr FeatureSet kAllFeatureSets[] = {FeatureSet::kVfh, FeatureSet::kColor,
                                                 FeatureSet::kVfhColor, FeatureSet::kVfhColorBox};

/// One labelled example: a class name and the features of its region.
struct LabelledExample {
  std::string label;
  std::vector<double> vfh;    // VfhDescriptor histogram, empty when none
  std::vector<double> color;  // ColorHistogram bins, empty when none
  std::vector<double> box;    // BoxFeatures of the Geometry, empty when none
  std::string origin;         // e.g. "breakfast seed 3", for error messages and reports
};

/// The box features of an oriented bounding box of full extents `extent_m` (x, y along the
/// support, z its height): length and width on the support (length >= width) and height, in
/// metres, and width / length.
std::vector<double> BoxFeatures(const Eigen::Vector3d& extent_m);

/// The example a hypothesis gives (its VfhDescriptor, ColorHistogram and Geometry), unlabelled.
LabelledExample ExampleOf(const Hypothesis& hypothesis);

/// What a classifier says about one example.
struct Prediction {
  std::string label;
  /// k-NN: share of the k neighbours voting for the label; random forest: share of the trees;
  /// SVM (OpenCV's gives no probabilities): the precision of the label on held-out folds of the
  /// training data.
  double confidence = 0.0;
};

/// Thread-safety: a loaded or trained classifier is immutable; Predict() may run concurrently.
class TrainedClassifier {
 public:
  /// Trains on `examples` (every one must have the features `features` names; a missing one is
  /// an error naming its origin). REQUIRES: at least two classes.
  static Result<TrainedClassifier> Train(ClassifierKind kind, FeatureSet features,
                                         const std::vector<LabelledExample>& examples);
  /// Reads a file written by Save(); errors name the file and what is wrong with it.
  static Result<TrainedClassifier> Load(const std::string& path);
  /// Writes the model (OpenCV's own serialisation of the cv::ml model inside a YAML file with the
  /// class names and feature scaling); replaces `path` atomically.
  Status Save(const std::string& path) const;

  /// The label of `example`; FailedPrecondition when it lacks a feature the model reads.
  Result<Prediction> Predict(const LabelledExample& example) const;

  ClassifierKind kind() const;
  FeatureSet features() const;
  const std::vector<std::string>& classes() const;

  struct Impl;

 private:
  explicit TrainedClassifier(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

/// Accuracy of `classifier` on `examples` (share predicted right); 0 for none.
double Accuracy(const TrainedClassifier& classifier, const std::vector<LabelledExample>& examples);

/// The most frequent label of `training` and the share of `test` examples carrying it: what
/// always answering the majority class scores.
std::pair<std::string, double> MajorityBaseline(const std::vector<LabelledExample>& training,
                                                const std::vector<LabelledExample>& test);

}  // namespace sherlock::experts
