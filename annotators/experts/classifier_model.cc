#include "annotators/experts/classifier_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "engine/cas/annotations.h"

namespace sherlock::experts {

// k of the k-NN vote; trees of the forest; folds of the SVM's held-out precision.
constexpr int kNeighbours = 5;
constexpr int kTrees = 60;
constexpr int kSvmFolds = 4;
constexpr char kFormat[] = "sherlock-classifier-1";
constexpr int kTrainingSeed = 1;

struct TrainedClassifier::Impl {
  ClassifierKind kind = ClassifierKind::kKnn;
  FeatureSet features = FeatureSet::kVfhColor;
  std::vector<std::string> classes;
  cv::Mat mean, scale;               // 1 x d, CV_32F: z = (x - mean) * scale
  std::vector<double> precision;     // SVM: held-out precision per class
  cv::Ptr<cv::ml::StatModel> model;  // KNearest, SVM or RTrees
};

namespace {

using Impl = TrainedClassifier::Impl;

// The raw feature row of `example`, or an error naming what it lacks.
Result<std::vector<float>> Row(FeatureSet features, const LabelledExample& example) {
  std::vector<float> row;
  const bool vfh = features != FeatureSet::kColor, color = features != FeatureSet::kVfh,
             box = features == FeatureSet::kVfhColorBox;
  if (vfh && example.vfh.empty()) {
    return FailedPrecondition("no VfhDescriptor for " + example.origin);
  }
  if (color && example.color.empty()) {
    return FailedPrecondition("no ColorHistogram for " + example.origin);
  }
  if (box && example.box.empty()) return FailedPrecondition("no Geometry for " + example.origin);
  if (vfh) row.insert(row.end(), example.vfh.begin(), example.vfh.end());
  if (color) row.insert(row.end(), example.color.begin(), example.color.end());
  if (box) row.insert(row.end(), example.box.begin(), example.box.end());
  return row;
}

cv::Mat Scaled(const Impl& impl, const std::vector<float>& row) {
  cv::Mat x(1, static_cast<int>(row.size()), CV_32F, const_cast<float*>(row.data()));
  cv::Mat z = (x - impl.mean).mul(impl.scale);
  return z;
}

cv::Ptr<cv::ml::StatModel> MakeModel(ClassifierKind kind) {
  switch (kind) {
    case ClassifierKind::kKnn: {
      auto knn = cv::ml::KNearest::create();
      knn->setDefaultK(kNeighbours);
      knn->setIsClassifier(true);
      return knn;
    }
    case ClassifierKind::kSvm: {
      auto svm = cv::ml::SVM::create();
      svm->setType(cv::ml::SVM::C_SVC);
      svm->setKernel(cv::ml::SVM::RBF);
      svm->setC(10.0);
      svm->setGamma(0.0);  // set from the feature count in Fit()
      svm->setTermCriteria(
          cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000, 1e-6));
      return svm;
    }
    case ClassifierKind::kRandomForest: {
      auto forest = cv::ml::RTrees::create();
      forest->setMaxDepth(12);
      forest->setMinSampleCount(2);
      forest->setActiveVarCount(0);  // sqrt of the feature count
      forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, kTrees, 0));
      return forest;
    }
  }
  return nullptr;
}

cv::Ptr<cv::ml::StatModel> Fit(ClassifierKind kind, const cv::Mat& samples,
                               const cv::Mat& responses) {
  // The forest draws its bootstrap samples and split features from this thread's OpenCV RNG:
  // seeded here, one training set gives one model whatever ran before (`sherlock train --table
  // --out` and `--out` alone wrote different files).
  cv::setRNGSeed(kTrainingSeed);
  cv::Ptr<cv::ml::StatModel> model = MakeModel(kind);
  if (auto svm = model.dynamicCast<cv::ml::SVM>()) svm->setGamma(1.0 / samples.cols);
  model->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses));
  return model;
}

