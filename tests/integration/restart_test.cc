// kill -9 of sherlockd, then a restart on the same persistence folder: the world comes back with
// the same object ids. The restarted daemon runs at 0.2 Hz, so when it first answers it has
// analysed a single frame, and a single frame confirms no new object (confirm_after: 3): every
// object it answers with then comes from the persisted belief state.

#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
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
using testing::TestDomain;

std::string TempDir() {
  char path[] = "/tmp/sherlockd-restart-XXXXXX";
  return mkdtemp(path);
}

// A sanitized daemon gets the sanitizer's annotator budget (LoopConfig's), or its
// OrganizedClusters overruns the default 200 ms and no frame reaches the belief state; at or
// above 1 Hz also the sanitizer's rate.
std::string WriteConfig(const std::string& dir, const std::string& name, double rate_hz,
                        const std::string& persistence_dir) {
  const std::string path = dir + "/" + name;
  const std::string loop =
      rate_hz >= 1
          ? testing::LoopConfig(rate_hz)
          : "rate_hz: " + std::to_string(rate_hz) + "\nannotator_timeout_ms: " +
                std::to_string(testing::Scaled(std::chrono::milliseconds(3000)).count()) + "\n";
  std::ofstream(path) << "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                      << loop << "persistence_dir: " << persistence_dir << "\n";
  return path;
}

// Asks until the daemon has analysed a frame (before that it answers Unavailable). A query can
// also go unanswered just after a kill -9: until the dead daemon's lease expires (10 s) a new
// client may match it first and send the query before the restarted daemon's reader is known.
client::QueryResult FirstAnswer(client::Client& c, const std::string& text) {
  client::QueryResult r;
  const auto give_up = std::chrono::steady_clock::now() + testing::Scaled(60s);
  while (std::chrono::steady_clock::now() < give_up) {
    r = c.Query(text, 3s);
    if (r.status_code != static_cast<int>(StatusCode::kUnavailable) &&
        r.status_code != static_cast<int>(StatusCode::kDeadlineExceeded)) {
      break;
    }
    std::this_thread::sleep_for(50ms);
  }
  return r;
}

std::set<std::string> Ids(const client::QueryResult& r) {
  std::set<std::string> ids;
  for (const auto& o : r.objects) ids.insert(o.id);
  return ids;
}

TEST(RestartTest, KillNineThenRestartKeepsTheWorldAndItsIds) {
  const int domain = TestDomain();
  const std::string dir = TempDir();
  const std::string world = dir + "/world";
  std::set<std::string> before;
  std::string inspected_id;
  {
    ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                         WriteConfig(dir, "first.yaml", 5, world), "--domain",
                         std::to_string(domain)});
    auto c = Connect(domain);
    ASSERT_NE(c, nullptr) << daemon.Output();
    // Wait until the belief state has confirmed the scene's objects and stopped changing.
    for (int i = 0; i < 60; ++i) {
      const auto r = FirstAnswer(*c, "(detect (an object))");
      ASSERT_TRUE(r.ok()) << r.status_message;
      const auto ids = Ids(r);
      if (ids.size() >= 5 && ids == before) break;
      before = ids;
      std::this_thread::sleep_for(500ms);
    }
    ASSERT_GE(before.size(), 5u);
    inspected_id = *before.begin();
    const auto inspect = c->Inspect(inspected_id, {"pose"}, 10s);
    ASSERT_TRUE(inspect.ok()) << inspect.status_message;
    const int status = daemon.Stop(SIGKILL);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  }

  ChildProcess restarted({BinaryPath("sherlockd"), "--config",
                          WriteConfig(dir, "again.yaml", 0.2, world), "--domain",
                          std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << restarted.Output();
  const auto after = FirstAnswer(*c, "(detect (an object))");
  ASSERT_TRUE(after.ok()) << after.status_message;
  const auto after_ids = Ids(after);
  for (const auto& id : before) EXPECT_EQ(after_ids.count(id), 1u) << "#" << id << " is gone";
  const auto inspect = c->Inspect(inspected_id, {"pose"}, 10s);
  EXPECT_TRUE(inspect.ok()) << inspect.status_message;
  ASSERT_EQ(inspect.objects.size(), 1u);
  EXPECT_EQ(inspect.objects[0].id, inspected_id);

  // The same start without the persisted world knows nothing yet: what the restart answered
  // came from the persistence folder, not from re-seeing the scene.
  restarted.Stop(SIGTERM);
  c.reset();
  ChildProcess fresh({BinaryPath("sherlockd"), "--config",
                      WriteConfig(dir, "fresh.yaml", 0.2, dir + "/empty"), "--domain",
                      std::to_string(domain)});
  c = Connect(domain);
  ASSERT_NE(c, nullptr) << fresh.Output();
  const auto nothing = FirstAnswer(*c, "(detect (an object))");
  EXPECT_TRUE(nothing.ok()) << nothing.status_message;
  EXPECT_TRUE(nothing.objects.empty()) << nothing.objects.size() << " objects after one frame";
  fresh.Stop(SIGTERM);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sherlock
