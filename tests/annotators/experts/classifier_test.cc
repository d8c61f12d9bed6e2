// The classifiers (k-NN, SVM, random forest over VFH, colour histograms and box sizes), trained on
// the fly on the built-in scenes seen from cameras moved by training seeds 1-8 and scored on
// held-out seeds 5001-5003 (other camera poses and noise, never a training frame); and on the real
// mOSD learn scenes (box vs cylinder), trained on the even scenes, scored on the odd ones. Each
// prints its accuracy next to the majority-class baseline. Then: the box features, the model file
// round trip and its reproducibility, the Classifier annotator's Classification with a confidence,
// and the belief state fusing it.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "annotators/experts/classifier_examples.h"
#include "annotators/experts/classifier_model.h"
#include "annotators/register.h"
#include "engine/belief/belief_state.h"
#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

using experts::ClassifierKind;
using experts::FeatureSet;
using experts::LabelledExample;
using experts::TrainedClassifier;

const std::vector<std::string> kScenes = {"breakfast", "chemistry-lab", "supermarket-shelf"};
constexpr uint64_t kFirstTrainingSeed = 1;
constexpr int kTrainingSeeds = 8;
constexpr uint64_t kFirstTestSeed = 5001;
constexpr int kTestSeeds = 3;

const std::vector<LabelledExample>& Training() {
  static const auto* examples = [] {
    auto e = experts::SceneExamples(kScenes, kFirstTrainingSeed, kTrainingSeeds);
    EXPECT_TRUE(e.ok()) << e.status();
    return new std::vector<LabelledExample>(e.ok() ? *e : std::vector<LabelledExample>{});
  }();
  return *examples;
}

const std::vector<LabelledExample>& HeldOut() {
  static const auto* examples = [] {
    auto e = experts::SceneExamples(kScenes, kFirstTestSeed, kTestSeeds);
    EXPECT_TRUE(e.ok()) << e.status();
    return new std::vector<LabelledExample>(e.ok() ? *e : std::vector<LabelledExample>{});
  }();
  return *examples;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "-" + std::to_string(::getpid()) + ".yml"))
      .string();
}

// Prints one table row per classifier and feature set; returns accuracy[kind][features].
std::map<std::pair<ClassifierKind, FeatureSet>, double> Table(
    const std::string& title, const std::vector<LabelledExample>& training,
    const std::vector<LabelledExample>& test) {
  const auto [majority, baseline] = experts::MajorityBaseline(training, test);
  std::printf("%s: %zu training, %zu held-out examples; majority class %s: %.3f\n", title.c_str(),
              training.size(), test.size(), majority.c_str(), baseline);
  std::map<std::pair<ClassifierKind, FeatureSet>, double> out;
  for (ClassifierKind kind : experts::kAllClassifierKinds) {
    std::printf("  %-4s", std::string(experts::ClassifierKindName(kind)).c_str());
    for (FeatureSet features : experts::kAllFeatureSets) {
      auto model = TrainedClassifier::Train(kind, features, training);
      EXPECT_TRUE(model.ok()) << model.status();
      if (!model.ok()) continue;
      const double accuracy = experts::Accuracy(*model, test);
      out[{kind, features}] = accuracy;
      std::printf("  %s %.3f", std::string(experts::FeatureSetName(features)).c_str(), accuracy);
    }
    std::printf("\n");
  }
  return out;
}

TEST(Classifiers, BeatTheMajorityClassOnHeldOutSeedsOfTheBuiltInScenes) {
  ASSERT_GT(Training().size(), 100u);
  ASSERT_GT(HeldOut().size(), 40u);
  const auto [majority, baseline] = experts::MajorityBaseline(Training(), HeldOut());
  const auto accuracy = Table("built-in scenes, seeds 1-8 -> 5001-5003", Training(), HeldOut());
  for (ClassifierKind kind : experts::kAllClassifierKinds) {
    SCOPED_TRACE(std::string(experts::ClassifierKindName(kind)));
    // Shape alone tells fewer classes apart (three boxes of one size, two bottles): above
    // the baseline by a wide margin, but not near perfect.
    EXPECT_GT(accuracy.at({kind, FeatureSet::kVfh}), baseline + 0.3);
    EXPECT_GE(accuracy.at({kind, FeatureSet::kVfhColor}), 0.85);
    EXPECT_GE(accuracy.at({kind, FeatureSet::kVfhColorBox}), 0.85);
  }
}

