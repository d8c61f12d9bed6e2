// The world state over DDS: sherlockd publishes its belief state; the client library and the
// CLI (`sherlock objects`, `sherlock watch`) read it. Checked against the built-in breakfast
// scene's ground truth.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "daemon_process.h"
#include "engine/scene/builtin_scenes.h"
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

// The continuous pipeline on the still breakfast scene, at a rate and annotator budget sanitized
// builds hold (LoopConfig).
std::string BreakfastConfig() {
  return "source: {type: scene, scene: breakfast, cached_frames: 2}\n" + testing::LoopConfig(2);
}

// Waits until the published world holds at least `n` objects (objects are confirmed after a few
// frames); returns the last world read.
std::vector<client::WorldObject> WaitForWorld(client::Client& c, size_t n) {
  std::vector<client::WorldObject> world;
  const auto give_up = std::chrono::steady_clock::now() + testing::Scaled(60s);
  while (std::chrono::steady_clock::now() < give_up) {
    auto w = c.ReadWorld(5s);
    if (w.ok()) world = w.value();
    if (world.size() >= n) break;
    std::this_thread::sleep_for(200ms);
  }
  return world;
}

// The scene's objects on the table when the daemon starts (the milk comes later).
std::vector<SceneObject> TableObjects() {
  auto scene = LoadBuiltinScene("breakfast");
  EXPECT_TRUE(scene.ok()) << scene.status();
  std::vector<SceneObject> out;
  for (const auto& o : scene->objects) {
    if (o.present) out.push_back(o);
  }
  return out;
}

// The scene object within 8 cm (horizontally) of `p`, or null.
const SceneObject* TruthAt(const std::vector<SceneObject>& truth, const client::Pose& p) {
  for (const auto& o : truth) {
    const Eigen::Vector3d c = o.X_WO.translation();
    if (std::hypot(c.x() - p.x, c.y() - p.y) < 0.08) return &o;
  }
  return nullptr;
}

TEST(WorldTest, TheWorldStateMatchesTheScenesGroundTruth) {
  const int domain = TestDomain();
  ChildProcess daemon({BinaryPath("sherlockd"), "--config", WriteConfig(BreakfastConfig()),
                       "--domain", std::to_string(domain)});
  auto c = Connect(domain);
  ASSERT_NE(c, nullptr) << daemon.Output();
  // The continuous pipeline (clusters on the counter) sees at least the cereal box, the juice,
  // the plate with its bowl and the cup.
  const auto world = WaitForWorld(*c, 4);
  ASSERT_GE(world.size(), 4u) << daemon.Output();
  const auto truth = TableObjects();
  std::set<std::string> ids, found;
  std::set<uint32_t> slots;
  for (const auto& o : world) {
    ids.insert(o.id);
    slots.insert(o.slot);
    EXPECT_EQ(o.id.rfind("obj-", 0), 0u) << o.id;
    EXPECT_GT(o.slot, 0u);
    EXPECT_TRUE(o.present) << o.id;
    EXPECT_GT(o.last_seen_ns, 0u) << o.id;
    ASSERT_TRUE(o.pose_world.has_value()) << o.id;
    const SceneObject* t = TruthAt(truth, *o.pose_world);
    ASSERT_NE(t, nullptr) << "#" << o.id << " at " << o.pose_world->x << " " << o.pose_world->y
                          << " matches no object of the scene";
    found.insert(t->id);
    if (t->id == "cereal") {
      EXPECT_EQ(o.Value("color").value_or("?"), "green");
    }
    if (t->id == "juice") {
      EXPECT_EQ(o.Value("color").value_or("?"), "red");
    }
  }
  EXPECT_EQ(ids.size(), world.size());
  EXPECT_EQ(slots.size(), world.size());
  EXPECT_TRUE(found.count("cereal")) << daemon.Output();
  EXPECT_TRUE(found.count("juice"));
  EXPECT_TRUE(found.count("cup"));

  // `sherlock objects --json` prints the same world.
  std::string out;
  ASSERT_EQ(
      RunCommand({BinaryPath("sherlock"), "objects", "--json", "--domain", std::to_string(domain)},
                 out),
      0)
      << out;
  const auto j = nlohmann::json::parse(out);
  std::set<std::string> cli_ids;
  for (const auto& o : j.at("objects")) cli_ids.insert(o.at("id").get<std::string>());
  EXPECT_EQ(cli_ids, ids);
  ASSERT_EQ(
      RunCommand({BinaryPath("sherlock"), "objects", "--domain", std::to_string(domain)}, out), 0);
  EXPECT_NE(out.find(std::to_string(ids.size()) + " objects believed"), std::string::npos) << out;

  // `sherlock watch --count 3 --json` prints the current world first, one JSON line per object.
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "watch", "--json", "--count", "3", "--domain",
                        std::to_string(domain)},
                       out),
            0)
      << out;
  std::istringstream lines(out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto change = nlohmann::json::parse(line);
    EXPECT_EQ(change.at("change"), "added") << line;
    EXPECT_TRUE(ids.count(change.at("id").get<std::string>())) << line;
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST(WorldTest, WatchStopsAfterItsDurationAndNamesAMissingDaemon) {
  const int domain = TestDomain();
  std::string out;
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "objects", "--timeout-ms", "300", "--domain",
                        std::to_string(domain)},
                       out),
            3);
  EXPECT_NE(out.find("no sherlockd found on DDS domain " + std::to_string(domain)),
            std::string::npos)
      << out;
  ChildProcess daemon({BinaryPath("sherlockd"), "--config",
                       WriteConfig("source: {type: scene, scene: breakfast, cached_frames: 2}\n"
                                   "pipeline: preprocessing\nrate_hz: 2\n"),
                       "--domain", std::to_string(domain)});
  ASSERT_NE(Connect(domain), nullptr) << daemon.Output();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunCommand({BinaryPath("sherlock"), "watch", "--duration", "1", "--domain",
                        std::to_string(domain)},
                       out),
            0)
      << out;
  EXPECT_GE(std::chrono::steady_clock::now() - start, 1s);
  EXPECT_EQ(out, "");  // the preprocessing pipeline finds no objects: nothing changes
}

}  // namespace
}  // namespace sherlock
