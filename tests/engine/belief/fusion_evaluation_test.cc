#include "engine/belief/fusion_evaluation.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace sherlock {
namespace {

TEST(TrueWordOf, MapsAnnotationTypesToGroundTruthFields) {
  GroundTruthObject truth;
  truth.color = "red";
  truth.shape = "round";
  truth.size = "small";
  truth.class_name = "Cup";
  EXPECT_EQ(TrueWordOf(truth, "SemanticColor"), "red");
  EXPECT_EQ(TrueWordOf(truth, "Shape"), "round");
  EXPECT_EQ(TrueWordOf(truth, "SemanticSize"), "small");
  EXPECT_EQ(TrueWordOf(truth, "Classification"), "Cup");
  EXPECT_EQ(TrueWordOf(truth, "Location"), "");
  truth.class_name = "object";  // a dataset that does not say
  EXPECT_EQ(TrueWordOf(truth, "Classification"), "");
}

// Votes of experts with known accuracies about objects seen in several frames; errors are
// independent and uniform over the other words.
class SimulatedExperts {
 public:
  explicit SimulatedExperts(uint32_t seed) : rng_(seed) {}
  // One scene: `objects` objects, each seen in `frames` frames by every expert.
  std::vector<std::vector<LabelledVotes>> Scene(int objects, int frames) {
    truths_.clear();
    truths_.reserve(objects);
    std::uniform_int_distribution<int> word(0, kWords.size() - 1);
    for (int i = 0; i < objects; ++i) {
      GroundTruthObject truth;
      truth.label = static_cast<uint16_t>(i + 1);
      truth.color = kWords[word(rng_)];
      truths_.push_back(truth);
    }
    std::vector<std::vector<LabelledVotes>> out(frames);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (auto& frame : out) {
      for (const GroundTruthObject& truth : truths_) {
        LabelledVotes votes{truth.label, &truth, {}};
        for (const auto& [source, accuracy] : kExperts) {
          std::string said = truth.color;
          if (unit(rng_) > accuracy) {
            while (said == truth.color) said = kWords[word(rng_)];
          }
          votes.votes.push_back({"SemanticColor", source, said, 1.0});
        }
        frame.push_back(votes);
      }
    }
    return out;
  }

 private:
  static constexpr std::array<const char*, 4> kWords = {"red", "green", "blue", "yellow"};
  static constexpr std::array<std::pair<const char*, double>, 3> kExperts = {
      {{"Good", 0.8}, {"Fair", 0.7}, {"Poor", 0.6}}};
  std::mt19937 rng_;
  std::vector<GroundTruthObject> truths_;
};

TEST(FusionScorer, FusedValueBeatsTheBestSingleExpertOnUnseenScenes) {
  ExpertReliabilities reliabilities;
  SimulatedExperts learning(1);
  for (int scene = 0; scene < 20; ++scene) {
    for (const auto& frame : learning.Scene(20, 3)) LearnFrom(frame, &reliabilities);
  }
  EXPECT_NEAR(reliabilities.Accuracy("SemanticColor", "Good"), 0.8, 0.03);
  EXPECT_NEAR(reliabilities.Accuracy("SemanticColor", "Poor"), 0.6, 0.03);

  FusionScorer scorer(reliabilities);
  SimulatedExperts held_out(2);
  for (int scene = 0; scene < 20; ++scene) {
    for (const auto& frame : held_out.Scene(20, 3)) scorer.Add(frame);
    scorer.EndScene();
  }
  const TypeScore& color = scorer.scores().at("SemanticColor");
  EXPECT_EQ(color.fused_per_observation.total, 20 * 20 * 3);
  EXPECT_EQ(color.fused_per_object.total, 20 * 20);
  const double best_observation = color.single_per_observation.at("Good").accuracy();
  const double best_object = color.single_per_object.at("Good").accuracy();
  // Three independent experts out-vote the best one, within one frame and more over frames.
  EXPECT_GT(color.fused_per_observation.accuracy(), best_observation + 0.02);
  EXPECT_GT(color.fused_per_object.accuracy(), best_object + 0.02);
  EXPECT_GT(color.fused_per_object.accuracy(), color.fused_per_observation.accuracy());
  const std::string table = FormatFusionScores(scorer.scores());
  EXPECT_NE(table.find("SemanticColor    fused"), std::string::npos) << table;
}

TEST(LoadConfiguredReliabilities, ResolvesAgainstTheConfigFolderAndNamesABadFile) {
  const std::string dir = testing::TempDir();
  {
    std::ofstream(dir + "/good.yaml") << "SemanticColor:\n  Color:\n    red: {red: 9, blue: 1}\n";
    std::ofstream(dir + "/bad.yaml") << "SemanticColor: [1, 2\n";
  }
  auto good = LoadConfiguredReliabilities("good.yaml", dir);
  ASSERT_TRUE(good.ok()) << good.status();
  EXPECT_DOUBLE_EQ(good->Accuracy("SemanticColor", "Color"), 0.9);
  auto none = LoadConfiguredReliabilities("", dir);
  ASSERT_TRUE(none.ok());
  EXPECT_DOUBLE_EQ(none->Accuracy("SemanticColor", "Color"), 0.7);
  auto missing = LoadConfiguredReliabilities("missing.yaml", dir);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().ToString().find(dir + "/missing.yaml"), std::string::npos)
      << missing.status();
  EXPECT_NE(missing.status().ToString().find("belief.reliabilities_file"), std::string::npos);
  auto bad = LoadConfiguredReliabilities(dir + "/bad.yaml", "/elsewhere");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().ToString().find(dir + "/bad.yaml"), std::string::npos) << bad.status();
}

}  // namespace
}  // namespace sherlock
