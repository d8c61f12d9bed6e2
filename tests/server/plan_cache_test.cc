// PlanCache: a repeated query is not planned again, a changed query or belief context is, the
// bound holds with least-recently-used eviction, and refusals are kept like plans. The
// concurrent use by query workers is in tests/hardening/concurrency_test.cc (the TSan stage).

#include "server/daemon/plan_cache.h"

#include <gtest/gtest.h>

#include "annotators/register.h"
#include "engine/query/parser.h"
#include "kb/planning/planner.h"

namespace sherlock {
namespace {

// A plan that names its key in its notes, so that what came back can be told apart.
Result<kb::Plan> PlanNamed(const std::string& name) {
  kb::Plan plan;
  plan.notes.push_back(name);
  return plan;
}

TEST(PlanCache, ARepeatedKeyIsPlannedOnceAndAnotherKeyAgain) {
  PlanCache cache(8);
  int planned = 0;
  auto plan_a = [&] {
    ++planned;
    return PlanNamed("a");
  };
  const PlanCache::Entry first = cache.GetOrPlan("a", plan_a);
  const PlanCache::Entry again = cache.GetOrPlan("a", plan_a);
  EXPECT_EQ(planned, 1);
  EXPECT_EQ(first, again);  // the same stored plan, not a copy
  ASSERT_TRUE(again->ok());
  EXPECT_EQ((*again)->notes, std::vector<std::string>{"a"});
  const PlanCache::Entry other = cache.GetOrPlan("b", [&] {
    ++planned;
    return PlanNamed("b");
  });
  EXPECT_EQ(planned, 2);
  EXPECT_EQ((*other)->notes, std::vector<std::string>{"b"});
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.misses(), 2u);
}

TEST(PlanCache, TheBoundHoldsAndTheLeastRecentlyUsedGoes) {
  PlanCache cache(3);
  int planned = 0;
  auto get = [&](const std::string& key) {
    return cache.GetOrPlan(key, [&] {
      ++planned;
      return PlanNamed(key);
    });
  };
  get("a");
  get("b");
  get("c");
  get("a");  // a is now the most recently used: b goes when d comes
  get("d");
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(planned, 4);
  get("a");
  get("c");
  get("d");
  EXPECT_EQ(planned, 4) << "a, c and d should have stayed";
  get("b");
  EXPECT_EQ(planned, 5) << "b should have gone";
  for (int i = 0; i < 100; ++i) get("k" + std::to_string(i));
  EXPECT_EQ(cache.size(), 3u);
  cache.Clear();
  EXPECT_EQ(cache.size(), 0u);
  get("d");
  EXPECT_EQ(planned, 106);
}

// queries.plan_cache: 0 turns the cache off (every query planned, as before the cache).
TEST(PlanCache, ACapacityOfZeroPlansEveryLookup) {
  PlanCache cache(0);
  int planned = 0;
  for (int i = 0; i < 3; ++i) {
    const PlanCache::Entry plan = cache.GetOrPlan("a", [&] {
      ++planned;
      return PlanNamed("a");
    });
    ASSERT_TRUE(plan->ok());
    EXPECT_EQ((*plan)->notes, std::vector<std::string>{"a"});
  }
  EXPECT_EQ(planned, 3);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.hits(), 0u);
}

TEST(PlanCache, ARefusalIsKeptLikeAPlan) {
  PlanCache cache;
  int planned = 0;
  auto refuse = [&]() -> Result<kb::Plan> {
    ++planned;
    return FailedPrecondition("the robot has no depth camera");
  };
  cache.GetOrPlan("x", refuse);
  const PlanCache::Entry again = cache.GetOrPlan("x", refuse);
  EXPECT_EQ(planned, 1);
  ASSERT_FALSE(again->ok());
  EXPECT_EQ(again->status().message(), "the robot has no depth camera");
}

// The keys the daemon makes (PerceptionHandler::PlanOf): the same text and belief context hit;
// a believed tube rack appearing misses, and its plan restricts the clusters to the rack.
TEST(PlanCache, ABeliefThePlanReadsMissesWithTheRealPlanner) {
  auto kb = kb::KnowledgeBase::Load(&BuiltinRegistry());
  ASSERT_TRUE(kb.ok()) << kb.status();
  auto robot = LoadRobotDescription(SHERLOCK_SOURCE_DIR "/config/robots/pr2.yaml");
  ASSERT_TRUE(robot.ok()) << robot.status();
  const kb::Planner planner(BuiltinRegistry(), *kb, *robot);
  const PipelineSpec continuous{"empty", {}};
  const std::string text = "(detect (a centrifuge-tube))";
  auto query = query::Parse(text);
  ASSERT_TRUE(query.ok());
  PlanCache cache;
  int planned = 0;
  auto plan_with = [&](const std::vector<kb::CandidateObject>& believed) {
    const std::string key = PlanCache::Key(text, kb::Planner::BeliefKey(*query, believed));
    return cache.GetOrPlan(key, [&] {
      ++planned;
      const kb::VectorBelievedObjects beliefs(believed);
      return planner.PlanQuery(*query, continuous, &beliefs);
    });
  };
  kb::CandidateObject rack;
  rack.id = "rack-1";
  rack.class_name = "TubeRack";
  const auto bare = plan_with({});
  plan_with({});
  EXPECT_EQ(planned, 1);
  const auto racked = plan_with({rack});
  EXPECT_EQ(planned, 2);
  ASSERT_TRUE(bare->ok() && racked->ok()) << bare->status() << racked->status();
  auto regions_of_clusters = [](const kb::Plan& plan) {
    for (const kb::PlannedStep& step : plan.steps) {
      if (step.annotator == "OrganizedClusters") return step.regions.size();
    }
    ADD_FAILURE() << "no OrganizedClusters in\n" << plan.Format();
    return size_t{0};
  };
  EXPECT_EQ(regions_of_clusters(**bare), 0u);
  EXPECT_EQ(regions_of_clusters(**racked), 1u);
  plan_with({rack});
  EXPECT_EQ(planned, 2);
}

}  // namespace
}  // namespace sherlock
