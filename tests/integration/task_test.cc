// The compound queries end to end: track and count through sherlockd, the client library and the
// CLI, on the built-in breakfast scene.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "daemon_process.h"
#include "engine/base/status.h"
#include "engine/scene/builtin_scenes.h"
#include "sherlock/client.h"
#include "test_client.h"

namespace sherlock {
namespace {

using namespace std::chrono_literals;
using testing::BinaryPath;
using testing::ChildProcess;
using testing::Connect;
using testing::LoopConfig;
using testing::RunCommand;
using testing::Scaled;
using testing::TestDomain;
using testing::WriteConfig;

// Every daemon here runs at 2 Hz with the sanitizer's frame budget (LoopConfig: a third of the
// rate under ASan, so that its slower frames are not cut short and its annotators disabled); the
// tests' waits on the daemon are Scaled() for the same reason.
// Two workers: one task at a time (one worker stays free for queries).
const std::string kConfig =
    "source: {type: scene, scene: breakfast, cached_frames: 2}\n"
    "queries: {workers: 2}\n" +
    LoopConfig(2);

// A CLI --timeout-ms for a wait that takes `wait` in the release build.
std::string TimeoutMs(std::chrono::milliseconds wait) {
  return std::to_string(Scaled(wait).count());
}

// The believed object that is green (the cereal box), waiting for it to be confirmed.
std::optional<client::WorldObject> GreenBox(client::Client& c) {
  const auto give_up = std::chrono::steady_clock::now() + Scaled(60s);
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
  bool WaitFor(size_t n, std::chrono::milliseconds wait = Scaled(30s)) {
    std::unique_lock lock(mu);
    return cv.wait_for(lock, wait, [&] { return seen.size() >= n; });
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
    const client::QueryResult second =
        c->Query("(track (an object (color red)) (command start))", Scaled(5s));
    EXPECT_EQ(second.status_code, static_cast<int>(StatusCode::kResourceExhausted))
        << second.status_message;
    EXPECT_TRUE(c->Detect("(an object (color green))", Scaled(5s)).ok());
    const client::QueryResult end = task->Stop(Scaled(5s));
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
  const client::QueryResult none = c->Query("(track (query-id 999) (command stop))", Scaled(5s));
  EXPECT_EQ(none.status_code, static_cast<int>(StatusCode::kNotFound));
  EXPECT_EQ(none.status_message, "no running track of this client started by query 999");

  // `sherlock track` prints updates and stops itself after --count.
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "track", box->id, "--count", "2", "--domain",
                        std::to_string(domain), "--timeout-ms", TimeoutMs(5s)},
                       out, Scaled(60s).count()),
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
    ChildProcess cli({BinaryPath("sherlock"), "track", box->id, "--domain", std::to_string(domain),
                      "--timeout-ms", TimeoutMs(5s)});
    // Its track runs once it prints an update (a fixed sleep was too short for a sanitized CLI).
    const auto started_by = std::chrono::steady_clock::now() + Scaled(20s);
    while (cli.Output().find("  frame ") == std::string::npos &&
           std::chrono::steady_clock::now() < started_by) {
      std::this_thread::sleep_for(100ms);
    }
    ASSERT_NE(cli.Output().find("  frame "), std::string::npos) << cli.Output();
    const client::QueryResult busy =
        c->Query("(track (an object (color red)) (command start))", Scaled(5s));
    ASSERT_EQ(busy.status_code, static_cast<int>(StatusCode::kResourceExhausted))
        << busy.status_message << "\n"
        << cli.Output();
    cli.Stop(SIGKILL);
  }
  Updates updates;
  std::unique_ptr<client::Task> task;
  const auto give_up = std::chrono::steady_clock::now() + Scaled(40s);
  while (std::chrono::steady_clock::now() < give_up) {
    task = c->Track(box->id, [&](const client::ObjectAnswer& o) { updates.Add(o); });
    // Refused (the slot is still held: the task is done at once) or running (updates come):
    // told by an answer, not by a fixed wait that a slow daemon could outlast.
    while (!task->done() && !updates.WaitFor(1, 100ms) &&
           std::chrono::steady_clock::now() < give_up) {
    }
    if (!task->done()) break;
    task.reset();
    std::this_thread::sleep_for(500ms);
  }
  ASSERT_TRUE(updates.WaitFor(1)) << "the gone client's track still holds the task slot";
  EXPECT_TRUE(task->Stop(Scaled(5s)).ok());
}

