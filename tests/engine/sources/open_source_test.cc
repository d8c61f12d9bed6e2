#include "engine/sources/open_source.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/sources/single_frame_source.h"

namespace sherlock {
namespace {

TEST(OpenFrameSource, OpensEveryKindOfInput) {
  auto scene = OpenFrameSource("scene:breakfast");
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ((*scene)->Describe(), "scene breakfast episode");
  const std::string sample = std::string(SHERLOCK_DATA_DIR) + "/robosherlock-sample";
  auto folder = OpenFrameSource(sample, /*loop=*/true);
  ASSERT_TRUE(folder.ok()) << folder.status();
  auto a = (*folder)->Next(), b = (*folder)->Next();
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ((*b)->stamp_ns - (*a)->stamp_ns, 100'000'000);
  auto pcd = OpenFrameSource(std::string(SHERLOCK_DATA_DIR) + "/mosd-learn/learn3.pcd");
  ASSERT_TRUE(pcd.ok()) << pcd.status();
  ASSERT_TRUE((*pcd)->Next().ok());
  EXPECT_EQ((*pcd)->Next().status().code(), StatusCode::kOutOfRange);
}

TEST(LoadOneFrame, RendersTheDefaultViewOfAScene) {
  auto frame = LoadOneFrame("scene:supermarket-shelf");
  ASSERT_TRUE(frame.ok()) << frame.status();
  EXPECT_EQ((*frame)->sensor_id, "scene:supermarket-shelf");
  ASSERT_NE((*frame)->ground_truth, nullptr);
  EXPECT_GT((*frame)->ground_truth->objects.size(), 20u);
}

// A seed renders the scene as the synthetic evaluation does: another noise draw than the scene's
// own seed, the same one twice; a seed for a file is refused by name.
// The depth image's bytes (NaN where there is no depth: compared as bytes, not as floats).
std::string DepthBytes(const Frame& frame) {
  return std::string(reinterpret_cast<const char*>(frame.depth_m.data()),
                     frame.depth_m.size() * sizeof(float));
}

TEST(LoadOneFrame, ASeedRendersAnotherNoiseDraw) {
  auto own = LoadOneFrame("scene:breakfast");
  auto a = LoadOneFrame("scene:breakfast", 101);
  auto b = LoadOneFrame("scene:breakfast", 101);
  ASSERT_TRUE(own.ok() && a.ok() && b.ok());
  EXPECT_NE(DepthBytes(**own), DepthBytes(**a));
  EXPECT_EQ(DepthBytes(**a), DepthBytes(**b));
  auto file = LoadOneFrame("/no/such.pcd", 3);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.status().message().find("a render seed is for scene: inputs, not '/no/such.pcd'"),
            std::string::npos)
      << file.status();
}

}  // namespace
}  // namespace sherlock
