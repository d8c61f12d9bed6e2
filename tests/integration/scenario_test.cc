// The paper's scenarios (issue 9) end to end through sherlockd and the client library, on the
// built-in scenes. Every expectation is the scene's ground truth (config/scenes/*.yaml, loaded
// here as the daemon loads it): positions within a tolerance, classes; never an id or a count
// the daemon happened to give. The bottle's opening (the chemistry lab's pipetting) is
// InspectExpertsTest's; the supermarket's scan and count are TaskTest's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <thread>
#include <tuple>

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
using testing::Scaled;
using testing::TestDomain;
using testing::WriteConfig;

// sherlockd on a built-in scene's default view, and the scene as its ground truth.
struct Scenario {
  explicit Scenario(const std::string& scene_name)
      : domain(TestDomain()),
        process({BinaryPath("sherlockd"), "--config",
                 WriteConfig("source: {type: scene, scene: " + scene_name +
                             ", cached_frames: 2}\npipeline: " + ClassifyingPipeline() +
                             "\nqueries: {workers: 2}\n" + LoopConfig(2)),
                 "--domain", std::to_string(domain)}),
        client(testing::Connect(domain)) {
    auto loaded = LoadBuiltinScene(scene_name);
    EXPECT_TRUE(loaded.ok()) << loaded.status();
    if (loaded.ok()) scene = std::move(loaded).value();
  }
  // The ground truth's object `id`; the test fails when the scene has none.
  const SceneObject& Truth(const std::string& id) {
    const SceneObject* o = scene.FindObject(id);
    EXPECT_NE(o, nullptr) << scene.name << " has no object " << id;
    static const SceneObject none;
    return o == nullptr ? none : *o;
  }
  int domain;
  ChildProcess process;
  std::unique_ptr<client::Client> client;
  Scene scene;
};

// Distance in the counter's plane (x, y) between a pose and a ground-truth position.
double PlanarDistance(const client::Pose& p, const Eigen::Vector3d& truth_W) {
  return std::hypot(p.x - truth_W.x(), p.y - truth_W.y());
}

bool IsNear(const std::optional<client::Pose>& p, const SceneObject& truth, double tolerance_m) {
  return p.has_value() && PlanarDistance(*p, truth.X_WO.translation()) < tolerance_m;
}

// The believed object (world topic) within `tolerance_m` of `truth`, once it is confirmed.
std::optional<client::WorldObject> WaitForBelieved(client::Client& c, const SceneObject& truth,
                                                   double tolerance_m = 0.05) {
  for (const auto give_up = std::chrono::steady_clock::now() + Scaled(60s);
       std::chrono::steady_clock::now() < give_up; std::this_thread::sleep_for(250ms)) {
    const auto world = c.ReadWorld(Scaled(3s));
    if (!world.ok()) continue;
    for (const auto& o : world.value()) {
      if (IsNear(o.pose_world, truth, tolerance_m)) return o;
    }
  }
  return std::nullopt;
}

// The green cereal box (a KnusperHonig, which the ontology says is a Cereal, so Food) answers
// three descriptions of it, as one object; it is the only food on the table (the juice and the
// milk are drinks).
TEST(TableSettingScenario, TheGreenCerealBoxIsOneObjectByShapeAndColourByClassAndByType) {
  Scenario s("breakfast");
  ASSERT_NE(s.client, nullptr) << s.process.Output();
  const SceneObject& cereal = s.Truth("cereal");
  const auto believed = WaitForBelieved(*s.client, cereal);
  ASSERT_TRUE(believed.has_value()) << "the cereal box was never believed\n" << s.process.Output();
  for (const char* query :
       {"(detect (an object (shape box) (color green)))",
        "(detect (an object (class 'KnusperHonig')))", "(detect (an object (type 'Food')))"}) {
    SCOPED_TRACE(query);
    const client::QueryResult r = s.client->Query(query, Scaled(20s));
    ASSERT_TRUE(r.ok()) << r.status_message;
    ASSERT_EQ(r.objects.size(), 1u) << Describe(r);
    EXPECT_EQ(r.objects[0].id, believed->id) << Describe(r);
    EXPECT_TRUE(IsNear(r.objects[0].pose_world, cereal, 0.05)) << Describe(r);
  }
}