// The class index and confidence for one scaled row.
std::pair<int, double> Decide(const Impl& impl, const cv::Mat& z) {
  switch (impl.kind) {
    case ClassifierKind::kKnn: {
      auto knn = impl.model.staticCast<cv::ml::KNearest>();
      cv::Mat results, neighbours;
      knn->findNearest(z, kNeighbours, results, neighbours);
      const int label = static_cast<int>(results.at<float>(0, 0));
      int votes = 0;
      for (int k = 0; k < neighbours.cols; ++k) {
        votes += static_cast<int>(neighbours.at<float>(0, k)) == label;
      }
      return {label, static_cast<double>(votes) / std::max(1, neighbours.cols)};
    }
    case ClassifierKind::kSvm: {
      const int label = static_cast<int>(impl.model->predict(z));
      const double p =
          label >= 0 && label < static_cast<int>(impl.precision.size()) ? impl.precision[label] : 0;
      return {label, p};
    }
    case ClassifierKind::kRandomForest: {
      auto forest = impl.model.staticCast<cv::ml::RTrees>();
      cv::Mat votes;
      forest->getVotes(z, votes, 0);
      // Row 0 holds the class labels, row 1 this sample's votes per class.
      int best = 0, total = 0;
      for (int c = 0; c < votes.cols; ++c) {
        total += votes.at<int>(1, c);
        if (votes.at<int>(1, c) > votes.at<int>(1, best)) best = c;
      }
      return {votes.at<int>(0, best),
              total > 0 ? static_cast<double>(votes.at<int>(1, best)) / total : 0.0};
    }
  }
  return {-1, 0.0};
}

}  // namespace

std::string_view ClassifierKindName(ClassifierKind kind) {
  switch (kind) {
    case ClassifierKind::kKnn:
      return "knn";
    case ClassifierKind::kSvm:
      return "svm";
    case ClassifierKind::kRandomForest:
      return "rf";
  }
  return "?";
}

Result<ClassifierKind> ParseClassifierKind(std::string_view name) {
  for (ClassifierKind kind : kAllClassifierKinds) {
    if (ClassifierKindName(kind) == name) return kind;
  }
  return InvalidArgument("unknown classifier '" + std::string(name) + "' (knn, svm or rf)");
}

std::string_view FeatureSetName(FeatureSet features) {
  switch (features) {
    case FeatureSet::kVfh:
      return "vfh";
    case FeatureSet::kColor:
      return "color";
    case FeatureSet::kVfhColor:
      return "vfh+color";
    case FeatureSet::kVfhColorBox:
      return "vfh+color+box";
  }
  return "?";
}

Result<FeatureSet> ParseFeatureSet(std::string_view name) {
  for (FeatureSet features : kAllFeatureSets) {
    if (FeatureSetName(features) == name) return features;
  }
  return InvalidArgument("unknown features '" + std::string(name) +
                         "' (vfh, color, vfh+color or vfh+color+box)");
}

std::vector<double> BoxFeatures(const Eigen::Vector3d& extent_m) {
  const double length = std::max(extent_m.x(), extent_m.y());
  const double width = std::min(extent_m.x(), extent_m.y());
  return {length, width, extent_m.z(), length > 0.0 ? width / length : 0.0};
}

LabelledExample ExampleOf(const Hypothesis& hypothesis) {
  LabelledExample example;
  if (const auto* vfh = hypothesis.Get<VfhDescriptor>()) example.vfh = vfh->histogram;
  if (const auto* color = hypothesis.Get<ColorHistogram>()) example.color = color->bins;
  if (const auto* geometry = hypothesis.Get<Geometry>()) {
    example.box = BoxFeatures(geometry->extent_m);
  }
  example.origin = "hypothesis " + std::to_string(hypothesis.id());
  return example;
}

