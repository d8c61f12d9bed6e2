// The paper's chemistry lab (issue 9) end to end through sherlockd and the client library, on
// the built-in scene: once the tube rack is believed, a query for tubes finds every tube in
// it, through the knowledge base's general rule (Tube isFoundIn some TubeRack) that makes the
// planned run search the rack's region as well. Every expectation is the scene's ground truth
// (config/scenes/chemistry-lab.yaml, loaded here as the daemon loads it). The bottle's opening
// is InspectExpertsTest's.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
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
using testing::ClassifyingPipeline;
using testing::Describe;
using testing::LoopConfig;
using testing::RunCommand;
using testing::Scaled;
using testing::TestDomain;
using testing::WriteConfig;

double Distance(const client::Pose& p, const Eigen::Vector3d& truth_W) {
  return (Eigen::Vector3d(p.x, p.y, p.z) - truth_W).norm();
}

// The believed object of class `class_name` within 5 cm (in the bench's plane) of `truth`, once
// the belief state holds it.
std::optional<client::WorldObject> WaitForBelieved(client::Client& c, const SceneObject& truth,
                                                   const std::string& class_name) {
  for (const auto give_up = std::chrono::steady_clock::now() + Scaled(60s);
       std::chrono::steady_clock::now() < give_up; std::this_thread::sleep_for(250ms)) {
    const auto world = c.ReadWorld(Scaled(3s));
    if (!world.ok()) continue;
    for (const auto& o : world.value()) {
      if (o.class_name == class_name && o.pose_world &&
          std::hypot(o.pose_world->x - truth.X_WO.translation().x(),
                     o.pose_world->y - truth.X_WO.translation().y()) < 0.05) {
        return o;
      }
    }
  }
  return std::nullopt;
}

TEST(ChemistryLabScenario, TheTubesAreFoundInTheRackOnceTheRackIsKnown) {
  const int domain = TestDomain();
  ChildProcess daemon(
      {BinaryPath("sherlockd"), "--config",
       WriteConfig("source: {type: scene, scene: chemistry-lab, cached_frames: "
                   "2}\npipeline: " +
                   ClassifyingPipeline() + "\nqueries: {workers: 2}\n" + LoopConfig(2)),
       "--domain", std::to_string(domain)});
  auto loaded = LoadBuiltinScene("chemistry-lab");
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const Scene& scene = *loaded;
  const SceneObject* rack = nullptr;
  std::vector<const SceneObject*> tubes;
  for (const SceneObject& o : scene.objects) {
    if (o.class_name == "TubeRack") rack = &o;
    if (o.class_name == "Tube") tubes.push_back(&o);
  }
  ASSERT_NE(rack, nullptr) << "the chemistry lab has no tube rack";
  ASSERT_GE(tubes.size(), 2u) << "the chemistry lab's rack holds several tubes";
  auto client = testing::Connect(domain);
  ASSERT_NE(client, nullptr) << daemon.Output();

  const auto believed = WaitForBelieved(*client, *rack, "TubeRack");
  ASSERT_TRUE(believed.has_value()) << "the rack was never believed\n" << daemon.Output();

  const client::QueryResult r = client->Query("(detect (an object (type 'Tube')))", Scaled(20s));
  ASSERT_TRUE(r.ok()) << r.status_message;
  EXPECT_NE(r.status_message.find("planned pipeline"), std::string::npos) << Describe(r);
  // One answer per tube, each within 2 cm of its tube's centre.
  EXPECT_EQ(r.objects.size(), tubes.size()) << Describe(r);
  for (const SceneObject* tube : tubes) {
    int near = 0;
    for (const auto& o : r.objects) {
      if (o.pose_world && Distance(*o.pose_world, tube->X_WO.translation()) < 0.02) ++near;
    }
    EXPECT_EQ(near, 1) << tube->id << " at " << tube->X_WO.translation().transpose() << ": "
                       << Describe(r);
  }
  // No tube is answered under the rack's id (an inspect or track of it would reach the rack),
  // and no two answers share one.
  std::set<std::string> ids;
  for (const auto& o : r.objects) {
    EXPECT_NE(o.id, believed->id) << "a tube answered as the rack: " << Describe(r);
    EXPECT_TRUE(ids.insert(o.id).second) << "two answers are #" << o.id << ": " << Describe(r);
  }

  // The plan for it (sherlock plan with the believed rack) shows the found-in rule's region.
  std::string plan;
  ASSERT_EQ(RunCommand({BinaryPath("sherlock"), "plan", "(detect (an object (type 'Tube')))",
                        "--object", believed->id + "=TubeRack"},
                       plan),
            0)
      << plan;
  EXPECT_NE(plan.find(". OrganizedClusters  ("), std::string::npos) << plan;
  EXPECT_NE(plan.find(")\n     also in #" + believed->id + " (Tube isFoundIn TubeRack)\n"),
            std::string::npos)
      << plan;
}

}  // namespace
}  // namespace sherlock
