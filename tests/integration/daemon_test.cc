#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "daemon_process.h"
#include "engine/base/status.h"
#include "sherlock/client.h"
#include "test_client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::Connect;
using testing::RunCommand;
using testing::TestDomain;
using testing::WriteConfig;

// A light daemon: the built-in breakfast scene, the preprocessing pipeline at 10 Hz.
const char kLightConfig[] =
    "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
    "pipeline: preprocessing\n"
    "rate_hz: 10\n";

TEST(DaemonTest, AConfigErrorNamesTheFileAndTheKey) {
  const std::string path = WriteConfig("rate_hz: 100\n");
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlockd"), "--config", path}, out), 2);
  EXPECT_NE(out.find(path + ": 'rate_hz' is 100; it must be between 0.1 and 30"), std::string::npos)
      << out;
  const std::string typo = WriteConfig("sorce: {type: scene}\n");
  EXPECT_EQ(RunCommand({BinaryPath("sherlockd"), "--config", typo}, out), 2);
  EXPECT_NE(out.find(typo + ":1: unknown key 'sorce'"), std::string::npos) << out;
  const std::string bad_scene = WriteConfig("source: {type: scene, scene: moon}\n");
  EXPECT_EQ(RunCommand({BinaryPath("sherlockd"), "--config", bad_scene}, out), 2);
  EXPECT_NE(out.find("moon"), std::string::npos) << out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlockd"), "--config", "/no/such.yaml"}, out), 2);
  EXPECT_NE(out.find("cannot open config file '/no/such.yaml'"), std::string::npos) << out;
}

TEST(DaemonTest, MalformedQueryGetsLineAndColumnAndTheDaemonKeepsServing) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kLightConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  const client::QueryResult bad = c->Query("(detect (an objekt", 10s);
  EXPECT_EQ(bad.status_code, static_cast<int>(StatusCode::kInvalidArgument));
  EXPECT_EQ(bad.status_message,
            "line 1, column 19: found end of query, expected an attribute such as (color red), or "
            "')' to close the '(' at line 1, column 9");
  const client::QueryResult garbage = c->Query(std::string("\x01\xff\xfe)(", 5), 10s);
  EXPECT_EQ(garbage.status_code, static_cast<int>(StatusCode::kInvalidArgument));
  EXPECT_NE(garbage.status_message.find("line 1, column 1"), std::string::npos);
  auto health = c->ReadHealth(5s);
  ASSERT_TRUE(health.ok()) << health.error().message;
  EXPECT_TRUE(daemon.running());
}

TEST(DaemonTest, HealthShowsTheLoopAtItsRate) {
  // 2 Hz: a rate the sanitizer builds hold too, with the other tests running beside this one.
  const int domain = TestDomain();
  const std::string config =
      "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
      "pipeline: preprocessing\n"
      "rate_hz: 2\n";
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(config), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  // The rate is measured over the last 3 s. Read again (for a while) if a window held a slower
  // stretch: a loaded machine can keep a sanitized daemon from a core for a moment.
  std::this_thread::sleep_for(3500ms);
  const auto give_up = std::chrono::steady_clock::now() + testing::Scaled(10s);
  auto h = c->ReadHealth(5s);
  while (h.ok() && std::abs(h.value().loop_rate_hz - 2.0) > 0.05 * 2.0 &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(1s);  // Status comes once a second
    h = c->ReadHealth(5s);
  }
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h.value().target_rate_hz, 2.0);
  EXPECT_GE(h.value().loop_rate_hz, 0.95 * 2.0);
  EXPECT_LE(h.value().loop_rate_hz, 1.05 * 2.0);
  EXPECT_EQ(h.value().source_state, "running");
  EXPECT_LT(h.value().latest_frame_age_s, 1.0);
  bool has_normals = false;
  for (const auto& [name, ms] : h.value().annotator_median_ms)
    has_normals |= name == "OrganizedNormals";
  EXPECT_TRUE(has_normals);
}

TEST(DaemonTest, SigtermStopsCleanly) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kLightConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr);
  // Scaled: a sanitized daemon also runs its leak check on the way out.
  const int status = daemon.Stop(SIGTERM, static_cast<int>(testing::Scaled(10s).count()));
  ASSERT_NE(status, -1) << "sherlockd did not stop within " << testing::Scaled(10s).count()
                        << " ms";
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NE(daemon.Output().find("sherlockd: stopped"), std::string::npos) << daemon.Output();
}

TEST(DaemonTest, TheCliExitCodesSayWhatHappened) {
  const int domain = TestDomain();
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "query", "--domain", std::to_string(domain),
                        "--timeout-ms", "300", "(detect (an object))"},
                       out),
            3);
  EXPECT_NE(out.find("no sherlockd found on DDS domain"), std::string::npos) << out;
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kLightConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);  // wait until it serves
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "query", "--domain", std::to_string(domain),
                        "(detect (an objekt"},
                       out),
            2);
  EXPECT_NE(out.find("line 1, column 19"), std::string::npos) << out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "status", "--domain", std::to_string(domain)}, out),
            0);
  EXPECT_NE(out.find("loop:"), std::string::npos) << out;
}

}  // namespace
}  // namespace sherlock