Result<TrainedClassifier> TrainedClassifier::Train(ClassifierKind kind, FeatureSet features,
                                                   const std::vector<LabelledExample>& examples) {
  auto impl = std::make_shared<Impl>();
  impl->kind = kind;
  impl->features = features;
  std::map<std::string, int> index;
  for (const LabelledExample& e : examples) index.emplace(e.label, 0);
  if (index.size() < 2) {
    return InvalidArgument("training needs examples of two classes at least, got " +
                           std::to_string(index.size()));
  }
  for (auto& [name, i] : index) {
    i = static_cast<int>(impl->classes.size());
    impl->classes.push_back(name);
  }
  cv::Mat samples, responses(static_cast<int>(examples.size()), 1, CV_32S);
  for (size_t n = 0; n < examples.size(); ++n) {
    SHERLOCK_ASSIGN_OR_RETURN(std::vector<float> row, Row(features, examples[n]));
    if (!samples.empty() && static_cast<int>(row.size()) != samples.cols) {
      return InvalidArgument(examples[n].origin + ": " + std::to_string(row.size()) +
                             " features where the others have " + std::to_string(samples.cols));
    }
    samples.push_back(cv::Mat(1, static_cast<int>(row.size()), CV_32F, row.data()).clone());
    responses.at<int>(static_cast<int>(n)) = index[examples[n].label];
  }
  // Standardised features: the VFH and colour bins live on different scales.
  cv::Mat mean, stddev;
  cv::reduce(samples, mean, 0, cv::REDUCE_AVG);
  cv::Mat centred = samples - cv::repeat(mean, samples.rows, 1);
  cv::reduce(centred.mul(centred), stddev, 0, cv::REDUCE_AVG);
  cv::sqrt(stddev, stddev);
  impl->mean = mean;
  impl->scale = cv::Mat(1, samples.cols, CV_32F);
  for (int j = 0; j < samples.cols; ++j) {
    const float s = stddev.at<float>(0, j);
    impl->scale.at<float>(0, j) = s > 1e-6f ? 1.f / s : 0.f;  // a constant bin says nothing
  }
  cv::Mat z = centred.mul(cv::repeat(impl->scale, samples.rows, 1));
  try {
    if (kind == ClassifierKind::kSvm) {
      // Held-out precision per predicted class, over folds of the training data.
      std::vector<int> right(impl->classes.size(), 0), said(impl->classes.size(), 0);
      for (int fold = 0; fold < kSvmFolds; ++fold) {
        cv::Mat train_x, train_y, test_x, test_y;
        for (int r = 0; r < z.rows; ++r) {
          (r % kSvmFolds == fold ? test_x : train_x).push_back(z.row(r));
          (r % kSvmFolds == fold ? test_y : train_y).push_back(responses.row(r));
        }
        if (test_x.empty() || train_x.empty()) continue;
        cv::Ptr<cv::ml::StatModel> m = Fit(kind, train_x, train_y);
        for (int r = 0; r < test_x.rows; ++r) {
          const int p = static_cast<int>(m->predict(test_x.row(r)));
          if (p < 0 || p >= static_cast<int>(said.size())) continue;
          ++said[p];
          right[p] += p == test_y.at<int>(r);
        }
      }
      for (size_t c = 0; c < said.size(); ++c) {
        // Laplace-smoothed, so a class never predicted on a fold is not certain.
        impl->precision.push_back((right[c] + 1.0) / (said[c] + 2.0));
      }
    }
    impl->model = Fit(kind, z, responses);
  } catch (const cv::Exception& e) {
    return Internal(std::string("training the ") + std::string(ClassifierKindName(kind)) +
                    " classifier failed: " + e.what());
  }
  return TrainedClassifier(std::move(impl));
}

