// A query flood: with a small queue, queries beyond it are answered "busy" at once (never
// dropped, never queued without bound), and the continuous loop keeps its rate meanwhile.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>

#include "../integration/daemon_process.h"
#include "engine/base/status.h"
#include "sherlock/client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::TestDomain;

TEST(FloodTest, AFullQueueAnswersBusyAndTheLoopKeepsItsRate) {
  char config[] = "/tmp/sherlockd-flood-XXXXXX";
  close(mkstemp(config));
  // 2 Hz: a rate the sanitizer builds hold with other tests beside this one.
  std::ofstream(config) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                           "pipeline: preprocessing\nrate_hz: 2\n"
                           "queries: {workers: 1, max_queued: 4}\n";
  const int domain = TestDomain();
  std::atomic<int> answered{0}, busy{0}, ok{0};  // outlive the client and its callbacks
  ChildProcess daemon(
      {BinaryPath("sherlockd"), "--config", config, "--domain", std::to_string(domain)});
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 30s;
  auto c = client::Client::Connect(options);
  ASSERT_TRUE(c.ok()) << c.error().message << daemon.Output();
  auto& client = *c.value();

  constexpr int kQueries = 300;
  const auto flood_start = std::chrono::steady_clock::now();
  // A flood for about 6 s: bursts of 10 queries every 200 ms. A burst at once overflows the
  // queue however fast the worker is (a steady 50 per second did not once the planned pipeline
  // ran only its experts: one worker kept up on a quiet machine).
  for (int i = 0; i < kQueries; ++i) {
    client.QueryAsync(
        "(detect (an object (color red)))", [](const client::ObjectAnswer&) {},
        [&](const client::QueryResult& r) {
          if (r.status_code == static_cast<int>(StatusCode::kResourceExhausted)) {
            ++busy;
            EXPECT_NE(r.status_message.find("busy"), std::string::npos) << r.status_message;
          } else if (r.status_code == 0) {
            ++ok;
          }
          ++answered;
        },
        30s);
    if (i % 10 == 9) std::this_thread::sleep_for(200ms);
  }
  auto during = client.ReadHealth(5s);
  ASSERT_TRUE(during.ok()) << during.error().message;
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (answered < kQueries && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(50ms);
  }
  std::printf(
      "flood: %d queries in %.1f s: %d answered, %d ok, %d busy; loop %.2f Hz (target "
      "%.1f), queue depth %d\n",
      kQueries,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - flood_start).count(),
      answered.load(), ok.load(), busy.load(), during.value().loop_rate_hz,
      during.value().target_rate_hz, static_cast<int>(during.value().queue_depth));
  EXPECT_EQ(answered.load(), kQueries) << "every query gets an answer, busy or not";
  EXPECT_GT(busy.load(), 0);
  EXPECT_GT(ok.load(), 0);
  EXPECT_LE(during.value().queue_depth, 4u);
  // The planned queries run perception on the query pool, on the same two cores as the loop:
  // the loop slows but is never starved (measured 1.58 Hz of 2 with six builds beside it).
  EXPECT_GE(during.value().loop_rate_hz, 0.7 * 2.0);
  EXPECT_LE(during.value().loop_rate_hz, 1.1 * 2.0);
  EXPECT_TRUE(daemon.running());
  unlink(config);
}

}  // namespace
}  // namespace sherlock