TEST(TaskTest, CountSaysHowManyMatch) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(kConfig), "--domain",
                       std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  const auto box = GreenBox(*c);
  ASSERT_TRUE(box.has_value()) << daemon.Output();
  const client::QueryResult green = c->Count("(an object (color green))", Scaled(5s));
  ASSERT_TRUE(green.ok()) << green.status_message;
  ASSERT_EQ(green.objects.size(), 1u) << green.status_message;
  EXPECT_EQ(green.objects[0].id, box->id);
  EXPECT_EQ(green.status_message, "1 counted from the belief state");
  const client::QueryResult magenta = c->Count("(an object (color magenta))", Scaled(5s));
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
  const client::QueryResult here = c->Count(around(p.x), Scaled(5s));
  ASSERT_TRUE(here.ok()) << here.status_message;
  ASSERT_EQ(here.objects.size(), 1u) << here.status_message;
  EXPECT_EQ(here.objects[0].id, box->id);
  const client::QueryResult beside = c->Count(around(p.x + 0.5), Scaled(5s));
  EXPECT_TRUE(beside.objects.empty());
  EXPECT_EQ(beside.status_message,
            "0 counted from the belief state: none of the matching objects stands in the region");
  const client::QueryResult half = c->Count("(an object (width 14 cm))", Scaled(5s));
  EXPECT_EQ(half.status_code, static_cast<int>(StatusCode::kInvalidArgument));
  EXPECT_EQ(half.status_message, "count: a region needs both (pose (x y z)) and (width w)");
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "count", "(an object (color green))", "--domain",
                        std::to_string(domain), "--timeout-ms", TimeoutMs(5s)},
                       out, Scaled(20s).count()),
            0)
      << out;
  EXPECT_NE(out.find("1 object: 1 counted"), std::string::npos) << out;
}

TEST(TaskTest, ScanRunsThePlannedPipelineUntilStoppedOneAtATime) {
  const int domain = TestDomain();
  // Three workers: two tasks may run, so that the second scan is refused for being a scan.
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                                   "queries: {workers: 3}\n" +
                                   LoopConfig(2)),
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
  ASSERT_EQ(r.wait_for(Scaled(10s)), std::future_status::ready);
  const client::QueryResult no = r.get();
  EXPECT_EQ(no.status_code, static_cast<int>(StatusCode::kFailedPrecondition));
  EXPECT_NE(no.status_message.find("a scan is running already (query " +
                                   std::to_string(scan->query_id())),
            std::string::npos)
      << no.status_message;
  second.reset();
  const client::QueryResult end = scan->Stop(Scaled(5s));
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
  auto world = c->ReadWorld(Scaled(5s));
  ASSERT_TRUE(world.ok()) << world.error().message;
  std::lock_guard lock(found.mu);
  for (const auto& o : found.seen) {
    bool in_world = false;
    for (const auto& w : world.value()) in_world |= w.id == o.id;
    EXPECT_TRUE(in_world) << "#" << o.id;
  }
}