TEST(Classifiers, TellMosdBoxesFromCylindersOnScenesNotTrainedOn) {
  const std::string folder = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn";
  ASSERT_TRUE(std::filesystem::exists(folder + "/learn0.pcd"))
      << "the real mOSD data is missing: " << folder;
  std::vector<int> even, odd;
  for (int i = 0; i <= 44; ++i) {
    if (i >= 25 && i <= 32) continue;  // occluded scenes mix boxes and cylinders
    (i % 2 == 0 ? even : odd).push_back(i);
  }
  auto training = experts::MosdExamples(folder, even);
  ASSERT_TRUE(training.ok()) << training.status();
  auto test = experts::MosdExamples(folder, odd);
  ASSERT_TRUE(test.ok()) << test.status();
  const auto [majority, baseline] = experts::MajorityBaseline(*training, *test);
  const auto accuracy = Table("mOSD learn, even -> odd scenes", *training, *test);
  for (ClassifierKind kind : experts::kAllClassifierKinds) {
    SCOPED_TRACE(std::string(experts::ClassifierKindName(kind)));
    EXPECT_GT(accuracy.at({kind, FeatureSet::kVfh}), baseline + 0.1);
  }
}

TEST(Classifiers, TheBoxFeaturesAreLengthWidthHeightAndTheirRatioWhateverTheBoxsAxes) {
  const std::vector<double> spoon = {0.16, 0.035, 0.015, 0.035 / 0.16};
  EXPECT_EQ(experts::BoxFeatures(Eigen::Vector3d(0.035, 0.16, 0.015)), spoon);
  EXPECT_EQ(experts::BoxFeatures(Eigen::Vector3d(0.16, 0.035, 0.015)), spoon);
  EXPECT_EQ(experts::BoxFeatures(Eigen::Vector3d::Zero()), (std::vector<double>{0, 0, 0, 0}));
}

TEST(Classifiers, AModelReadingTheBoxNamesAnExampleWithoutOne) {
  std::vector<LabelledExample> examples = Training();
  ASSERT_FALSE(examples.empty());
  examples.front().box.clear();
  EXPECT_EQ(TrainedClassifier::Train(ClassifierKind::kKnn, FeatureSet::kVfhColorBox, examples)
                .status()
                .message(),
            "no Geometry for " + examples.front().origin);
}

TEST(Classifiers, ASavedModelLoadsAndAnswersTheSame) {
  for (ClassifierKind kind : experts::kAllClassifierKinds) {
    auto model = TrainedClassifier::Train(kind, FeatureSet::kVfhColorBox, Training());
    ASSERT_TRUE(model.ok()) << model.status();
    const std::string path =
        TempPath(std::string("model-") + std::string(experts::ClassifierKindName(kind)));
    ASSERT_TRUE(model->Save(path).ok());
    auto loaded = TrainedClassifier::Load(path);
    ASSERT_TRUE(loaded.ok()) << loaded.status();
    EXPECT_EQ(loaded->kind(), kind);
    EXPECT_EQ(loaded->classes(), model->classes());
    for (const LabelledExample& e : HeldOut()) {
      auto a = model->Predict(e), b = loaded->Predict(e);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_EQ(a->label, b->label) << e.origin;
      EXPECT_NEAR(a->confidence, b->confidence, 1e-6) << e.origin;
      EXPECT_GT(a->confidence, 0.0);
      EXPECT_LE(a->confidence, 1.0);
    }
    std::filesystem::remove(path);
  }
}

