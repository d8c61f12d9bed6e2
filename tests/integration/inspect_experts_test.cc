// Inspect through sherlockd and the client runs the experts its plan names (issue 9's inspect
// planning): the daemon's continuous pipeline classifies (VfhDescriptor, Classifier), so the
// belief state fuses each object's class; an inspect of a cylindrical container's volume then
// runs the cylinder fitter, of its opening the circle fit at its top, of a cup's grasp points its
// handle detector, and :keypoints/:sift the keypoint descriptors, each answering what it
// measured. Sizes and places are the scenes' ground truth (config/scenes/*.yaml).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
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
using testing::ClassifyingPipeline;
using ::testing::HasSubstr;
using testing::Scaled;
using testing::TestDomain;
using testing::WriteConfig;

struct Daemon {
  explicit Daemon(const std::string& scene)
      : domain(TestDomain(scene == "breakfast" ? 0 : 1)),
        process({BinaryPath("sherlockd"), "--config",
                 WriteConfig("source: {type: scene, scene: " + scene +
                             ", cached_frames: 2}\npipeline: " + ClassifyingPipeline() + "\n" +
                             testing::LoopConfig(2)),
                 "--domain", std::to_string(domain)}),
        client(testing::Connect(domain)) {}
  int domain;
  ChildProcess process;
  std::unique_ptr<client::Client> client;
};

// The believed object of `class_name` nearest (x, y), once the belief state has confirmed it.
std::optional<client::ObjectAnswer> WaitForObject(client::Client& c, const std::string& class_name,
                                                  double x, double y) {
  const auto deadline = std::chrono::steady_clock::now() + Scaled(60s);
  while (std::chrono::steady_clock::now() < deadline) {
    const auto all = c.Query("(detect (an object))", Scaled(10s));
    std::optional<client::ObjectAnswer> best;
    double best_m = 0.1;
    for (const auto& o : all.objects) {
      if (o.class_name != class_name || !o.pose_world) continue;
      const double d = std::hypot(o.pose_world->x - x, o.pose_world->y - y);
      if (d < best_m) best_m = d, best = o;
    }
    if (best) return best;
    std::this_thread::sleep_for(250ms);
  }
  return std::nullopt;
}

// The numbers inside "(key ...)" of an expert's answer, nested lists flattened:
// Numbers("(points (1 2 3) (4 5 6))", "points") is {1, 2, 3, 4, 5, 6}.
std::vector<double> Numbers(const std::string& text, const std::string& key) {
  std::vector<double> out;
  size_t i = text.find("(" + key + " ");
  if (i == std::string::npos) return out;
  i += key.size() + 2;
  std::string word;
  for (int depth = 1; i < text.size() && depth > 0; ++i) {
    const char ch = text[i];
    if (ch == '(' || ch == ')' || ch == ' ') {
      if (!word.empty()) out.push_back(std::stod(word));
      word.clear();
      depth += ch == '(' ? 1 : ch == ')' ? -1 : 0;
    } else {
      word += ch;
    }
  }
  return out;
}

