// sherlock-train (`sherlock train`): trains an object classifier (k-NN, SVM or random forest
// from OpenCV's ml module over VFH descriptors, colour histograms and box sizes) on labelled frames
// and saves it for the Classifier annotator, whose `model_file` parameter names the file.
//
//   sherlock train --out config/models/scenes-rf.yml            # built-in scenes, seeds 1-8
//   sherlock train --data mosd --classifier knn --out mosd-knn.yml   # mOSD even scenes
//   sherlock train --table                                       # held-out accuracy table
//
// Labelled frames: the built-in scenes' ground truth, each seen from a camera moved by the seed,
// or the mOSD learn scenes' human labels (box scenes 0-24 "Box", cylindric scenes 33-44
// "Cylinder"; the even ones train, the odd ones test). Scoring is always on frames not trained
// on: the seeds from --first-test-seed, or the odd mOSD scenes.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "annotators/experts/classifier_examples.h"
#include "annotators/experts/classifier_model.h"
#include "engine/scene/builtin_scenes.h"

namespace {

using namespace sherlock;
using namespace sherlock::experts;

int Fail(const Status& status) {
  std::fprintf(stderr, "sherlock train: %s\n", status.ToString().c_str());
  return 2;
}

Result<std::vector<LabelledExample>> Examples(const std::string& data, const std::string& folder,
                                              bool training, uint64_t first_seed, int seeds) {
  if (data == "scenes") return SceneExamples(BuiltinSceneNames(), first_seed, seeds);
  std::vector<int> scenes;
  for (int i = training ? 0 : 1; i <= 44; i += 2) {
    if (i < 25 || i > 32) scenes.push_back(i);
  }
  return MosdExamples(folder + "/mosd-learn", scenes);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Train an object classifier for the Classifier annotator"};
  app.name("sherlock train");
  std::string data = "scenes", folder = SHERLOCK_DEFAULT_DATA_DIR, out, kind_name = "rf",
              features_name = "vfh+color+box";
  uint64_t first_seed = 1, first_test_seed = 5001;
  int seeds = 8, test_seeds = 3;
  bool table = false;
  app.add_option("--data", data, "labelled frames: scenes (built-in) or mosd")
      ->check(CLI::IsMember({"scenes", "mosd"}))
      ->capture_default_str();
  app.add_option("--data-dir", folder, "folder holding mosd-learn/")->capture_default_str();
  app.add_option("--classifier", kind_name, "knn, svm or rf")->capture_default_str();
  app.add_option("--features", features_name, "vfh, color, vfh+color or vfh+color+box")
      ->capture_default_str();
  app.add_option("--first-seed", first_seed, "first training seed (scenes)")->capture_default_str();
  app.add_option("--seeds", seeds, "training seeds (scenes)")->capture_default_str();
  app.add_option("--first-test-seed", first_test_seed, "first held-out seed (scenes)")
      ->capture_default_str();
  app.add_option("--test-seeds", test_seeds, "held-out seeds (scenes)")->capture_default_str();
  app.add_option("--out", out, "model file to write");
  app.add_flag("--table", table, "print every classifier's held-out accuracy and the baseline");
  CLI11_PARSE(app, argc, argv);
  if (out.empty() && !table) {
    std::fprintf(stderr, "sherlock train: give --out FILE or --table\n");
    return 2;
  }
  if (data == "scenes" && first_test_seed < first_seed + static_cast<uint64_t>(seeds) &&
      first_seed < first_test_seed + static_cast<uint64_t>(test_seeds)) {
    std::fprintf(stderr, "sherlock train: the held-out seeds overlap the training seeds\n");
    return 2;
  }
  auto kind = ParseClassifierKind(kind_name);
  if (!kind.ok()) return Fail(kind.status());
  auto features = ParseFeatureSet(features_name);
  if (!features.ok()) return Fail(features.status());

  auto training = Examples(data, folder, true, first_seed, seeds);
  if (!training.ok()) return Fail(training.status());
  auto test = Examples(data, folder, false, first_test_seed, test_seeds);
  if (!test.ok()) return Fail(test.status());
  const auto [majority, baseline] = MajorityBaseline(*training, *test);
  std::printf("%s: %zu training examples, %zu held-out; majority class %s scores %.3f\n",
              data.c_str(), training->size(), test->size(), majority.c_str(), baseline);
  if (table) {
    std::printf("%-11s", "held-out");
    for (FeatureSet f : kAllFeatureSets)
      std::printf(" %10s", std::string(FeatureSetName(f)).c_str());
    std::printf("\n");
    for (ClassifierKind k : kAllClassifierKinds) {
      std::printf("%-11s", std::string(ClassifierKindName(k)).c_str());
      for (FeatureSet f : kAllFeatureSets) {
        auto model = TrainedClassifier::Train(k, f, *training);
        if (!model.ok()) return Fail(model.status());
        std::printf(" %10.3f", Accuracy(*model, *test));
      }
      std::printf("\n");
    }
    std::printf("%-11s %10.3f\n", "majority", baseline);
  }
  if (out.empty()) return 0;
  auto model = TrainedClassifier::Train(*kind, *features, *training);
  if (!model.ok()) return Fail(model.status());
  if (Status s = model->Save(out); !s.ok()) return Fail(s);
  std::printf("%s %s on %zu examples (%zu classes), held-out accuracy %.3f: wrote %s\n",
              kind_name.c_str(), features_name.c_str(), training->size(), model->classes().size(),
              Accuracy(*model, *test), out.c_str());
  return 0;
}