Status TrainedClassifier::Save(const std::string& path) const {
  const std::string temporary = path + ".tmp";
  try {
    cv::FileStorage fs(temporary, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return Unavailable("cannot write classifier model '" + path + "'");
    fs << "format" << kFormat;
    fs << "classifier" << std::string(ClassifierKindName(impl_->kind));
    fs << "features" << std::string(FeatureSetName(impl_->features));
    fs << "classes" << impl_->classes;
    fs << "mean" << impl_->mean << "scale" << impl_->scale;
    fs << "precision" << impl_->precision;
    fs << "model"
       << "{";
    impl_->model->write(fs);
    fs << "}";
    fs.release();
  } catch (const cv::Exception& e) {
    return Unavailable("cannot write classifier model '" + path + "': " + e.what());
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    return Unavailable("cannot move the classifier model into '" + path + "'");
  }
  return Status::Ok();
}

Result<TrainedClassifier> TrainedClassifier::Load(const std::string& path) {
  const auto bad = [&](const std::string& what) {
    return InvalidArgument("classifier model '" + path + "': " + what);
  };
  auto impl = std::make_shared<Impl>();
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) return NotFound("classifier model '" + path + "' cannot be read");
    if (fs["format"].empty() || static_cast<std::string>(fs["format"]) != kFormat) {
      return bad(std::string("not a Sherlock classifier (format is not ") + kFormat + ")");
    }
    auto kind = ParseClassifierKind(static_cast<std::string>(fs["classifier"]));
    if (!kind.ok()) return bad(kind.status().message());
    auto features = ParseFeatureSet(static_cast<std::string>(fs["features"]));
    if (!features.ok()) return bad(features.status().message());
    impl->kind = *kind;
    impl->features = *features;
    fs["classes"] >> impl->classes;
    fs["mean"] >> impl->mean;
    fs["scale"] >> impl->scale;
    fs["precision"] >> impl->precision;
    if (impl->classes.size() < 2) return bad("fewer than two classes");
    if (impl->mean.empty() || impl->mean.size() != impl->scale.size() ||
        impl->mean.type() != CV_32F || impl->scale.type() != CV_32F || impl->mean.rows != 1) {
      return bad("mean and scale must be two 1 x n float rows of one size");
    }
    if (*kind == ClassifierKind::kSvm && impl->precision.size() != impl->classes.size()) {
      return bad("an SVM needs one precision per class");
    }
    const cv::FileNode model = fs["model"];
    if (model.empty()) return bad("no model node");
    cv::Ptr<cv::ml::StatModel> m = MakeModel(*kind);
    m->read(model);
    if (!m->isTrained() || m->getVarCount() != impl->mean.cols) {
      return bad("the model is not trained on " + std::to_string(impl->mean.cols) + " features");
    }
    impl->model = m;
  } catch (const cv::Exception& e) {
    return bad(e.what());
  }
  return TrainedClassifier(std::move(impl));
}

Result<Prediction> TrainedClassifier::Predict(const LabelledExample& example) const {
  SHERLOCK_ASSIGN_OR_RETURN(std::vector<float> row, Row(impl_->features, example));
  if (static_cast<int>(row.size()) != impl_->mean.cols) {
    return FailedPrecondition(example.origin + ": " + std::to_string(row.size()) +
                              " features where the model reads " +
                              std::to_string(impl_->mean.cols));
  }
  const auto [label, confidence] = Decide(*impl_, Scaled(*impl_, row));
  if (label < 0 || label >= static_cast<int>(impl_->classes.size())) {
    return Internal("the classifier answered an unknown class " + std::to_string(label));
  }
  return Prediction{impl_->classes[label], confidence};
}

ClassifierKind TrainedClassifier::kind() const { return impl_->kind; }
FeatureSet TrainedClassifier::features() const { return impl_->features; }
const std::vector<std::string>& TrainedClassifier::classes() const { return impl_->classes; }

double Accuracy(const TrainedClassifier& classifier, const std::vector<LabelledExample>& examples) {
  if (examples.empty()) return 0.0;
  int right = 0;
  for (const LabelledExample& e : examples) {
    auto p = classifier.Predict(e);
    right += p.ok() && p->label == e.label;
  }
  return static_cast<double>(right) / static_cast<double>(examples.size());
}

std::pair<std::string, double> MajorityBaseline(const std::vector<LabelledExample>& training,
                                                const std::vector<LabelledExample>& test) {
  std::map<std::string, int> counts;
  for (const LabelledExample& e : training) ++counts[e.label];
  std::string majority;
  int most = 0;
  for (const auto& [label, count] : counts) {
    if (count > most) majority = label, most = count;
  }
  if (test.empty()) return {majority, 0.0};
  const auto hits = std::count_if(test.begin(), test.end(),
                                  [&](const LabelledExample& e) { return e.label == majority; });
  return {majority, static_cast<double>(hits) / static_cast<double>(test.size())};
}

}  // namespace sherlock::experts
