// The compound queries end to end: track and count through sherlockd, the client library and the
// CLI, on the built-in breakfast scene.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <fstream>
#include <future>
#include <memory>
#include <mutex>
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
using testing::RunCommand;
using testing::TestDomain;
using testing::WriteConfig;

// Two workers: one task at a time (one worker stays free for queries).
const char kConfig[] =
    "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
    "rate_hz: 2\n"
    "queries: {workers: 2}\n";

// The believed object that is green (the cereal box), waiting for it to be confirmed.
std::optional<client::WorldObject> GreenBox(client::Client& c) {
  const auto give_up = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < give_up) {
    auto world = c.ReadWorld(5s);
    if (world.ok()) {
      for (const auto& o : world.value()) {
        if (o.Value("color") == "green") return o;
      }
    }
    std::this_thread::sleep_for(250ms);
  }
  return std::nullopt;
}

struct Updates {
  std::mutex mu;
  std::condition_variable cv;
  std::vector<client::ObjectAnswer> seen;
  void Add(const client::ObjectAnswer& o) {
    std::lock_guard lock(mu);
    seen.push_back(o);
    cv.notify_all();
  }
  bool WaitFor(size_t n) {
    std::unique_lock lock(mu);
    return cv.wait_for(lock, 30s, [&] { return seen.size() >= n; });
  }
};

TEST(TaskTest, TrackFollowsOneObjectFrameByFrameUntilStopped) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  const auto box = GreenBox(*c);
  ASSERT_TRUE(box.has_value()) << daemon.Output();
  ASSERT_TRUE(box->pose_world.has_value());

  for (const std::string& target : {box->id, std::string("(an object (color green))")}) {
    Updates updates;
    auto task = c->Track(target, [&](const client::ObjectAnswer& o) { updates.Add(o); });
    ASSERT_TRUE(updates.WaitFor(3)) << target << "\n" << daemon.Output();
    // A track holds one of the two workers: a second is refused, queries are still answered.
    const client::QueryResult second = c->Query("(track (an object (color red)) (command start))");
    EXPECT_EQ(second.status_code, static_cast<int>(StatusCode::kResourceExhausted))
        << second.status_message;
    EXPECT_TRUE(c->Detect("(an object (color green))").ok());
    const client::QueryResult end = task->Stop();
    ASSERT_TRUE(end.ok()) << end.status_message;
    EXPECT_NE(end.status_message.find("stopped by (command stop) after"), std::string::npos)
        << end.status_message;
    EXPECT_NE(end.status_message.find("of #" + box->id), std::string::npos) << end.status_message;
    std::lock_guard lock(updates.mu);
    long last_frame = -1;
    for (const auto& u : updates.seen) {
      EXPECT_EQ(u.id, box->id) << target;
      ASSERT_TRUE(u.pose_world.has_value());
      EXPECT_NEAR(u.pose_world->x, box->pose_world->x, 0.03);
      EXPECT_NEAR(u.pose_world->y, box->pose_world->y, 0.03);
      const long frame = std::stol(u.Value("frame").value_or("-1"));
      EXPECT_GT(frame, last_frame) << "one update per frame, in order";
      last_frame = frame;
    }
  }

  // Stopping a track nobody started says so.
  const client::QueryResult none = c->Query("(track (query-id 999) (command stop))");
  EXPECT_EQ(none.status_code, static_cast<int>(StatusCode::kNotFound));
  EXPECT_EQ(none.status_message, "no running track of this client started by query 999");

  // `sherlock track` prints updates and stops itself after --count.
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "track", box->id, "--count", "2", "--domain",
                        std::to_string(domain)},
                       out, 60000),
            0)
      << out;
  EXPECT_NE(out.find("#" + box->id + "  "), std::string::npos) << out;
  EXPECT_NE(out.find("  frame "), std::string::npos) << out;
  EXPECT_NE(out.find("stopped by (command stop) after"), std::string::npos) << out;
}

TEST(TaskTest, ATrackEndsWhenItsClientGoesAway) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  const auto box = GreenBox(*c);
  ASSERT_TRUE(box.has_value()) << daemon.Output();
  {
    // A CLI track killed without a word: its task holds the only task slot until the daemon
    // notices that the client is gone (its DDS lease runs out).
    ChildProcess cli(
        {BinaryPath("sherlock"), "track", box->id, "--domain", std::to_string(domain)});
    std::this_thread::sleep_for(3s);
    const client::QueryResult busy = c->Query("(track (an object (color red)) (command start))");
    ASSERT_EQ(busy.status_code, static_cast<int>(StatusCode::kResourceExhausted))
        << busy.status_message << "\n"
        << cli.Output();
    cli.Stop(SIGKILL);
  }
  Updates updates;
  std::unique_ptr<client::Task> task;
  const auto give_up = std::chrono::steady_clock::now() + 40s;
  while (std::chrono::steady_clock::now() < give_up) {
    auto refused = std::make_shared<std::atomic<bool>>(false);  // outlives this iteration
    task = c->Track(
        box->id, [&](const client::ObjectAnswer& o) { updates.Add(o); },
        [refused](const client::QueryResult& r) {
          *refused = r.status_code == static_cast<int>(StatusCode::kResourceExhausted);
        });
    std::this_thread::sleep_for(1s);
    if (!*refused) break;
    task.reset();
  }
  ASSERT_TRUE(updates.WaitFor(1)) << "the gone client's track still holds the task slot";
  EXPECT_TRUE(task->Stop().ok());
}

