#include "engine/sources/episode_source.h"

#include <gtest/gtest.h>

#include "engine/scene/builtin_scenes.h"
#include "engine/scene/scene_yaml.h"

namespace sherlock {
namespace {

bool Listed(const Frame& frame, const std::string& class_name) {
  for (const auto& o : frame.ground_truth->objects) {
    if (o.class_name == class_name) return true;
  }
  return false;
}

TEST(EpisodeSource, PlaysTheBreakfastEpisodeWithEventsAndBlur) {
  auto scene = LoadBuiltinScene("breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource source(*scene, {}, 1'000'000'000);
  EXPECT_EQ(source.Describe(), "scene breakfast episode");
  int frames = 0;
  bool saw_milk_absent = false, saw_milk = false, saw_spoon_gone = false;
  double max_motion = 0;
  Eigen::Isometry3d last_pose = Eigen::Isometry3d::Identity();
  while (true) {
    auto frame = source.Next();
    if (!frame.ok()) {
      EXPECT_EQ(frame.status().code(), StatusCode::kOutOfRange);
      break;
    }
    const Frame& f = **frame;
    EXPECT_EQ(f.stamp_ns, 1'000'000'000 + frames * 100'000'000LL);
    const double t = frames / 10.0;
    if (t < 2.0) saw_milk_absent |= !Listed(f, "MilkCarton");
    if (t >= 2.0) saw_milk |= Listed(f, "MilkCarton");
    if (t >= 8.0) saw_spoon_gone |= !Listed(f, "Spoon");
    if (t >= 8.0) {
      EXPECT_FALSE(Listed(f, "Spoon"));
    }
    if (frames > 0) max_motion = std::max(max_motion, ImageMotionPx(last_pose, *f.X_WC, 525));
    last_pose = *f.X_WC;
    ++frames;
  }
  EXPECT_EQ(frames, 121);
  EXPECT_TRUE(saw_milk_absent && saw_milk && saw_spoon_gone);
  EXPECT_GT(max_motion, 100);  // the fast head move
}

TEST(EpisodeSource, SameSceneGivesSameFrames) {
  auto scene = LoadBuiltinScene("chemistry-lab");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource a(*scene), b(*scene);
  for (int i = 0; i < 3; ++i) {
    auto fa = a.Next(), fb = b.Next();
    ASSERT_TRUE(fa.ok() && fb.ok());
    EXPECT_TRUE((*fa)->rgb == (*fb)->rgb);
  }
}

}  // namespace
}  // namespace sherlock

namespace sherlock {
namespace {

TEST(EpisodeSource, LoopsFromTheDescribedSceneWithStampsGoingOn) {
  auto scene = ParseSceneYaml(R"(
name: tiny
supports:
  - {id: t, kind: table, center: [0, 0.3], size: [1, 0.6]}
objects:
  - {id: cup, class: Cup, kind: cup, color: red, diameter: 0.08, height: 0.1, at: [0, 0.3]}
episode:
  rate_hz: 10
  duration_s: 0.2
  trajectory: [{t: 0, position: [0, -0.6, 1.4], look_at: [0, 0.3, 0.75]}]
  events: [{t: 0.1, action: remove, object: cup}]
)",
                              "tiny.yaml");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EpisodeSource once(*scene);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(once.Next().ok());
  EXPECT_EQ(once.Next().status().code(), StatusCode::kOutOfRange);
  EpisodeSource looping(*scene, {}, 0, /*loop=*/true);
  for (int i = 0; i < 7; ++i) {
    auto frame = looping.Next();
    ASSERT_TRUE(frame.ok()) << frame.status();
    EXPECT_EQ((*frame)->stamp_ns, i * 100'000'000LL);
    EXPECT_EQ(Listed(**frame, "Cup"), i % 3 == 0) << "frame " << i;
  }
}

}  // namespace
}  // namespace sherlock
