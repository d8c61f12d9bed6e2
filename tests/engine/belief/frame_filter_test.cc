#include "engine/belief/frame_filter.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"

namespace sherlock {
namespace {

constexpr int64_t kFrameNs = 100'000'000;  // 10 Hz

// A sharp random-texture frame (seeded) with flat depth, camera at x = `camera_x_m`.
std::shared_ptr<Frame> TexturedFrame(int64_t stamp_ns, double camera_x_m = 0.0,
                                     bool blurred = false) {
  auto f = std::make_shared<Frame>();
  f->intrinsics = {100.0, 100.0, 31.5, 23.5, 64, 48};
  f->rgb = RgbImage(64, 48);
  std::mt19937 rng(3);
  for (auto& p : f->rgb.pixels()) {
    const uint8_t v = static_cast<uint8_t>(rng() % 256);
    p = {v, v, v};
  }
  if (blurred) {  // a 5 x 5 box blur, as a fast move smears
    RgbImage out = f->rgb;
    for (int y = 2; y < 46; ++y) {
      for (int x = 2; x < 62; ++x) {
        int sum = 0;
        for (int dy = -2; dy <= 2; ++dy) {
          for (int dx = -2; dx <= 2; ++dx) sum += f->rgb.at(x + dx, y + dy).r;
        }
        const uint8_t v = static_cast<uint8_t>(sum / 25);
        out.at(x, y) = {v, v, v};
      }
    }
    f->rgb = out;
  }
  f->depth_m = DepthImage(64, 48, 1.0f);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.translation().x() = camera_x_m;
  f->X_WC = X_WC;
  f->stamp_ns = stamp_ns;
  return f;
}

TEST(FrameFilter, BlurredFramesAreDroppedAndSharpOnesKept) {
  FilterOptions options;
  options.static_scene = false;
  // Pure noise is far sharper than any camera image: the threshold sits between the two frames.
  options.min_blur_score = 30000;
  FrameFilter filter(options);
  Cas sharp(TexturedFrame(0));
  EXPECT_EQ(filter.Judge(sharp), FrameVerdict::kUse);
  const double sharp_score = filter.last_blur_score();
  Cas blurred(TexturedFrame(kFrameNs, 0.0, true));
  EXPECT_EQ(filter.Judge(blurred), FrameVerdict::kBlurred);
  EXPECT_LT(filter.last_blur_score(), sharp_score / 4);
  // Switched off, the blurred frame is used.
  options.blur = false;
  FrameFilter off(options);
  EXPECT_EQ(off.Judge(blurred), FrameVerdict::kUse);
}

TEST(FrameFilter, ThePipelinesBlurScoreWins) {
  FilterOptions options;
  options.static_scene = false;
  FrameFilter filter(options);
  Cas cas(TexturedFrame(0));
  BlurScore score;
  score.laplacian_variance = 1.0;
  cas.scene().Add(score);
  EXPECT_EQ(filter.Judge(cas), FrameVerdict::kBlurred);
  EXPECT_DOUBLE_EQ(filter.last_blur_score(), 1.0);
}

TEST(FrameFilter, FastCameraMotionIsDropped) {
  FilterOptions options;
  options.static_scene = false;
  FrameFilter filter(options);
  Cas first(TexturedFrame(0, 0.0));
  EXPECT_EQ(filter.Judge(first), FrameVerdict::kUse);
  Cas slow(TexturedFrame(kFrameNs, 0.01));  // 0.1 m/s
  EXPECT_EQ(filter.Judge(slow), FrameVerdict::kUse);
  Cas fast(TexturedFrame(2 * kFrameNs, 0.06));  // 0.5 m/s
  EXPECT_EQ(filter.Judge(fast), FrameVerdict::kCameraMoving);
  EXPECT_NEAR(filter.last_translation_m_per_s(), 0.5, 1e-6);
  // From the pipeline's CameraMotion: a turn of 0.1 rad in 0.1 s is 1 rad/s.
  Cas turning(TexturedFrame(3 * kFrameNs, 0.06));
  CameraMotion motion;
  motion.from_pose = true;
  motion.rotation_rad = 0.1;
  motion.elapsed_s = 0.1;
  turning.scene().Add(motion);
  EXPECT_EQ(filter.Judge(turning), FrameVerdict::kCameraMoving);
  EXPECT_NEAR(filter.last_rotation_rad_per_s(), 1.0, 1e-9);
}

TEST(FrameFilter, UnchangedStaticScenesAreSkippedUntilSomethingChanges) {
  FrameFilter filter(FilterOptions{});
  Cas first(TexturedFrame(0));
  EXPECT_EQ(filter.Judge(first), FrameVerdict::kUse);
  Cas same(TexturedFrame(kFrameNs));
  EXPECT_EQ(filter.Judge(same), FrameVerdict::kStaticScene);
  auto changed = TexturedFrame(2 * kFrameNs);
  for (int y = 10; y < 20; ++y) {
    for (int x = 10; x < 20; ++x) changed->depth_m.at(x, y) = 0.8f;  // an object was put down
  }
  Cas put(changed);
  EXPECT_EQ(filter.Judge(put), FrameVerdict::kUse);
  FilterOptions off;
  off.static_scene = false;
  FrameFilter no_static(off);
  EXPECT_EQ(no_static.Judge(first), FrameVerdict::kUse);
  EXPECT_EQ(no_static.Judge(same), FrameVerdict::kUse);
}

}  // namespace
}  // namespace sherlock
