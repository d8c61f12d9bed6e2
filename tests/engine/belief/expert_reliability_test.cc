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

// Two experts that err in opposite directions, as Shape and FootprintShape do: A calls a quarter
// of the round objects "box" and never a box "round"; B calls a fifth of the boxes "round" and
// never a round object "box"; boxes are twice as common. When they disagree the likelihoods are
// nearly even and only the prior tells that a box is likelier: without it fusion was worse per
// observation than A alone.
TEST(ExpertReliabilities, OppositeErrorsAreDecidedByThePriorNotAgainstIt) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  auto truth_of = [&] { return u(rng) < 2.0 / 3.0 ? std::string("box") : std::string("round"); };
  auto a_says = [&](const std::string& t) { return t == "round" && u(rng) < 0.25 ? "box" : t; };
  auto b_says = [&](const std::string& t) { return t == "box" && u(rng) < 0.22 ? "round" : t; };
  ExpertReliabilities r;
  for (int i = 0; i < 3000; ++i) {
    const std::string t = truth_of();
    r.Learn("Shape", "A", a_says(t), t);
    r.Learn("Shape", "B", b_says(t), t);
  }
  EXPECT_GT(r.LogPrior("Shape", "box"), r.LogPrior("Shape", "round"));
  int a_right = 0, b_right = 0, fused_right = 0;
  for (int i = 0; i < 2000; ++i) {
    const std::string t = truth_of();
    const std::string a = a_says(t), b = b_says(t);
    FusedAttribute fused;
    r.Accumulate({"Shape", "A", a, 1.0}, &fused);
    r.Accumulate({"Shape", "B", b, 1.0}, &fused);
    a_right += a == t;
    b_right += b == t;
    fused_right += fused.value == t;
  }
  EXPECT_GE(fused_right, std::max(a_right, b_right))
      << "fused " << fused_right << ", A " << a_right << ", B " << b_right;
}

// A word the learning data never had as a truth (no white object in the synthetic episodes) has a
// neutral prior: an expert saying it can still be believed.
TEST(ExpertReliabilities, AWordNeverLearnedIsNotRuledOutByThePrior) {
  ExpertReliabilities r;
  for (int i = 0; i < 500; ++i) r.Learn("SemanticColor", "Color", "red", "red");
  for (int i = 0; i < 100; ++i) r.Learn("SemanticColor", "Color", "blue", "blue");
  EXPECT_DOUBLE_EQ(r.LogPrior("SemanticColor", "white"), 0.0);
  FusedAttribute fused;
  r.Accumulate({"SemanticColor", "Color", "white", 1.0}, &fused);
  EXPECT_EQ(fused.value, "white");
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
