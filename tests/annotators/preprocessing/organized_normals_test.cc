#include "annotators/preprocessing/organized_normals.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include "annotators/register.h"
#include "engine/cas/views.h"
#include "engine/pipeline/executor.h"

namespace sherlock {
namespace {

// A tilted plane z = 1 + 0.5 y seen by a VGA camera, with a step edge in the middle.
std::shared_ptr<const Frame> TiltedPlane() {
  auto f = std::make_shared<Frame>();
  f->intrinsics = Intrinsics{};
  f->depth_m = DepthImage(640, 480);
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      // Along the ray (u, v): z = 1 + 0.5 * (v - cy) z / fy  =>  z = 1 / (1 - 0.5 (v - cy) / fy).
      const double ry = (y - 239.5) / 525.0;
      // Right half: the parallel plane z = 1.3 + 0.5 y, a step normals must not mix across.
      const double z = (x >= 320 ? 1.3 : 1.0) / (1.0 - 0.5 * ry);
      f->depth_m.at(x, y) = static_cast<float>(z);
    }
  }
  return f;
}

TEST(OrganizedNormalsTest, RecoversThePlaneNormalAndKeepsEdgesClean) {
  PipelineSpec spec{"n", {{"DepthToCloud", {}}, {"OrganizedNormals", {}}}};
  auto pipeline = Pipeline::Build(BuiltinRegistry(), spec);
  ASSERT_TRUE(pipeline.ok()) << pipeline.status();
  Executor executor;
  Cas cas(TiltedPlane());
  ASSERT_TRUE(executor.Run(*pipeline, cas).ok());
  const auto normals = cas.View<NormalMap>(kNormalsView);
  ASSERT_NE(normals, nullptr);
  // The plane 0.5 y - z + 1 = 0 has normal (0, 0.5, -1)/|.|, oriented towards the camera.
  const Eigen::Vector3f expected = Eigen::Vector3f(0, 0.5f, -1).normalized();
  int checked = 0;
  for (int y = 20; y < 460; y += 20) {
    for (int x = 20; x < 620; x += 20) {
      const Eigen::Vector3f& n = normals->normals_C[y * 640 + x];
      ASSERT_TRUE(n.allFinite()) << x << "," << y;
      EXPECT_GT(n.dot(expected), 0.999f) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 600);
  // Right at the step, one-sided differences keep the normal of each side.
  EXPECT_GT(normals->normals_C[240 * 640 + 319].dot(expected), 0.999f);
  EXPECT_GT(normals->normals_C[240 * 640 + 320].dot(expected), 0.999f);
}

// A small odd-sized bumpy surface: no row is a whole number of vectors.
std::shared_ptr<const Frame> SmallBumps(int w, int h) {
  auto f = std::make_shared<Frame>();
  f->intrinsics = {60.0, 60.0, (w - 1) / 2.0, (h - 1) / 2.0, w, h};
  f->depth_m = DepthImage(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      f->depth_m.at(x, y) = 1.f + 0.02f * static_cast<float>((x * 7 + y * 3) % 5);
    }
  }
  f->depth_m.at(w / 2, h / 2) = std::nanf("");
  return f;
}

std::vector<Eigen::Vector3f> NormalsOf(const std::shared_ptr<const Frame>& frame) {
  auto built = BuiltinRegistry().Build("OrganizedNormals", {});
  EXPECT_TRUE(built.ok());
  Cas cas(frame);
  EXPECT_TRUE((*built)->Process(cas, RunContext{}).ok());
  return cas.View<NormalMap>(kNormalsView)->normals_C;
}

// The filter planes are per-thread scratch reused from frame to frame and only their margins are
// filled anew: a small frame after a VGA one (another row stride, stale values everywhere) gets
// bit for bit the normals it gets on a fresh thread, and no normal within the window of its
// border.
TEST(OrganizedNormalsTest, ReusedScratchGivesTheNormalsOfAFreshThread) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{37, 23}, {9, 7}, {641, 11}}) {
    const auto small = SmallBumps(w, h);
    std::vector<Eigen::Vector3f> fresh;
    std::thread([&] { fresh = NormalsOf(small); }).join();
    NormalsOf(TiltedPlane());
    const std::vector<Eigen::Vector3f> reused = NormalsOf(small);
    ASSERT_EQ(reused.size(), fresh.size());
    int with_normal = 0;
    for (size_t i = 0; i < fresh.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        const float a = fresh[i][k], b = reused[i][k];
        ASSERT_TRUE(a == b || (a != a && b != b)) << w << "x" << h << " pixel " << i;
      }
      const int x = static_cast<int>(i) % w, y = static_cast<int>(i) / w;
      const bool border = x < 3 || y < 3 || x >= w - 3 || y >= h - 3;  // the default window
      if (border) {
        EXPECT_FALSE(fresh[i].z() == fresh[i].z()) << w << "x" << h << " " << x << "," << y;
      }
      with_normal += fresh[i].z() == fresh[i].z();
    }
    EXPECT_GT(with_normal, 0) << w << "x" << h;
  }
}

TEST(OrganizedNormalsTest, RejectsABadWindow) {
  auto built = BuiltinRegistry().Build("OrganizedNormals", {{"window", int64_t{0}}});
  ASSERT_TRUE(built.ok());
  Cas cas(TiltedPlane());
  const Status s = (*built)->Process(cas, RunContext{});
  EXPECT_EQ(s.message(), "OrganizedNormals: window must be at least 1");
}

}  // namespace
}  // namespace sherlock