TEST(TaskTest, CountSaysHowManyMatch) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  const auto box = GreenBox(*c);
  ASSERT_TRUE(box.has_value()) << daemon.Output();
  const client::QueryResult green = c->Count("(an object (color green))");
  ASSERT_TRUE(green.ok()) << green.status_message;
  ASSERT_EQ(green.objects.size(), 1u) << green.status_message;
  EXPECT_EQ(green.objects[0].id, box->id);
  EXPECT_EQ(green.status_message, "1 counted from the belief state");
  const client::QueryResult magenta = c->Count("(an object (color magenta))");
  ASSERT_TRUE(magenta.ok()) << magenta.status_message;
  EXPECT_TRUE(magenta.objects.empty());
  EXPECT_EQ(magenta.status_message.rfind("0 counted from the belief state: ", 0), 0u)
      << magenta.status_message;
  // A region: the 14 cm square around the green box holds one object, the one 50 cm to its
  // right none.
  const auto& p = *box->pose_world;
  auto around = [&](double x) {
    return "(an object (pose (" + std::to_string(x) + " " + std::to_string(p.y) + " " +
           std::to_string(p.z) + ")) (width 14 cm))";
  };
  const client::QueryResult here = c->Count(around(p.x));
  ASSERT_TRUE(here.ok()) << here.status_message;
  ASSERT_EQ(here.objects.size(), 1u) << here.status_message;
  EXPECT_EQ(here.objects[0].id, box->id);
  const client::QueryResult beside = c->Count(around(p.x + 0.5));
  EXPECT_TRUE(beside.objects.empty());
  EXPECT_EQ(beside.status_message,
            "0 counted from the belief state: none of the matching objects stands in the region");
  const client::QueryResult half = c->Count("(an object (width 14 cm))");
  EXPECT_EQ(half.status_code, static_cast<int>(StatusCode::kInvalidArgument));
  EXPECT_EQ(half.status_message, "count: a region needs both (pose (x y z)) and (width w)");
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "count", "(an object (color green))", "--domain",
                        std::to_string(domain)},
                       out),
            0)
      << out;
  EXPECT_NE(out.find("1 object: 1 counted"), std::string::npos) << out;
}

TEST(TaskTest, ScanRunsThePlannedPipelineUntilStoppedOneAtATime) {
  const int domain = TestDomain();
  // Three workers: two tasks may run, so that the second scan is refused for being a scan.
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                                   "rate_hz: 2\nqueries: {workers: 3}\n"),
                       "--domain", std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  ASSERT_TRUE(GreenBox(*c).has_value()) << daemon.Output();
  // The scan's pipeline is the continuous one plus what the target needs; each object that
  // matches in the belief state is sent once, however many frames see it.
  Updates found;
  auto scan =
      c->Scan("(an object (color green))", [&](const client::ObjectAnswer& o) { found.Add(o); });
  ASSERT_TRUE(found.WaitFor(1)) << daemon.Output();
  std::this_thread::sleep_for(2s);  // four more frames: nothing is sent twice
  std::promise<client::QueryResult> refused;
  auto second = c->Scan("(an object (color red))", nullptr,
                        [&](const client::QueryResult& r) { refused.set_value(r); });
  auto r = refused.get_future();
  ASSERT_EQ(r.wait_for(10s), std::future_status::ready);
  const client::QueryResult no = r.get();
  EXPECT_EQ(no.status_code, static_cast<int>(StatusCode::kFailedPrecondition));
  EXPECT_NE(no.status_message.find("a scan is running already (query " +
                                   std::to_string(scan->query_id())),
            std::string::npos)
      << no.status_message;
  second.reset();
  const client::QueryResult end = scan->Stop();
  ASSERT_TRUE(end.ok()) << end.status_message;
  EXPECT_NE(end.status_message.find("frames of the scanning pipeline"), std::string::npos)
      << end.status_message;
  {
    std::lock_guard lock(found.mu);
    std::set<std::string> ids;
    for (const auto& o : found.seen) {
      EXPECT_TRUE(ids.insert(o.id).second) << "#" << o.id << " sent twice";
      EXPECT_EQ(o.Value("color").value_or("?"), "green") << o.id;
    }
  }
  // The cutlery stays believed after the scan: the world has it.
  auto world = c->ReadWorld(5s);
  ASSERT_TRUE(world.ok()) << world.error().message;
  std::lock_guard lock(found.mu);
  for (const auto& o : found.seen) {
    bool in_world = false;
    for (const auto& w : world.value()) in_world |= w.id == o.id;
    EXPECT_TRUE(in_world) << "#" << o.id;
  }
}

}  // namespace
}  // namespace sherlock