// The paper's supermarket scenario on the built-in shelf, rendered with a seed never used while
// building the shelf experts: scan for shelf floors (the scanning pipeline, fused over the
// frames by the belief state), then count products in facings by volume against the scene's
// rows, hidden ones too. Each count is planned through the knowledge base: the product's size
// (sk:productDepth) and the expert that counts it (FacingCount, sk:servesAttribute "count"), and
// only the preprocessing FacingCount reads. Waits are on conditions (answers arriving), with
// generous bounds.
TEST(TaskTest, SupermarketScanForShelfFloorsThenCountProductsInFacings) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: scene, scene: supermarket-shelf, seed: 9201, "
                                   "cached_frames: 2}\nqueries: {workers: 3}\n" +
                                   LoopConfig(2)),
                       "--domain", std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  auto scene = LoadBuiltinScene("supermarket-shelf");
  ASSERT_TRUE(scene.ok()) << scene.status();
  std::vector<double> floor_tops;
  for (const auto& f : scene->furniture) {
    if (f.class_name == "ShelfFloor") floor_tops.push_back(f.X_WF.translation().z() + 0.01);
  }
  Updates floors;
  auto scan = c->Scan("(an object (type 'ShelfFloor'))",
                      [&](const client::ObjectAnswer& o) { floors.Add(o); });
  ASSERT_TRUE(floors.WaitFor(3)) << daemon.Output();
  const client::QueryResult end = scan->Stop(Scaled(5s));
  ASSERT_TRUE(end.ok()) << end.status_message;
  EXPECT_NE(end.status_message.find("frames of the scanning pipeline"), std::string::npos)
      << end.status_message;
  {
    std::lock_guard lock(floors.mu);
    for (const auto& o : floors.seen) {
      EXPECT_EQ(o.class_name, "ShelfFloor") << o.id;
      ASSERT_TRUE(o.pose_world.has_value()) << o.id;
      double nearest = 1e9;
      for (double z : floor_tops) nearest = std::min(nearest, std::abs(z - o.pose_world->z));
      EXPECT_LT(nearest, 0.02) << "#" << o.id << " at z " << o.pose_world->z;
    }
  }
  // Facings in view: the front product of each, its row's length, its article number.
  const std::map<std::string, std::string> article = {
      {"Can", "AN1003"}, {"CerealBox", "AN1002"}, {"PastaBox", "AN1005"}, {"TeaBox", "AN1004"}};
  int checked = 0;
  for (const char* id :
       {"can#5", "can#6", "can#7", "cereal#1", "cereal#2", "pasta#2", "pasta#3", "tea#0"}) {
    const auto* front = scene->FindObject(id);
    ASSERT_NE(front, nullptr) << id;
    int rows = 0;
    for (const auto& o : scene->objects) rows += o.id.substr(0, o.id.find('/')) == id;
    const auto& p = front->X_WO.translation();
    char query[200];
    std::snprintf(query, sizeof query,
                  "(an object (type '%s') (pose (%.3f 0.1 %.3f)) (width %.1f cm))",
                  article.at(front->class_name).c_str(), p.x(), p.z() - front->extent_m.z() / 2,
                  100 * front->extent_m.x() + 0.6);
    const client::QueryResult counted = c->Count(query, Scaled(10s));
    ASSERT_TRUE(counted.ok()) << query << ": " << counted.status_message;
    EXPECT_EQ(static_cast<int>(counted.objects.size()), rows)
        << id << ": " << counted.status_message;
    EXPECT_EQ(counted.status_message,
              std::to_string(rows) +
                  " counted in the facing by volume (FacingCount, planned: DepthToCloud, "
                  "OrganizedNormals, FacingCount)")
        << id << ": " << counted.status_message;
    for (const auto& product : counted.objects) {  // in its row, one behind the other
      EXPECT_EQ(product.class_name, article.at(front->class_name)) << id;
      ASSERT_TRUE(product.pose_world.has_value()) << id;
      EXPECT_NEAR(product.pose_world->x, p.x(), 0.02) << id;
      EXPECT_GT(product.pose_world->y, 0.1) << id;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 8);
  // The CLI: the same count, printed; and in the paper's own words through `sherlock query`
  // (a pose with its orientation, the width in metres).
  const auto* can = scene->FindObject("can#6");
  const double can_x = can->X_WO.translation().x();
  std::string out;
  char query[200];
  std::snprintf(query, sizeof query,
                "(an object (type 'AN1003') (pose (%.3f 0.1 0.9)) (width 7 cm))", can_x);
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "count", query, "--domain", std::to_string(domain),
                        "--timeout-ms", TimeoutMs(10s)},
                       out, Scaled(30s).count()),
            0)
      << out;
  EXPECT_NE(out.find("3 objects: 3 counted in the facing by volume"), std::string::npos) << out;
  std::snprintf(query, sizeof query,
                "(count (object (detect (an object ((type 'AN1003') (pose (%.3f 0.1 0.9 0 0 0 1)) "
                "(width 0.07))))))",
                can_x);
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "query", query, "--domain", std::to_string(domain),
                        "--timeout-ms", TimeoutMs(10s)},
                       out, Scaled(30s).count()),
            0)
      << out;
  EXPECT_NE(out.find("3 counted in the facing by volume"), std::string::npos) << out;
  // A facing the camera does not see is refused naming it, not counted as empty.
  const client::QueryResult away =
      c->Count("(an object (type 'AN1003') (pose (3.0 0.1 0.9)) (width 7 cm))", Scaled(10s));
  EXPECT_EQ(away.status_code, static_cast<int>(StatusCode::kNotFound)) << away.status_message;
  EXPECT_EQ(away.status_message.rfind("FacingCount: the facing at (3.000 0.100 0.900) is not in "
                                      "view (the shelf front seen spans ",
                                      0),
            0u)
      << away.status_message;
  EXPECT_TRUE(away.objects.empty());
}

}  // namespace
}  // namespace sherlock
