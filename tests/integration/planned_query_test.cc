// A detect query the continuous pipeline cannot answer: the daemon's continuous pipeline is only
// the preprocessing (cloud and normals), and the query asks for flat things, so the planner adds
// the FlatObjects segmenter (image-space, for things too low for 3D clustering) and the footprint
// shape, and the daemon runs that pipeline on a copy of the latest Cas on its query
// pool. Meanwhile the loop keeps its rate, as the daemon's own Status reports it.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <thread>

#include "daemon_process.h"
#include "engine/base/status.h"
#include "sherlock/client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::TestDomain;

// 2 Hz: a rate the sanitizer builds hold too, with the other tests running beside this one.
constexpr double kRateHz = 2.0;
const char kQuery[] = "(detect (an object (shape flat)))";

std::string WriteConfig() {
  char path[] = "/tmp/sherlockd-planned-XXXXXX";
  const int fd = mkstemp(path);
  close(fd);
  std::ofstream(path) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                      << "pipeline: preprocessing\n"
                      << "rate_hz: " << kRateHz << "\n";
  return path;
}

TEST(PlannedQueryTest, FindsFlatThingsOnTheCounterWhileTheLoopKeepsItsRate) {
  const int domain = TestDomain();
  ChildProcess daemon(
      {BinaryPath("sherlockd"), "--config", WriteConfig(), "--domain", std::to_string(domain)});
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 20s;
  auto connected = client::Client::Connect(options);
  ASSERT_TRUE(connected.ok()) << connected.error().message << daemon.Output();
  client::Client& c = *connected.value();

  client::QueryResult first;
  for (int i = 0; i < 100; ++i) {
    first = c.Query(kQuery, 20s);
    if (first.status_code != static_cast<int>(StatusCode::kUnavailable)) break;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(first.ok()) << first.status_message;
  EXPECT_NE(first.status_message.find("planned pipeline"), std::string::npos)
      << first.status_message;
  // Ground truth of config/scenes/breakfast.yaml: flat things lie on the counter (centre (0, 0.3),
  // 1.4 x 0.6 m, top at 0.85 m). (The knife at (0.24, 0.22) is not always among them: FlatObjects
  // misses it on some frames and takes the bases of tall objects for flat things.)
  ASSERT_FALSE(first.objects.empty()) << first.status_message;
  for (const auto& o : first.objects) {
    EXPECT_EQ(o.Value("shape").value_or("?"), "flat") << o.id;
    ASSERT_TRUE(o.pose_world.has_value()) << o.id;
    EXPECT_LE(std::abs(o.pose_world->x), 0.7) << o.id;
    EXPECT_NEAR(o.pose_world->y, 0.3, 0.3) << o.id;
    EXPECT_NEAR(o.pose_world->z, 0.87, 0.03) << o.id;
  }

  // Planned queries back to back for longer than the 3 s the loop rate is measured over.
  std::atomic<bool> stop{false};
  std::atomic<int> answered{0}, planned{0};
  std::thread asker([&] {
    while (!stop) {
      const auto r = c.Query(kQuery, 20s);
      ++answered;
      if (r.ok() && r.status_message.find("planned pipeline") != std::string::npos) ++planned;
    }
  });
  std::this_thread::sleep_for(4500ms);
  auto health = c.ReadHealth(5s);
  stop = true;
  asker.join();
  ASSERT_TRUE(health.ok()) << health.error().message;
  EXPECT_GT(planned.load(), 0);
  EXPECT_EQ(planned.load(), answered.load());
  EXPECT_EQ(health.value().target_rate_hz, kRateHz);
  EXPECT_GE(health.value().loop_rate_hz, 0.95 * kRateHz)
      << "frames skipped: " << health.value().frames_skipped;
}

}  // namespace
}  // namespace sherlock