// `sherlock train` makes the shipped model (config/models/README.md): the same examples must give
// the same file, whatever was trained before in the process (the forest's random draws).
TEST(Classifiers, TheSameExamplesTrainTheSameForest) {
  std::string saved[2];
  for (int run = 0; run < 2; ++run) {
    if (run == 1) {
      ASSERT_TRUE(
          TrainedClassifier::Train(ClassifierKind::kRandomForest, FeatureSet::kVfh, Training())
              .ok());
    }
    auto model = TrainedClassifier::Train(ClassifierKind::kRandomForest, FeatureSet::kVfhColorBox,
                                          Training());
    ASSERT_TRUE(model.ok()) << model.status();
    const std::string path = TempPath("model-rf-run" + std::to_string(run));
    ASSERT_TRUE(model->Save(path).ok());
    std::ifstream in(path);
    saved[run].assign(std::istreambuf_iterator<char>(in), {});
    std::filesystem::remove(path);
  }
  EXPECT_GT(saved[0].size(), 1000u);
  EXPECT_TRUE(saved[0] == saved[1]) << "two trainings on the same examples wrote different forests";
}

TEST(Classifiers, BadModelFilesAreNamedInTheError) {
  EXPECT_EQ(TrainedClassifier::Load("/nonexistent/model.yml").status().message(),
            "classifier model '/nonexistent/model.yml' cannot be read");
  const std::string path = TempPath("not-a-model");
  std::ofstream(path) << "%YAML:1.0\n---\nformat: something-else\n";
  EXPECT_EQ(TrainedClassifier::Load(path).status().message(),
            "classifier model '" + path +
                "': not a Sherlock classifier (format is not sherlock-classifier-1)");
  std::filesystem::remove(path);
  // The annotator is built whatever the file, and every frame then fails with its error.
  auto annotator = BuiltinRegistry().Build("Classifier", {{"model_file", "/nonexistent/m.yml"}});
  ASSERT_TRUE(annotator.ok()) << annotator.status();
  Cas cas(std::make_shared<const Frame>());
  EXPECT_EQ((*annotator)->Process(cas, RunContext{}).message(),
            "Classifier: classifier model '/nonexistent/m.yml' cannot be read");
}

TEST(Classifiers, TheAnnotatorClassifiesAHeldOutFrameAndTheBeliefStateFusesIt) {
  auto model =
      TrainedClassifier::Train(ClassifierKind::kRandomForest, FeatureSet::kVfhColor, Training());
  ASSERT_TRUE(model.ok()) << model.status();
  const std::string path = TempPath("model-rf-annotator");
  ASSERT_TRUE(model->Save(path).ok());
  auto belief = BeliefState::Open(BeliefStateOptions{}, ExpertReliabilities{});
  ASSERT_TRUE(belief.ok()) << belief.status();
  int right = 0, classified = 0;
  std::map<std::string, std::string> truth_at;  // rounded world position -> class
  for (uint64_t seed : {5101u, 5102u}) {
    auto cas = testing::RunExpertsOnTruth(
        "breakfast", seed, {"CerealBox", "JuiceCarton", "Plate", "Bowl", "Cup", "Knife", "Spoon"},
        {"Color"});
    ASSERT_NE(cas, nullptr);
    testing::RunAnnotator(*cas, "VfhDescriptor");
    testing::RunAnnotator(*cas, "Classifier", {{"model_file", path}});
    for (const Hypothesis& hyp : cas->hypotheses()) {
      const GroundTruthObject* truth = testing::TruthOf(*cas, testing::MajorityLabel(*cas, hyp));
      ASSERT_NE(truth, nullptr);
      const Classification* cls = hyp.Get<Classification>();
      if (cls == nullptr) continue;
      ++classified;
      EXPECT_EQ(cls->source, "Classifier");
      EXPECT_GT(cls->confidence, 0.0);
      EXPECT_LE(cls->confidence, 1.0);
      right += cls->class_name == truth->class_name;
    }
    belief.value()->Update(*cas);
  }
  std::printf("Classifier annotator on breakfast seeds 5101-5102: %d of %d right\n", right,
              classified);
  EXPECT_GE(classified, 10);
  EXPECT_GE(right, classified * 8 / 10);
  // The belief state's Classification attribute is the classifier's word for each object.
  const auto snapshot = belief.value()->Snapshot();
  int fused = 0;
  for (const auto& object : snapshot->objects()) {
    auto it = object->attributes.find("Classification");
    if (it == object->attributes.end()) continue;
    ++fused;
    EXPECT_FALSE(it->second.value.empty());
    EXPECT_GT(it->second.confidence, 0.0);
  }
  EXPECT_GE(fused, 5);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace sherlock
