// A recording made with `sherlock record` from a running daemon's Frame topic, replayed with
// `sherlock replay` into a second daemon, gives that daemon the same world.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <thread>

#include "daemon_process.h"
#include "engine/recording/recording_writer.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"
#include "test_client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::RunCommand;
using testing::Scaled;
using testing::TempPath;
using testing::TestDomain;
using testing::WriteConfig;

// Waits until the published world holds at least `n` objects; returns the last world read.
std::vector<client::WorldObject> WaitForWorld(client::Client& c, size_t n) {
  std::vector<client::WorldObject> world;
  const auto give_up = std::chrono::steady_clock::now() + Scaled(90s);
  while (std::chrono::steady_clock::now() < give_up) {
    auto w = c.ReadWorld(5s);
    if (w.ok()) world = w.value();
    if (world.size() >= n) break;
    std::this_thread::sleep_for(500ms);
  }
  return world;
}

// How many objects of `a` have one of `b` within `tolerance_m` of its position.
int Matching(const std::vector<client::WorldObject>& a, const std::vector<client::WorldObject>& b,
             double tolerance_m) {
  int n = 0;
  for (const auto& x : a) {
    if (!x.pose_world) continue;
    for (const auto& y : b) {
      if (!y.pose_world) continue;
      const double d =
          std::hypot(x.pose_world->x - y.pose_world->x, x.pose_world->y - y.pose_world->y,
                     x.pose_world->z - y.pose_world->z);
      if (d < tolerance_m) {
        ++n;
        break;
      }
    }
  }
  return n;
}

TEST(ReplayWorldTest, ARecordingFromOneDaemonFillsTheWorldOfAnother) {
  // The camera: two rendered views of the still breakfast counter, played onto daemon A's
  // Frame topic as a driver would, at twice the daemons' rate (more under ASan): each daemon
  // takes every other frame, one view only, an unchanged scene that must still confirm what it
  // shows (the static-scene filter once skipped those frames and left every object tentative).
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource episode(*scene);
  const std::string camera = TempPath("sherlock-camera");
  {
    auto writer = RecordingWriter::Create(camera);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (int i = 0; i < 2; ++i) {
      auto f = episode.Next();
      ASSERT_TRUE(f.ok()) << f.status();
      ASSERT_TRUE((*writer)->Write(**f).ok());
    }
  }
  // 2 Hz with the sanitizer's frame budget (LoopConfig); the waits are Scaled() for the same
  // reason.
  const std::string config = WriteConfig("source: {type: dds}\n" + testing::LoopConfig(2));
  const std::string wait_ms = std::to_string(Scaled(20s).count());
  const int domain_a = TestDomain();
  const int domain_b = TestDomain(1);
  ChildProcess daemon_a(
      {BinaryPath("sherlockd"), "--config", config, "--domain", std::to_string(domain_a)});
  auto a = testing::Connect(domain_a);
  ASSERT_NE(a, nullptr) << daemon_a.Output();
  ChildProcess driver({BinaryPath("sherlock-replay"), camera, "--rate", "4", "--loop", "--domain",
                       std::to_string(domain_a), "--wait-ms", wait_ms});

  // Daemon A perceives the counter; meanwhile its Frame topic is recorded.
  const std::string recording = TempPath("sherlock-recorded");
  std::string out;
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "record", recording, "--count", "8", "--domain",
                        std::to_string(domain_a)},
                       out, Scaled(60s).count()),
            0)
      << out << driver.Output();
  const auto world_a = WaitForWorld(*a, 4);
  ASSERT_GE(world_a.size(), 4u) << daemon_a.Output();
  driver.Stop(SIGTERM);

  // Daemon B, fresh, on its own domain, perceives only the replayed recording.
  ChildProcess daemon_b(
      {BinaryPath("sherlockd"), "--config", config, "--domain", std::to_string(domain_b)});
  auto b = testing::Connect(domain_b);
  ASSERT_NE(b, nullptr) << daemon_b.Output();
  auto empty = b->ReadWorld(Scaled(5s));
  ASSERT_TRUE(empty.ok()) << empty.error().message;
  EXPECT_TRUE(empty.value().empty()) << "daemon B restored a world it should not have";
  ChildProcess replay({BinaryPath("sherlock"), "replay", recording, "--rate", "4", "--loop",
                       "--domain", std::to_string(domain_b), "--wait-ms", wait_ms});
  const auto world_b = WaitForWorld(*b, world_a.size());
  EXPECT_GE(world_b.size(), world_a.size()) << daemon_b.Output() << replay.Output();
  // The same objects, where daemon A believes them.
  EXPECT_GE(Matching(world_a, world_b, 0.05), static_cast<int>(world_a.size()) - 1)
      << daemon_b.Output();
  replay.Stop(SIGTERM);
  unlink(camera.c_str());
  unlink(recording.c_str());
}

}  // namespace
}  // namespace sherlock
