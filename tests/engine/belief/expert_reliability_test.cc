#include "engine/belief/expert_reliability.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

namespace sherlock {
namespace {

const std::vector<std::string> kWords = {"red", "green", "blue", "white"};

// An expert that says the truth with probability `accuracy`, else a fixed confusion.
std::string Say(const std::string& truth, double accuracy, int confusion, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  if (u(rng) < accuracy) return truth;
  const auto it = std::find(kWords.begin(), kWords.end(), truth);
  return kWords[(it - kWords.begin() + confusion) % kWords.size()];
}

TEST(ExpertReliabilities, LearnedAccuracyMatchesTheExpert) {
  ExpertReliabilities r;
  std::mt19937 rng(11);
  for (int i = 0; i < 2000; ++i) {
    const std::string truth = kWords[i % 4];
    r.Learn("SemanticColor", "good", Say(truth, 0.9, 1, rng), truth);
  }
  EXPECT_NEAR(r.Accuracy("SemanticColor", "good"), 0.9, 0.02);
  EXPECT_DOUBLE_EQ(r.Accuracy("SemanticColor", "unknown"), 0.7);
  EXPECT_EQ(r.Domain("SemanticColor"), (std::vector<std::string>{"blue", "green", "red", "white"}));
}

TEST(ExpertReliabilities, FusionBeatsTheBestSingleExpertOnHeldOutData) {
  ExpertReliabilities r;
  std::mt19937 rng(5);
  const double accuracy[3] = {0.75, 0.7, 0.65};
  for (int i = 0; i < 3000; ++i) {
    const std::string truth = kWords[i % 4];
    for (int e = 0; e < 3; ++e) {
      r.Learn("SemanticColor", "e" + std::to_string(e), Say(truth, accuracy[e], e + 1, rng), truth);
    }
  }
  int right[3] = {0, 0, 0}, fused_right = 0;
  const int trials = 2000;
  for (int i = 0; i < trials; ++i) {
    const std::string truth = kWords[(i * 7) % 4];
    FusedAttribute fused;
    for (int e = 0; e < 3; ++e) {
      const std::string said = Say(truth, accuracy[e], e + 1, rng);
      right[e] += said == truth;
      r.Accumulate({"SemanticColor", "e" + std::to_string(e), said, 1.0}, &fused);
    }
    fused_right += fused.value == truth;
    EXPECT_GT(fused.confidence, 0.0);
    EXPECT_LE(fused.confidence, 1.0);
  }
  const int best = std::max({right[0], right[1], right[2]});
  EXPECT_GT(fused_right, best) << "fused " << fused_right << " best " << best;
}

TEST(ExpertReliabilities, FusesAcrossFramesForOneObject) {
  ExpertReliabilities r(0.6);
  FusedAttribute fused;
  r.Accumulate({"Shape", "a", "round", 1.0}, &fused);
  r.Accumulate({"Shape", "a", "box", 1.0}, &fused);
  r.Accumulate({"Shape", "a", "round", 1.0}, &fused);
  EXPECT_EQ(fused.value, "round");
  EXPECT_GT(fused.confidence, 0.5);
}

TEST(ExpertReliabilities, SavesAndLoads) {
  ExpertReliabilities r;
  r.Learn("Shape", "x", "box", "box");
  r.Learn("Shape", "x", "round", "box");
  const std::string path = testing::TempDir() + "/reliabilities.yaml";
  ASSERT_TRUE(r.Save(path).ok());
  auto loaded = ExpertReliabilities::Load(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_DOUBLE_EQ(loaded->Accuracy("Shape", "x"), 0.5);
  EXPECT_DOUBLE_EQ(loaded->LogLikelihood("Shape", "x", "box", "box"),
                   r.LogLikelihood("Shape", "x", "box", "box"));
  EXPECT_EQ(ExpertReliabilities::Load(path + ".missing").status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace sherlock
