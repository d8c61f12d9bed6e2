// The planner adds the descriptor, classifier and model-alignment experts only when a query
// needs them (their capability classes in kb/ontologies/expert_knowledge.ttl): :class plans the
// Classifier with the VFH it reads, :vfh, :keypoints (ORB) and :sift their descriptors, :pose of an
// artifact the ICP alignment; detect queries the continuous pipeline answers plan none of them.

#include <gtest/gtest.h>

#include <algorithm>

#include "annotators/register.h"
#include "engine/query/parser.h"
#include "kb/planning/planner.h"

namespace sherlock::kb {
namespace {

using Names = std::vector<std::string>;
const Names kExperts = {"VfhDescriptor", "OrbKeypoints", "SiftKeypoints", "Classifier",
                        "ModelAlignment"};

const KnowledgeBase& Kb() {
  static const KnowledgeBase* kb = [] {
    auto loaded = KnowledgeBase::Load(&BuiltinRegistry());
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    return new KnowledgeBase(std::move(loaded).value());
  }();
  return *kb;
}

// The experts of kExperts in the plan of `text`, in plan order; the object #o-1 is of `cls`.
Result<Names> ExpertsFor(const std::string& text, const std::string& cls = "") {
  auto q = query::Parse(text);
  if (!q.ok()) return q.status();
  auto robot = LoadRobotDescription(SHERLOCK_SOURCE_DIR "/config/robots/pr2.yaml");
  if (!robot.ok()) return robot.status();
  auto continuous = LoadPipelineSpec(SHERLOCK_SOURCE_DIR "/config/pipelines/continuous.yaml");
  if (!continuous.ok()) return continuous.status();
  CandidateObject object;
  object.id = "o-1";
  object.class_name = cls;
  const VectorBelievedObjects beliefs(cls.empty() ? std::vector<CandidateObject>{}
                                                  : std::vector<CandidateObject>{object});
  Planner planner(BuiltinRegistry(), Kb(), *robot);
  auto plan = planner.PlanQuery(*q, *continuous, &beliefs);
  if (!plan.ok()) return plan.status();
  Names out;
  for (const std::string& name : plan->AnnotatorNames()) {
    if (std::find(kExperts.begin(), kExperts.end(), name) != kExperts.end()) out.push_back(name);
  }
  return out;
}

TEST(DescriptorPlanning, ClassPlansTheClassifierAfterTheVfhItReads) {
  auto names = ExpertsFor("(inspect #o-1 :class)", "CerealBox");
  ASSERT_TRUE(names.ok()) << names.status();
  EXPECT_EQ(*names, (Names{"VfhDescriptor", "Classifier"}));
}

TEST(DescriptorPlanning, DescriptorsWhenAskedFor) {
  auto vfh = ExpertsFor("(inspect #o-1 :vfh)", "Cup");
  ASSERT_TRUE(vfh.ok()) << vfh.status();
  EXPECT_EQ(*vfh, Names{"VfhDescriptor"});
  auto orb = ExpertsFor("(inspect #o-1 :keypoints)", "Cup");
  ASSERT_TRUE(orb.ok()) << orb.status();
  EXPECT_EQ(*orb, Names{"OrbKeypoints"});
  // SIFT (dearer) only when asked for by name; both when both are.
  auto sift = ExpertsFor("(inspect #o-1 :sift)", "Cup");
  ASSERT_TRUE(sift.ok()) << sift.status();
  EXPECT_EQ(*sift, Names{"SiftKeypoints"});
  auto both = ExpertsFor("(inspect #o-1 :keypoints :sift)", "Cup");
  ASSERT_TRUE(both.ok()) << both.status();
  EXPECT_EQ(*both, (Names{"OrbKeypoints", "SiftKeypoints"}));
}

TEST(DescriptorPlanning, PoseOfAnArtifactPlansTheModelAlignment) {
  auto box = ExpertsFor("(inspect #o-1 :pose)", "CerealBox");
  ASSERT_TRUE(box.ok()) << box.status();
  EXPECT_EQ(*box, Names{"ModelAlignment"});
  // Fruit is no artifact: it keeps the pose of its bounding box.
  auto fruit = ExpertsFor("(inspect #o-1 :pose)", "Fruit");
  ASSERT_TRUE(fruit.ok()) << fruit.status();
  EXPECT_EQ(*fruit, Names{});
}

TEST(DescriptorPlanning, DetectQueriesOfTheContinuousPipelinePlanNone) {
  for (const char* q : {"(detect (an object (color red)))", "(detect (an object (shape box)))",
                        "(detect (an object (size small) (color green)))", "(detect (a Cup))"}) {
    auto names = ExpertsFor(q);
    ASSERT_TRUE(names.ok()) << q << ": " << names.status();
    EXPECT_EQ(*names, Names{}) << q;
  }
}

}  // namespace
}  // namespace sherlock::kb
