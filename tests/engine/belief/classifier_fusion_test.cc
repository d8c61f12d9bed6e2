// A classifier's Classification votes carry its confidence (the model's probability); the belief
// state's fusion weighs them by it and merges them with the other experts' class evidence, with
// no reliability table learned for the classifier (issue 9: classifiers plug in without changes).

#include <gtest/gtest.h>

#include <cmath>

#include "engine/belief/belief_state.h"
#include "engine/belief/expert_reliability.h"

namespace sherlock {
namespace {

constexpr int64_t kSecond = 1'000'000'000;

ExpertVote Vote(const std::string& source, const std::string& cls, double confidence) {
  return {"Classification", source, cls, confidence};
}

TEST(ClassifierFusion, AConfidentVoteOutweighsUnsureOnes) {
  // Unsure twice that it is a bowl, sure once that it is a cup: counted alike, the bowl won 2:1.
  const ExpertReliabilities reliabilities;
  FusedAttribute cls;
  reliabilities.Accumulate(Vote("Classifier", "Bowl", 0.3), &cls);
  reliabilities.Accumulate(Vote("Classifier", "Bowl", 0.3), &cls);
  reliabilities.Accumulate(Vote("Classifier", "Cup", 0.95), &cls);
  EXPECT_EQ(cls.value, "Cup");
  EXPECT_GT(cls.confidence, 0.5);
  EXPECT_LT(cls.confidence, 0.9);  // the bowl votes still count a little
}

TEST(ClassifierFusion, MergesWithAnotherExpertsClassEvidence) {
  // HandleDetector (no table either) says Handle at 0.6; the classifier Cup at 0.9, then at 0.2.
  const ExpertReliabilities reliabilities;
  FusedAttribute cls;
  reliabilities.Accumulate(Vote("HandleDetector", "Handle", 0.6), &cls);
  reliabilities.Accumulate(Vote("Classifier", "Cup", 0.9), &cls);
  EXPECT_EQ(cls.value, "Cup");
  const double sure = cls.confidence;
  reliabilities.Accumulate(Vote("Classifier", "Cup", 0.2), &cls);
  EXPECT_EQ(cls.value, "Cup");
  EXPECT_GT(cls.confidence, sure);  // agreeing evidence, however weak, adds
  EXPECT_EQ(cls.log_evidence.count("Handle"), 1u);
}

TEST(ClassifierFusion, ConfidenceOneWeighsAsTheDefaultAccuracyAndZeroNotAtAll) {
  const ExpertReliabilities reliabilities(0.7);
  EXPECT_DOUBLE_EQ(reliabilities.VoteLogLikelihood(Vote("Classifier", "Cup", 1.0), "Cup"),
                   reliabilities.LogLikelihood("Classification", "Classifier", "Cup", "Cup"));
  EXPECT_DOUBLE_EQ(reliabilities.VoteLogLikelihood(Vote("Classifier", "Cup", 1.0), "Bowl"),
                   reliabilities.LogLikelihood("Classification", "Classifier", "Cup", "Bowl"));
  EXPECT_DOUBLE_EQ(reliabilities.VoteLogLikelihood(Vote("Classifier", "Cup", 0.0), "Cup"),
                   reliabilities.VoteLogLikelihood(Vote("Classifier", "Cup", 0.0), "Bowl"));
  EXPECT_NEAR(reliabilities.VoteLogLikelihood(Vote("Classifier", "Cup", 0.5), "Cup"),
              std::log(0.5 * 0.7 + 0.5 * 0.5), 1e-12);
}

TEST(ClassifierFusion, ALearnedTableIsNotWeightedAgain) {
  ExpertReliabilities reliabilities;
  for (int i = 0; i < 8; ++i) reliabilities.Learn("Classification", "Classifier", "Cup", "Cup");
  reliabilities.Learn("Classification", "Classifier", "Bowl", "Cup");
  EXPECT_TRUE(reliabilities.Learned("Classification", "Classifier"));
  EXPECT_FALSE(reliabilities.Learned("Classification", "HandleDetector"));
  EXPECT_DOUBLE_EQ(reliabilities.VoteLogLikelihood(Vote("Classifier", "Cup", 0.3), "Cup"),
                   reliabilities.LogLikelihood("Classification", "Classifier", "Cup", "Cup"));
}

// Through the belief state: the fused class of an object seen over frames.
TEST(ClassifierFusion, TheBeliefStatesClassIsTheConfidenceWeightedOne) {
  auto opened = BeliefState::Open(BeliefStateOptions{});
  ASSERT_TRUE(opened.ok()) << opened.status();
  BeliefState& state = **opened;
  CameraView view;
  const std::pair<const char*, double> said[] = {
      {"Bowl", 0.3}, {"Cup", 0.9}, {"Bowl", 0.3}, {"Bowl", 0.35}, {"Cup", 0.9}};
  int frame = 0;
  for (const auto& [cls, confidence] : said) {
    Observation obs;
    obs.hypothesis_id = 0;
    obs.position_W = Eigen::Vector3d(0, 0, 1);
    obs.extent_m = Eigen::Vector3d::Constant(0.08);
    obs.histogram.assign(kFallbackHistogramBins, 1.0 / kFallbackHistogramBins);
    obs.votes.push_back(Vote("Classifier", cls, confidence));
    view.stamp_ns = ++frame * kSecond;
    state.Integrate({obs}, view);
  }
  const auto snapshot = state.Snapshot();
  ASSERT_EQ(snapshot->Confirmed().size(), 1u);
  EXPECT_EQ(snapshot->Confirmed().front()->class_name(), "Cup");
}

}  // namespace
}  // namespace sherlock
