// LoopShare: when the query workers yield the CPU to a continuous loop made late by a flood of
// queries, and when they stop.
// That the policy keeps the loop's rate under a flood is shown by service_bench throughput (the
// loop's rate in Status, with and without the policy, in one run), not by a timed test.

#include "server/service/loop_share.h"

#include <gtest/gtest.h>

namespace sherlock {
namespace {

// Workers kept busy on average by a flood of queries, and by one client asking query after query.
constexpr double kFlood = 3.5;
constexpr double kOneClient = 0.9;
// Periods used by an iteration.
constexpr double kOnTime = 0.6;
constexpr double kOverran = 1.4;

// Periods on time without a flood: calm.
void Kept(LoopShare& share, int periods) {
  for (int i = 0; i < periods; ++i) share.ReportPeriod(kOnTime, kOneClient);
}

TEST(LoopShare, ALoopThatKeepsItsPeriodsIsNeverYieldedTo) {
  LoopShare share(3);
  Kept(share, 1000);
  for (int i = 0; i < 1000; ++i) share.ReportPeriod(kOnTime, kFlood);
  EXPECT_FALSE(share.yielding());
  EXPECT_EQ(share.engagements(), 0u);
}

TEST(LoopShare, ALoopLateWithoutAFloodIsNotYieldedTo) {
  LoopShare share(3);
  for (int i = 0; i < 100; ++i) share.ReportPeriod(kOverran, kOneClient);
  EXPECT_FALSE(share.yielding());
  EXPECT_EQ(share.engagements(), 0u);
}

TEST(LoopShare, TheBusyWorkersAreTheBusyTimeOverTheTimeSinceTheLastTake) {
  LoopShare share(3);
  const auto t0 = LoopShare::Clock::now();
  share.TakeBusyWorkers(t0);
  share.AddBusy(std::chrono::milliseconds(150));
  share.AddBusy(std::chrono::milliseconds(100));
  EXPECT_DOUBLE_EQ(share.TakeBusyWorkers(t0 + std::chrono::milliseconds(100)), 2.5);
  EXPECT_DOUBLE_EQ(share.TakeBusyWorkers(t0 + std::chrono::milliseconds(200)), 0.0);
}

TEST(LoopShare, TheFirstOverrunInAFloodMakesTheWorkersYield) {
  LoopShare share(3);
  Kept(share, 10);
  share.ReportPeriod(kOverran, kFlood);
  EXPECT_TRUE(share.yielding());
  EXPECT_EQ(share.engagements(), 1u);
}

TEST(LoopShare, YieldingEndsAfterTheCalmPeriodsInARow) {
  LoopShare share(3);
  share.ReportPeriod(kOverran, kFlood);
  Kept(share, 2);
  EXPECT_TRUE(share.yielding());
  Kept(share, 1);
  EXPECT_FALSE(share.yielding());
}

TEST(LoopShare, APeriodNearlyUsedUpInAFloodMakesTheWorkersYieldBeforeAnOverrun) {
  LoopShare share(3);
  share.ReportPeriod(0.85, kFlood);
  EXPECT_FALSE(share.yielding());
  share.ReportPeriod(0.95, kFlood);
  EXPECT_TRUE(share.yielding());
}

TEST(LoopShare, YieldingLastsAsLongAsTheFlood) {
  LoopShare share(3);
  share.ReportPeriod(kOverran, kFlood);
  for (int i = 0; i < 1000; ++i) share.ReportPeriod(kOnTime, kFlood);
  EXPECT_TRUE(share.yielding());
  Kept(share, 3);
  EXPECT_FALSE(share.yielding());
  EXPECT_EQ(share.engagements(), 1u);
}

TEST(LoopShare, AnOverrunWhileYieldingStartsTheCalmAgain) {
  LoopShare share(3);
  share.ReportPeriod(kOverran, kFlood);
  Kept(share, 2);
  share.ReportPeriod(kOverran, kFlood);
  Kept(share, 2);
  EXPECT_TRUE(share.yielding());
  Kept(share, 1);
  EXPECT_FALSE(share.yielding());
  EXPECT_EQ(share.engagements(), 1u);  // one yielding, however often the loop overran in it
}

TEST(LoopShare, AnOverrunSoonAfterAReleaseDoublesTheCalmNeeded) {
  LoopShare share(3);
  share.ReportPeriod(kOverran, kFlood);
  Kept(share, 3);
  ASSERT_FALSE(share.yielding());
  Kept(share, 2);
  share.ReportPeriod(kOverran, kFlood);  // 3 periods after the release: the flood lasts
  EXPECT_TRUE(share.yielding());
  EXPECT_EQ(share.calm_periods_needed(), 6);
  Kept(share, 5);
  EXPECT_TRUE(share.yielding());
  Kept(share, 1);
  EXPECT_FALSE(share.yielding());
  share.ReportPeriod(kOverran, kFlood);
  EXPECT_EQ(share.calm_periods_needed(), 12);
}

TEST(LoopShare, TheBackoffIsBounded) {
  LoopShare share(2);
  for (int i = 0; i < 20; ++i) {
    share.ReportPeriod(kOverran, kFlood);
    Kept(share, share.calm_periods_needed());
    ASSERT_FALSE(share.yielding());
  }
  EXPECT_EQ(share.calm_periods_needed(), 2 * LoopShare::kMaxBackoff);
}

TEST(LoopShare, AnOverrunLongAfterAReleaseNeedsTheBaseCalmAgain) {
  LoopShare share(3);
  share.ReportPeriod(kOverran, kFlood);
  Kept(share, 3);
  share.ReportPeriod(kOverran, kFlood);  // at once: doubled
  ASSERT_EQ(share.calm_periods_needed(), 6);
  Kept(share, 6);
  ASSERT_FALSE(share.yielding());
  Kept(share, 4);  // more than the base calm since the release: the flood is over
  share.ReportPeriod(kOverran, kFlood);
  EXPECT_EQ(share.calm_periods_needed(), 3);
}

TEST(LoopShare, AtLeastOneCalmPeriodIsNeeded) {
  LoopShare share(0);
  share.ReportPeriod(kOverran, kFlood);
  Kept(share, 1);
  EXPECT_FALSE(share.yielding());
}

}  // namespace
}  // namespace sherlock
