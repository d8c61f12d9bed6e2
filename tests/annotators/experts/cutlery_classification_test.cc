// The Classifier's model (config/models/scenes-rf.yml, as the daemon loads it) on hypotheses as
// the pipeline makes them: the continuous pipeline with FlatObjects after the 3D clusters (where
// the planner puts it for a query about cutlery), then VfhDescriptor and Classifier. Render seeds
// 7101-7120 were used neither to train the model (seeds 1-8) nor to tune FlatObjects
// (6101-6120). The breakfast knife and spoon are both blue and flat; the knife is 18 x 2 cm, the
// spoon 16 x 3.5 cm, which the size-blind VFH does not see. Measured with the model over VFH and
// colour alone (vfh+color): the knife a Knife on 20 of 20 seeds, the spoon a Knife on 13 of 20
// (on 10 of 20 of seeds 7001-7020); with the box (vfh+color+box) the spoon is a Spoon on 20 of 20.
// Over every scene the box costs little: hypotheses mostly (80%) of one object of a known class,
// seeds 7101-7120, right before / after: breakfast 106 / 120 of 128, chemistry lab 121 / 120 of
// 121, supermarket 303 / 302 of 304. (Repeating the box features 10 times, to weigh more in the
// forest's draws, took 6 bottles for cans and 15 detergent bottles for cereal boxes, whose
// hypotheses on the shelves are partial views with boxes unlike their whole ones.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "annotators/experts/classifier.h"
#include "annotators/experts/classifier_model.h"
#include "engine/cas/annotations.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

using testing::MajorityLabel;
using testing::TruthOf;

bool KnownClass(const std::string& class_name) {
  static const auto* classes = [] {
    auto model =
        experts::TrainedClassifier::Load(ClassifierAnnotator::ModelsDir() + "/scenes-rf.yml");
    EXPECT_TRUE(model.ok()) << model.status();
    return new std::vector<std::string>(model.ok() ? model->classes() : std::vector<std::string>{});
  }();
  return std::find(classes->begin(), classes->end(), class_name) != classes->end();
}

PipelineSpec FlatObjectsThenClassifier() {
  PipelineSpec spec = testing::ContinuousPlus({"VfhDescriptor", "Classifier"});
  auto at = std::find_if(spec.steps.begin(), spec.steps.end(),
                         [](const StepSpec& s) { return s.annotator == "OrganizedClusters"; });
  EXPECT_NE(at, spec.steps.end());
  if (at != spec.steps.end()) spec.steps.insert(at + 1, StepSpec{"FlatObjects", {}});
  return spec;
}

TEST(CutleryClassification, TheKnifeIsAKnifeAndTheSpoonASpoonOnSeedsNeverTrainedOn) {
  const PipelineSpec spec = FlatObjectsThenClassifier();
  // confusion[true class][predicted class], over every hypothesis mostly of that object.
  std::map<std::string, std::map<std::string, int>> confusion;
  int seeds = 0;
  for (uint64_t seed = 7101; seed <= 7120; ++seed) {
    auto cas = testing::RunOnScene("breakfast", seed, spec);
    ASSERT_NE(cas, nullptr);
    ++seeds;
    for (const Hypothesis& h : cas->hypotheses()) {
      const GroundTruthObject* truth = TruthOf(*cas, MajorityLabel(*cas, h));
      if (truth == nullptr || (truth->class_name != "Knife" && truth->class_name != "Spoon")) {
        continue;
      }
      const auto* cls = h.Get<Classification>();
      ++confusion[truth->class_name][cls == nullptr ? "(none)" : cls->class_name];
    }
  }
  for (const auto& [truth, predicted] : confusion) {
    std::printf("breakfast seeds 7101-7120, true %s:", truth.c_str());
    for (const auto& [label, count] : predicted) std::printf(" %s %d", label.c_str(), count);
    std::printf("\n");
  }
  for (const char* cls : {"Knife", "Spoon"}) {
    SCOPED_TRACE(cls);
    int total = 0;
    for (const auto& [label, count] : confusion[cls]) total += count;
    EXPECT_EQ(total, seeds) << "one hypothesis of the " << cls << " on every seed";
    EXPECT_EQ(confusion[cls][cls], total) << "every " << cls << " hypothesis classified " << cls;
  }
}

// The hypotheses mostly of one ground-truth object of a class the model knows: right of all.
TEST(CutleryClassification, TheBoxCostsTheOtherScenesLittle) {
  const PipelineSpec spec = FlatObjectsThenClassifier();
  int right = 0, all = 0;
  for (const char* scene : {"breakfast", "chemistry-lab", "supermarket-shelf"}) {
    int scene_right = 0, scene_all = 0;
    for (uint64_t seed = 7101; seed <= 7110; ++seed) {
      auto cas = testing::RunOnScene(scene, seed, spec);
      ASSERT_NE(cas, nullptr);
      for (const Hypothesis& h : cas->hypotheses()) {
        const uint16_t label = MajorityLabel(*cas, h);
        const GroundTruthObject* truth = TruthOf(*cas, label);
        if (truth == nullptr || !KnownClass(truth->class_name)) continue;
        const auto on_it = std::count_if(h.pixels().begin(), h.pixels().end(), [&](int32_t i) {
          return cas->frame().ground_truth->labels.data()[i] == label;
        });
        if (on_it < 0.8 * static_cast<double>(h.pixels().size())) continue;
        const auto* cls = h.Get<Classification>();
        ++scene_all;
        scene_right += cls != nullptr && cls->class_name == truth->class_name;
      }
    }
    std::printf("%s seeds 7101-7110: %d of %d right\n", scene, scene_right, scene_all);
    EXPECT_GT(scene_all, 20) << scene;
    right += scene_right, all += scene_all;
  }
  EXPECT_GE(right, 0.95 * all) << right << " of " << all;
}

}  // namespace
}  // namespace sherlock
