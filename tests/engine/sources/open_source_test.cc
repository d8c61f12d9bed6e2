#include "engine/sources/open_source.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace sherlock