const client::Annotation* Inspected(const client::ObjectAnswer& o, const std::string& name) {
  for (const auto& a : o.inspected) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

TEST(InspectExpertsTest, ACupsGraspPointsAreOnItsHandleAndItsVolumeAndOpeningFitItsCylinder) {
  Daemon d("breakfast");
  ASSERT_NE(d.client, nullptr) << d.process.Output();
  // The cup: diameter 0.08 m, height 0.095 m, standing at (0.32, 0.42) on the 0.85 m counter.
  const auto cup = WaitForObject(*d.client, "Cup", 0.32, 0.42);
  ASSERT_TRUE(cup.has_value()) << "no Cup believed\n" << d.process.Output();
  const auto r = d.client->Inspect(cup->id, {"grasp-points", "volume", "opening"}, Scaled(30s));
  ASSERT_TRUE(r.ok()) << r.status_message;
  EXPECT_THAT(r.status_message, HasSubstr("SacModelFitter"));
  EXPECT_THAT(r.status_message, HasSubstr("CupHandle"));
  EXPECT_THAT(r.status_message, HasSubstr("ContainerOpening"));
  ASSERT_EQ(r.objects.size(), 1u);
  const auto& o = r.objects[0];
  ASSERT_EQ(o.inspected.size(), 3u);

  const client::Annotation* grasp = Inspected(o, "grasp-points");
  ASSERT_NE(grasp, nullptr);
  EXPECT_THAT(grasp->value, HasSubstr("(on handle)"));
  const std::vector<double> p = Numbers(grasp->value, "points");
  ASSERT_GE(p.size(), 3u) << grasp->value;
  // The handle stands off the cup's side: outside its 4 cm radius, within 10 cm of its axis,
  // between its foot and its rim.
  const double off_axis = std::hypot(p[0] - 0.32, p[1] - 0.42);
  EXPECT_GT(off_axis, 0.04) << grasp->value;
  EXPECT_LT(off_axis, 0.10) << grasp->value;
  EXPECT_GT(p[2], 0.85) << grasp->value;
  EXPECT_LT(p[2], 0.85 + 0.095) << grasp->value;

  // Volume of the fitted cylinder, pi r^2 h = 4.78e-4 m^3.
  const client::Annotation* volume = Inspected(o, "volume");
  ASSERT_NE(volume, nullptr);
  EXPECT_NEAR(std::stod(volume->value), M_PI * 0.04 * 0.04 * 0.095, 0.25 * 4.78e-4)
      << volume->value;

  // The opening: a circle of the cup's radius at its rim, facing up.
  const client::Annotation* opening = Inspected(o, "opening");
  ASSERT_NE(opening, nullptr);
  const std::vector<double> centre = Numbers(opening->value, "center");
  const std::vector<double> normal = Numbers(opening->value, "normal");
  const std::vector<double> radius = Numbers(opening->value, "radius");
  ASSERT_EQ(centre.size(), 3u) << opening->value;
  ASSERT_EQ(normal.size(), 3u) << opening->value;
  ASSERT_EQ(radius.size(), 1u) << opening->value;
  EXPECT_NEAR(centre[0], 0.32, 0.02) << opening->value;
  EXPECT_NEAR(centre[1], 0.42, 0.02) << opening->value;
  EXPECT_NEAR(centre[2], 0.85 + 0.095, 0.015) << opening->value;
  EXPECT_GT(normal[2], 0.95) << opening->value;
  EXPECT_NEAR(radius[0], 0.04, 0.008) << opening->value;

  // Keypoint descriptors: ORB's 32-byte and SIFT's 128-byte ones, each its own expert.
  const auto k = d.client->Inspect(cup->id, {"keypoints", "sift"}, Scaled(30s));
  ASSERT_TRUE(k.ok()) << k.status_message;
  EXPECT_THAT(k.status_message, HasSubstr("OrbKeypoints, SiftKeypoints"));
  ASSERT_EQ(k.objects.size(), 1u);
  const client::Annotation* orb = Inspected(k.objects[0], "keypoints");
  const client::Annotation* sift = Inspected(k.objects[0], "sift");
  ASSERT_NE(orb, nullptr);
  ASSERT_NE(sift, nullptr);
  EXPECT_THAT(orb->value, HasSubstr("(descriptor-bytes 32)"));
  EXPECT_THAT(sift->value, HasSubstr("(descriptor-bytes 128)"));
  ASSERT_EQ(Numbers(orb->value, "count").size(), 1u) << orb->value;
  EXPECT_GT(Numbers(orb->value, "count")[0], 0) << orb->value;
  EXPECT_GT(Numbers(sift->value, "count")[0], 0) << sift->value;

  // A box is taken by two opposite faces; no cylinder fitter for its volume (its box's volume).
  const auto box = WaitForObject(*d.client, "CerealBox", -0.38, 0.42);
  ASSERT_TRUE(box.has_value());
  const auto b = d.client->Inspect(box->id, {"grasp-points", "volume"}, Scaled(30s));
  ASSERT_TRUE(b.ok()) << b.status_message;
  EXPECT_THAT(b.status_message, HasSubstr("measured by BoxGraspPoints on the latest frame"));
  ASSERT_EQ(b.objects.size(), 1u);
  const client::Annotation* faces = Inspected(b.objects[0], "grasp-points");
  ASSERT_NE(faces, nullptr);
  EXPECT_THAT(faces->value, HasSubstr("(on faces)"));
  EXPECT_EQ(Numbers(faces->value, "points").size(), 6u) << faces->value;
  // Without experts the belief state answers, as before.
  const auto seen = d.client->Inspect(cup->id, {"last-seen", "color"}, Scaled(10s));
  ASSERT_TRUE(seen.ok()) << seen.status_message;
  EXPECT_EQ(seen.status_message, "from the belief state");
  // An unknown object is not there: nothing matched (exit 1, as the README says), not a refusal.
  std::string out;
  EXPECT_EQ(testing::RunCommand({BinaryPath("sherlock"), "query", "(inspect #obj-999 :volume)",
                                 "--domain", std::to_string(d.domain)},
                                out),
            1)
      << out;
  EXPECT_EQ(testing::RunCommand({BinaryPath("sherlock"), "query", "(inspect #obj-999 :volume)",
                                 "--json", "--domain", std::to_string(d.domain)},
                                out),
            1)
      << out;
  // A keyword no expert serves is refused by name.
  const auto refused = d.client->Inspect(cup->id, {"smell"}, Scaled(10s));
  EXPECT_EQ(refused.status_code, static_cast<int>(StatusCode::kFailedPrecondition));
  EXPECT_THAT(refused.status_message, HasSubstr(":smell"));
}

TEST(InspectExpertsTest, ABottlesVolumeIsItsCylindersAndItsOpeningIsAtItsTop) {
  Daemon d("chemistry-lab");
  ASSERT_NE(d.client, nullptr) << d.process.Output();
  // bottle_blue: diameter 0.07 m, height 0.2 m, at (-0.4, 0.45) on the 0.9 m bench, capped.
  const auto bottle = WaitForObject(*d.client, "Bottle", -0.4, 0.45);
  ASSERT_TRUE(bottle.has_value()) << "no Bottle believed\n" << d.process.Output();
  const auto r = d.client->Inspect(bottle->id, {"volume", "opening"}, Scaled(30s));
  ASSERT_TRUE(r.ok()) << r.status_message;
  EXPECT_EQ(r.status_message, "measured by SacModelFitter, ContainerOpening on the latest frame");
  ASSERT_EQ(r.objects.size(), 1u);
  const client::Annotation* volume = Inspected(r.objects[0], "volume");
  ASSERT_NE(volume, nullptr);
  const double truth_m3 = M_PI * 0.035 * 0.035 * 0.2;
  EXPECT_NEAR(std::stod(volume->value), truth_m3, 0.2 * truth_m3) << volume->value;
  // The box's volume (what the belief state says) is not what the fitter measured.
  EXPECT_NE(volume->value, bottle->Value("volume").value_or("")) << volume->value;
  const client::Annotation* opening = Inspected(r.objects[0], "opening");
  ASSERT_NE(opening, nullptr);
  const std::vector<double> centre = Numbers(opening->value, "center");
  ASSERT_EQ(centre.size(), 3u) << opening->value;
  EXPECT_NEAR(centre[0], -0.4, 0.02) << opening->value;
  EXPECT_NEAR(centre[1], 0.45, 0.02) << opening->value;
  EXPECT_NEAR(centre[2], 0.9 + 0.2, 0.015) << opening->value;
  const std::vector<double> radius = Numbers(opening->value, "radius");
  ASSERT_EQ(radius.size(), 1u) << opening->value;
  EXPECT_GT(radius[0], 0.005) << opening->value;
  EXPECT_LT(radius[0], 0.035) << opening->value;  // the neck, narrower than the body
  // What was measured is added to the object in the belief state: from the next frame on the
  // world topic carries it, and it is the answer while the experts cannot measure it again.
  std::optional<std::string> kept;
  for (const auto give_up = std::chrono::steady_clock::now() + Scaled(20s);
       !kept && std::chrono::steady_clock::now() < give_up; std::this_thread::sleep_for(200ms)) {
    const auto world = d.client->ReadWorld(Scaled(3s));
    if (!world.ok()) continue;
    for (const auto& o : world.value()) {
      if (o.id == bottle->id) kept = o.Value("inspected.volume");
    }
  }
  ASSERT_TRUE(kept.has_value()) << "the world topic never showed the bottle's measured volume";
  EXPECT_EQ(*kept, volume->value);
  // Its blue cap: a part CapDetector finds at the top of the fitted cylinder.
  const auto c = d.client->Inspect(bottle->id, {"cap"}, Scaled(30s));
  ASSERT_TRUE(c.ok()) << c.status_message;
  EXPECT_EQ(c.status_message, "measured by SacModelFitter, CapDetector on the latest frame");
  ASSERT_EQ(c.objects.size(), 1u);
  const client::Annotation* cap = Inspected(c.objects[0], "cap");
  ASSERT_NE(cap, nullptr);
  const std::vector<double> at = Numbers(cap->value, "center");
  ASSERT_EQ(at.size(), 3u) << cap->value;
  EXPECT_NEAR(at[0], -0.4, 0.03) << cap->value;
  EXPECT_NEAR(at[1], 0.45, 0.03) << cap->value;
  EXPECT_GT(at[2], 0.9 + 0.2 * 0.6) << cap->value;
  EXPECT_LT(at[2], 0.9 + 0.2 + 0.01) << cap->value;
}

}  // namespace
}  // namespace sherlock
