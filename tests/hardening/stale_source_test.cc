// The sensor stalls: sherlockd keeps answering from its belief state, and every answer says it
// is stale (the age of the latest analysed frame and the source's state), through the client
// library, the CLI and Status; once frames come again the answers are fresh again.

#include <gtest/gtest.h>

#include <cstdlib>
#include <set>
#include <thread>

#include "../integration/camera_frames.h"
#include "../integration/daemon_process.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"
#include "sherlock/client.h"
#include "sherlock/frame_publisher.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::TestDomain;
using testing::TimeScale;

TEST(StaleSourceTest, AnswersFromTheBeliefStateSayTheyAreStaleOnceTheSensorStops) {
  const int domain = TestDomain();
  // 2 Hz: stale after max(2 s, four periods) = 2 s without a frame. The long annotator budget
  // lets a sanitized daemon's slower annotators finish (they would be stopped, then disabled).
  ChildProcess daemon(
      {BinaryPath("sherlockd"), "--config",
       testing::WriteConfig("source: {type: dds}\nrate_hz: 2\nannotator_timeout_ms: 3000\n"),
       "--domain", std::to_string(domain)});
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 30s;
  auto publisher = client::FramePublisher::Create(options);  // first: it configures the domain
  ASSERT_TRUE(publisher.ok()) << publisher.error().message;
  auto connected = client::Client::Connect(options);
  ASSERT_TRUE(connected.ok()) << connected.error().message << daemon.Output();
  client::Client& c = *connected.value();
  ASSERT_TRUE(publisher.value()->WaitForSubscriber(30s)) << daemon.Output();

  // Before any frame: nothing to answer from, and said so.
  const auto before = c.Query("(detect (an object))", 10s);
  EXPECT_TRUE(before.stale) << before.status_message;
  EXPECT_LT(before.frame_age_s, 0);

  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource episode(*scene);
  // Two rendered views, alternated: one frame sent again and again is an unchanged static scene,
  // which the belief state skips, so its objects would never be confirmed.
  std::vector<client::CameraFrame> frames;
  for (int i = 0; i < 2; ++i) {
    auto rendered = episode.Next();
    ASSERT_TRUE(rendered.ok()) << rendered.status();
    frames.push_back(testing::ToCameraFrame(**rendered));
  }
  int sent_count = 0;
  auto send = [&] {
    client::CameraFrame& frame = frames[sent_count++ % 2];
    frame.stamp_ns = testing::WallClockNs();
    auto sent = publisher.value()->Publish(frame);
    ASSERT_TRUE(sent.ok()) << sent.error().message;
  };

  // The camera sends at 4 Hz until the belief state holds objects, the same ones in two answers
  // a second apart: a sanitized daemon is still confirming objects from frames already sent when
  // the first ones answer (5 then 7 objects were seen across the stall).
  client::QueryResult fresh;
  std::set<std::string> previous_ids;
  const auto give_up = std::chrono::steady_clock::now() + 90s * TimeScale();
  for (int i = 0; std::chrono::steady_clock::now() < give_up; ++i) {
    send();
    std::this_thread::sleep_for(250ms);
    if (i % 4 != 3) continue;
    fresh = c.Query("(detect (an object))", 10s);
    if (!fresh.ok() || fresh.objects.empty() || fresh.stale) continue;
    std::set<std::string> ids;
    for (const auto& o : fresh.objects) ids.insert(o.id);
    if (ids == previous_ids) break;
    previous_ids = std::move(ids);
  }
  ASSERT_FALSE(fresh.objects.empty()) << fresh.status_message << daemon.Output();
  EXPECT_FALSE(fresh.stale) << fresh.source_state;
  EXPECT_GE(fresh.frame_age_s, 0);
  EXPECT_LE(fresh.frame_age_s, 4.0);
  EXPECT_EQ(fresh.source_state, "running");

  // The camera stops. The belief state still answers, with the same objects, flagged stale.
  std::this_thread::sleep_for(6s);
  const auto stale = c.Query("(detect (an object))", 10s);
  ASSERT_TRUE(stale.ok()) << stale.status_message;
  EXPECT_EQ(stale.objects.size(), fresh.objects.size());
  EXPECT_TRUE(stale.stale);
  EXPECT_GT(stale.frame_age_s, 4.0);
  EXPECT_EQ(stale.source_state.rfind("stalled: no frame for ", 0), 0u) << stale.source_state;
  const auto inspected = c.Inspect(fresh.objects.front().id, {"pose"}, 10s);
  EXPECT_TRUE(inspected.ok()) << inspected.status_message;
  EXPECT_TRUE(inspected.stale);

  // Status says so too.
  auto health = c.ReadHealth(5s);
  ASSERT_TRUE(health.ok()) << health.error().message;
  EXPECT_EQ(health.value().source_state.rfind("stalled: no frame for ", 0), 0u)
      << health.value().source_state;
  EXPECT_GT(health.value().latest_frame_age_s, 4.0);

  // And the CLI prints it under the table.
  std::string out;
  EXPECT_EQ(testing::RunCommand({BinaryPath("sherlock"), "query", "--domain",
                                 std::to_string(domain), "(detect (an object))"},
                                out, 30000),
            0)
      << out;
  EXPECT_NE(out.find("stale: the latest frame was analysed "), std::string::npos) << out;
  EXPECT_NE(out.find("(source: stalled: no frame for "), std::string::npos) << out;

  // Frames again: fresh again.
  client::QueryResult again;
  const auto resume_limit = std::chrono::steady_clock::now() + 30s * TimeScale();
  while (std::chrono::steady_clock::now() < resume_limit) {
    send();
    std::this_thread::sleep_for(250ms);
    again = c.Query("(detect (an object))", 10s);
    if (!again.stale) break;
  }
  EXPECT_FALSE(again.stale) << again.source_state;
  EXPECT_TRUE(daemon.running());
}

}  // namespace
}  // namespace sherlock