// The glass (no depth inside its outline) and the knife (1.2 cm high) are below what the
// continuous pipeline segments: the belief state has neither. A query for them plans the expert
// that finds them (TransparentObjects, FlatObjects) and answers them where they are. "All
// cutlery" by type is the knife and the spoon.
TEST(TableSettingScenario, TheGlassAndTheKnifeAreFoundOnlyWhenAskedForAndAllCutleryByType) {
  Scenario s("breakfast");
  ASSERT_NE(s.client, nullptr) << s.process.Output();
  const SceneObject& glass = s.Truth("glass");
  const SceneObject& knife = s.Truth("knife");
  const SceneObject& spoon = s.Truth("spoon");
  // The belief state once it holds the objects the 3D clusters find (the cup beside them).
  ASSERT_TRUE(WaitForBelieved(*s.client, s.Truth("cup")).has_value()) << s.process.Output();
  const auto world = s.client->ReadWorld(Scaled(3s));
  ASSERT_TRUE(world.ok()) << world.error().message;
  for (const auto& o : world.value()) {
    EXPECT_FALSE(IsNear(o.pose_world, glass, 0.05)) << "the glass is believed: #" << o.id;
    EXPECT_FALSE(IsNear(o.pose_world, knife, 0.05)) << "the knife is believed: #" << o.id;
  }

  const client::QueryResult glasses =
      s.client->Query("(detect (an object (type 'Glass')))", Scaled(20s));
  ASSERT_TRUE(glasses.ok()) << glasses.status_message;
  EXPECT_NE(glasses.status_message.find("planned pipeline"), std::string::npos)
      << glasses.status_message;
  ASSERT_EQ(glasses.objects.size(), 1u) << Describe(glasses);
  EXPECT_TRUE(IsNear(glasses.objects[0].pose_world, glass, 0.04)) << Describe(glasses);
  EXPECT_EQ(glasses.objects[0].class_name, "Glass") << Describe(glasses);

  // The knife, flat, where it lies, and nothing else (the spoon, as blue and flat, is a Spoon).
  const client::QueryResult knives =
      s.client->Query("(detect (an object (type 'Knife')))", Scaled(20s));
  ASSERT_TRUE(knives.ok()) << knives.status_message;
  ASSERT_EQ(knives.objects.size(), 1u) << Describe(knives);
  EXPECT_TRUE(IsNear(knives.objects[0].pose_world, knife, 0.04)) << Describe(knives);
  EXPECT_EQ(knives.objects[0].class_name, "Knife") << Describe(knives);
  EXPECT_EQ(knives.objects[0].Value("shape").value_or(""), "flat") << Describe(knives);

  // All cutlery: the knife and the spoon, one answer each, of a class below Cutlery.
  const client::QueryResult cutlery =
      s.client->Query("(detect (an object (type 'Cutlery')))", Scaled(20s));
  ASSERT_TRUE(cutlery.ok()) << cutlery.status_message;
  EXPECT_EQ(cutlery.objects.size(), 2u) << Describe(cutlery);
  for (const SceneObject* t : {&knife, &spoon}) {
    int near = 0;
    for (const auto& o : cutlery.objects) {
      if (!IsNear(o.pose_world, *t, 0.04)) continue;
      ++near;
      EXPECT_TRUE(o.class_name == "Knife" || o.class_name == "Spoon") << Describe(cutlery);
    }
    EXPECT_EQ(near, 1) << t->id << ": " << Describe(cutlery);
  }
}

// The spoon (16 x 3.5 cm) and the knife (18 x 2 cm) are both blue and flat: each is asked for by
// its own class, and each answer is that one object where the ground truth has it. The spoon is
// believed (a 3D cluster of its own) and classified by the continuous pipeline; the knife only
// FlatObjects finds. Asked first, the spoon is answered from a belief state that has not been
// asked about cutlery yet.
TEST(TableSettingScenario, TheSpoonIsTheOnlySpoonAndTheKnifeTheOnlyKnife) {
  Scenario s("breakfast");
  ASSERT_NE(s.client, nullptr) << s.process.Output();
  ASSERT_TRUE(WaitForBelieved(*s.client, s.Truth("spoon")).has_value()) << s.process.Output();
  for (const auto& [query, id, cls] : {std::tuple<const char*, const char*, const char*>{
                                           "(detect (an object (type 'Spoon')))", "spoon", "Spoon"},
                                       {"(detect (an object (type 'Knife')))", "knife", "Knife"}}) {
    SCOPED_TRACE(query);
    const SceneObject& truth = s.Truth(id);
    const client::QueryResult r = s.client->Query(query, Scaled(20s));
    ASSERT_TRUE(r.ok()) << r.status_message;
    ASSERT_EQ(r.objects.size(), 1u) << Describe(r);
    EXPECT_TRUE(IsNear(r.objects[0].pose_world, truth, 0.04)) << Describe(r);
    EXPECT_EQ(r.objects[0].class_name, cls) << Describe(r);
  }
}

// The ground truth's handles (their centres in the world), left to right as the robot facing the
// counter sees them (x growing): drawer_1 to drawer_3 of the breakfast map.
std::vector<Eigen::Vector3d> HandlesLeftToRight(const Scene& scene) {
  std::vector<Eigen::Vector3d> handles_W;
  for (const auto& f : scene.furniture) {
    if (f.class_name == "Handle") handles_W.push_back(f.X_WF.translation());
  }
  std::sort(handles_W.begin(), handles_W.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() < b.x(); });
  return handles_W;
}

