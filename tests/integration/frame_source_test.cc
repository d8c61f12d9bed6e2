// sherlockd fed over the Frame topic (`source: {type: dds}`) by the client library's
// FramePublisher, as a robot's camera driver would: the objects of the rendered frames appear in
// the world state, and a sensor that stops sending shows in Status.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

#include "camera_frames.h"
#include "daemon_process.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"
#include "sherlock/client.h"
#include "sherlock/frame_publisher.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::Scaled;
using testing::TestDomain;
using testing::TimeScale;
using testing::ToCameraFrame;
using testing::WriteConfig;

TEST(FrameSourceTest, FramesFromTheTopicBecomeTheWorldAndAStalledSensorShows) {
  const int domain = TestDomain();
  // The long annotator budget lets a sanitized daemon's slower annotators finish (they would be
  // stopped, then disabled); its waits are scaled for the same reason.
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: dds}\nrate_hz: 2\nannotator_timeout_ms: 3000\n"),
                       "--domain", std::to_string(domain)});
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = Scaled(20s);
  auto publisher = client::FramePublisher::Create(options);  // first: it configures the domain
  ASSERT_TRUE(publisher.ok()) << publisher.error().message;
  auto connected = client::Client::Connect(options);
  ASSERT_TRUE(connected.ok()) << connected.error().message << daemon.Output();
  client::Client& c = *connected.value();
  ASSERT_TRUE(publisher.value()->WaitForSubscriber(Scaled(20s))) << daemon.Output();

  // Before any frame the source says it is waiting.
  std::this_thread::sleep_for(2500ms);  // Status comes once a second
  auto waiting = c.ReadHealth(5s);
  ASSERT_TRUE(waiting.ok()) << waiting.error().message;
  EXPECT_EQ(waiting.value().source_state.rfind("waiting for frames on dds topic", 0), 0u)
      << waiting.value().source_state;

  // A frame that contradicts itself is refused by the publisher, naming the field.
  client::CameraFrame bad;
  bad.width = 4;
  bad.height = 2;
  bad.fx = bad.fy = 500;
  bad.rgb.resize(5);
  bad.depth_mm.resize(8);
  auto refused = publisher.value()->Publish(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message, "frame: rgb has 5 bytes; width*height*3 is 24");
  // So is one whose camera model would turn every point into NaN (the daemon's own check).
  bad.rgb.resize(24);
  bad.fx = std::numeric_limits<double>::quiet_NaN();
  refused = publisher.value()->Publish(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message,
            "frame: fx and fy must be in [1, 1e6] px, cx and cy in [-1e6, 1e6] px");

  // Two rendered views of the still breakfast counter, sent at 5 Hz with fresh stamps.
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource episode(*scene);
  std::vector<client::CameraFrame> frames;
  for (int i = 0; i < 2; ++i) {
    auto f = episode.Next();
    ASSERT_TRUE(f.ok()) << f.status();
    frames.push_back(ToCameraFrame(**f));
  }
  std::vector<client::WorldObject> world;
  const auto give_up = std::chrono::steady_clock::now() + 60s * TimeScale();
  for (int i = 0; std::chrono::steady_clock::now() < give_up && world.size() < 4; ++i) {
    client::CameraFrame& f = frames[i % 2];
    f.stamp_ns = testing::WallClockNs();
    auto sent = publisher.value()->Publish(f);
    ASSERT_TRUE(sent.ok()) << sent.error().message;
    std::this_thread::sleep_for(200ms);
    if (i % 5 == 4) {
      auto w = c.ReadWorld(5s);
      if (w.ok()) world = w.value();
    }
  }
  ASSERT_GE(world.size(), 4u) << daemon.Output();
  bool green_box = false;
  for (const auto& o : world) {
    ASSERT_TRUE(o.pose_world.has_value());
    green_box |= o.Value("color") == "green" && std::abs(o.pose_world->x - (-0.38)) < 0.08;
  }
  EXPECT_TRUE(green_box) << "the green cereal box at x = -0.38 m is not in the world";
  auto running = c.ReadHealth(5s);
  ASSERT_TRUE(running.ok());
  EXPECT_EQ(running.value().source_state, "running");

  // The camera stops: Status says the source stalled and how old the latest frame is.
  std::this_thread::sleep_for(3s);
  auto stalled = c.ReadHealth(5s);
  ASSERT_TRUE(stalled.ok());
  EXPECT_EQ(stalled.value().source_state.rfind("stalled: no frame for ", 0), 0u)
      << stalled.value().source_state;
  EXPECT_GT(stalled.value().latest_frame_age_s, 2.0);
  EXPECT_TRUE(daemon.running());
}

}  // namespace
}  // namespace sherlock
