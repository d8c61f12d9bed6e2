// The Status topic end to end in one process: what the daemon reports is what a client reads.

#include "server/service/health_publisher.h"

#include <gtest/gtest.h>

#include "server/service/query_service.h"
#include "sherlock/client.h"
#include "tests/server/in_process_dds.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;

uint32_t TestDomain() { return testing::TestDomainIn(225, 5); }

using testing::NoQueries;

HealthReport Report(bool yielding, uint64_t engagements) {
  HealthReport r;
  r.loop_rate_hz = 9.5;
  r.target_rate_hz = 10;
  r.frames_skipped = 7;
  r.queue_depth = 3;
  r.source_state = "scene breakfast";
  r.latest_frame_age_s = 0.05;
  r.median_ms = {{"OrganizedClusters", 4.25}};
  r.frames_incomplete = 2;
  r.disabled_annotators = {"SlowExpert"};
  r.queries_yield_to_loop = yielding;
  r.loop_share_engagements = engagements;
  return r;
}

client::Health Read(const HealthReport& report) {
  NoQueries handler;
  QueryServiceOptions options;
  options.domain_id = TestDomain();
  auto service = QueryService::Create(options, &handler);
  EXPECT_TRUE(service.ok()) << service.status();
  auto publisher =
      HealthPublisher::Create(service.value()->participant(), [report] { return report; });
  EXPECT_TRUE(publisher.ok()) << publisher.status();
  client::ClientOptions co;
  co.domain_id = TestDomain();
  co.discovery_timeout = 10s;
  auto c = client::Client::Connect(co);
  EXPECT_TRUE(c.ok()) << c.error().message;
  if (!c.ok()) return {};
  auto h = c.value()->ReadHealth(5s);
  EXPECT_TRUE(h.ok()) << h.error().message;
  return h.ok() ? h.value() : client::Health{};
}

TEST(HealthPublisher, EveryFieldOfTheReportReachesTheClient) {
  const client::Health h = Read(Report(false, 0));
  EXPECT_DOUBLE_EQ(h.loop_rate_hz, 9.5);
  EXPECT_DOUBLE_EQ(h.target_rate_hz, 10);
  EXPECT_EQ(h.frames_skipped, 7u);
  EXPECT_EQ(h.queue_depth, 3u);
  EXPECT_EQ(h.source_state, "scene breakfast");
  EXPECT_DOUBLE_EQ(h.latest_frame_age_s, 0.05);
  ASSERT_EQ(h.annotator_median_ms.size(), 1u);
  EXPECT_EQ(h.annotator_median_ms[0].first, "OrganizedClusters");
  EXPECT_DOUBLE_EQ(h.annotator_median_ms[0].second, 4.25);
  EXPECT_EQ(h.frames_incomplete, 2u);
  EXPECT_EQ(h.disabled_annotators, std::vector<std::string>{"SlowExpert"});
  EXPECT_FALSE(h.queries_yield_to_loop);
  EXPECT_EQ(h.loop_share_engagements, 0u);
}

TEST(HealthPublisher, StatusSaysWhenTheQueriesYieldToTheLoop) {
  const client::Health h = Read(Report(true, 4));
  EXPECT_TRUE(h.queries_yield_to_loop);
  EXPECT_EQ(h.loop_share_engagements, 4u);
}

}  // namespace
}  // namespace sherlock