// The drawers under the counter are opened by their handles: a query for handles plans the
// handle detector, whose answers are the ground truth's handles.
TEST(TableSettingScenario, TheHandlesOfTheDrawers) {
  Scenario s("breakfast");
  ASSERT_NE(s.client, nullptr) << s.process.Output();
  const std::vector<Eigen::Vector3d> handles_W = HandlesLeftToRight(s.scene);
  ASSERT_EQ(handles_W.size(), 3u) << "the breakfast counter has three drawers";
  ASSERT_TRUE(WaitForBelieved(*s.client, s.Truth("cereal")).has_value()) << s.process.Output();
  const client::QueryResult r =
      s.client->Query("(detect (an object (type 'Handle')))", Scaled(20s));
  ASSERT_TRUE(r.ok()) << r.status_message;
  EXPECT_NE(r.status_message.find("planned pipeline"), std::string::npos) << r.status_message;
  std::set<size_t> found;
  for (const auto& o : r.objects) {
    EXPECT_EQ(o.class_name, "Handle") << Describe(r);
    ASSERT_TRUE(o.pose_world.has_value()) << Describe(r);
    size_t nearest = 0;
    double nearest_m = 1e9;
    for (size_t k = 0; k < handles_W.size(); ++k) {
      const double d = std::hypot(
          o.pose_world->x - handles_W[k].x(),
          std::hypot(o.pose_world->y - handles_W[k].y(), o.pose_world->z - handles_W[k].z()));
      if (d < nearest_m) nearest_m = d, nearest = k;
    }
    EXPECT_LT(nearest_m, 0.04) << "#" << o.id << " is no handle: " << Describe(r);
    EXPECT_TRUE(found.insert(nearest).second) << "two answers for one handle: " << Describe(r);
  }
  EXPECT_EQ(found.size(), handles_W.size()) << Describe(r);
}

// "Where is the handle of drawer 3": the breakfast scene's semantic map
// (config/maps/breakfast.yaml) holds the counter's drawers, numbered left to right as the robot
// facing the counter sees them (x growing), and Location puts a handle on the drawer whose front it
// sticks out of. So a robot programmer asks for the handle on drawer_3 by the map's name and gets
// the rightmost of the ground truth's handles, and no other; by the drawers' category, all three,
// once each. No answer may be anything but a true handle: HandleDetector once took a piece of the
// counter top's front edge (x 0.36, z 0.81, over drawer 3) for a handle on one of the daemon's
// frames.
TEST(TableSettingScenario, TheHandleOfDrawerThreeIsTheRightmostHandle) {
  Scenario s("breakfast");
  ASSERT_NE(s.client, nullptr) << s.process.Output();
  const std::vector<Eigen::Vector3d> handles_W = HandlesLeftToRight(s.scene);
  ASSERT_EQ(handles_W.size(), 3u) << "the breakfast counter has three drawers";
  ASSERT_TRUE(WaitForBelieved(*s.client, s.Truth("cereal")).has_value()) << s.process.Output();
  // The ground-truth handle (index) within 4 cm of `o`, or -1: no handle.
  const auto handle_at = [&](const client::ObjectAnswer& o) {
    if (!o.pose_world) return -1;
    for (size_t k = 0; k < handles_W.size(); ++k) {
      const Eigen::Vector3d p(o.pose_world->x, o.pose_world->y, o.pose_world->z);
      if ((p - handles_W[k]).norm() < 0.04) return static_cast<int>(k);
    }
    return -1;
  };
  int no_handle = 0;
  for (int drawer = 1; drawer <= 3; ++drawer) {
    const std::string query =
        "(detect (an object (type 'Handle') (location on drawer_" + std::to_string(drawer) + ")))";
    SCOPED_TRACE(query);
    const client::QueryResult r = s.client->Query(query, Scaled(20s));
    ASSERT_TRUE(r.ok()) << r.status_message;
    int of_the_drawer = 0;
    for (const auto& o : r.objects) {
      EXPECT_EQ(o.class_name, "Handle") << Describe(r);
      const int k = handle_at(o);
      if (k < 0) {
        ++no_handle;
        continue;
      }
      EXPECT_EQ(k + 1, drawer) << "#" << o.id << " is another drawer's handle: " << Describe(r);
      of_the_drawer += k + 1 == drawer;
    }
    EXPECT_EQ(of_the_drawer, 1) << Describe(r);
  }
  const client::QueryResult all = s.client->Query(
      "(detect (an object (type 'Handle') (location on (category Drawer))))", Scaled(20s));
  ASSERT_TRUE(all.ok()) << all.status_message;
  std::vector<int> found(handles_W.size(), 0);
  for (const auto& o : all.objects) {
    const int k = handle_at(o);
    if (k < 0) {
      ++no_handle;
      continue;
    }
    ++found[k];
  }
  EXPECT_EQ(found, (std::vector<int>{1, 1, 1})) << Describe(all);
  EXPECT_EQ(no_handle, 0) << "answers to the drawer handle queries that are no handle";
}

}  // namespace
}  // namespace sherlock
