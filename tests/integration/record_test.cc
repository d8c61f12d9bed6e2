// `sherlock replay` feeds a daemon over the Frame topic from a recording; `sherlock record`
// writes what is on the topic back to a recording file.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include "daemon_process.h"
#include "engine/recording/recording_reader.h"
#include "engine/recording/recording_writer.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/sources/episode_source.h"
#include "sherlock/client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::RunCommand;
using testing::TempPath;
using testing::TestDomain;

TEST(RecordTest, ReplayFeedsTheDaemonAndRecordWritesTheTopicBack) {
  // Two rendered views of the breakfast counter, recorded.
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource episode(*scene);
  std::vector<std::shared_ptr<const Frame>> frames;
  const std::string recording = TempPath("sherlock-recording");
  {
    auto writer = RecordingWriter::Create(recording);
    ASSERT_TRUE(writer.ok()) << writer.status();
    for (int i = 0; i < 2; ++i) {
      auto f = episode.Next();
      ASSERT_TRUE(f.ok()) << f.status();
      frames.push_back(*f);
      ASSERT_TRUE((*writer)->Write(**f).ok());
    }
  }

  const int domain = TestDomain();
  const std::string config = TempPath("sherlockd-config");
  std::ofstream(config) << "source: {type: dds}\nrate_hz: 2\n";
  ChildProcess daemon(
      {BinaryPath("sherlockd"), "--config", config, "--domain", std::to_string(domain)});
  client::ClientOptions options;
  options.domain_id = domain;
  options.discovery_timeout = 20s;
  auto c = client::Client::Connect(options);
  ASSERT_TRUE(c.ok()) << c.error().message << daemon.Output();

  ChildProcess replay({BinaryPath("sherlock-replay"), recording, "--rate", "4", "--loop",
                       "--domain", std::to_string(domain), "--wait-ms", "20000"});
  const std::string copy = TempPath("sherlock-recorded");
  std::string out;
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "record", copy, "--count", "3", "--domain",
                        std::to_string(domain)},
                       out, 60000),
            0)
      << out << replay.Output();
  EXPECT_NE(out.find("3 frames recorded to " + copy), std::string::npos) << out;
  auto reader = RecordingReader::Open(copy);
  ASSERT_TRUE(reader.ok()) << reader.status();
  for (int i = 0; i < 3; ++i) {
    auto r = (*reader)->Next();
    ASSERT_TRUE(r.ok()) << r.status();
    const Frame& f = *r->frame;
    EXPECT_TRUE(f.rgb == frames[0]->rgb || f.rgb == frames[1]->rgb) << "frame " << i;
    EXPECT_EQ(f.intrinsics, frames[0]->intrinsics);
  }
  EXPECT_EQ((*reader)->Next().status().code(), StatusCode::kOutOfRange);

  // The daemon analyses the replayed frames: its source is running on fresh frames.
  auto health = c.value()->ReadHealth(5s);
  const auto give_up = std::chrono::steady_clock::now() + testing::Scaled(20s);
  while (health.ok() && health.value().source_state != "running" &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(500ms);  // Status comes once a second
    health = c.value()->ReadHealth(5s);
  }
  ASSERT_TRUE(health.ok()) << health.error().message;
  EXPECT_EQ(health.value().source_state, "running") << daemon.Output();
  // Frames come every 0.25 s; a stalled replay would be as old as the test (tens of seconds).
  // 5 s leaves room for Status (once a second) on a loaded 2-core machine (2.26 s seen in CI).
  EXPECT_LT(health.value().latest_frame_age_s, 5.0);
  replay.Stop(SIGTERM);
  unlink(recording.c_str());
  unlink(copy.c_str());
  unlink(config.c_str());
}

TEST(RecordTest, ReplayOfAMissingFileSaysSo) {
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "replay", "/no/such.rec"}, out), 2);
  EXPECT_NE(out.find("/no/such.rec"), std::string::npos) << out;
}

}  // namespace
}  // namespace sherlock
