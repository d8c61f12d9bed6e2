#include "engine/cas/cas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

std::shared_ptr<const Frame> PlaneFrame(int w, int h, float depth_m) {
  auto f = std::make_shared<Frame>();
  f->intrinsics = {100.0, 100.0, (w - 1) / 2.0, (h - 1) / 2.0, w, h};
  f->rgb = RgbImage(w, h, {10, 20, 30});
  f->depth_m = DepthImage(w, h, depth_m);
  f->depth_m.at(0, 0) = std::nanf("");
  return f;
}

TEST(CasTest, DerivesTheOrganizedCloudFromDepthOnFirstUse) {
  Cas cas(PlaneFrame(8, 6, 2.0f));
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  ASSERT_NE(cloud, nullptr);
  EXPECT_EQ(cloud->width, 8);
  EXPECT_EQ(cloud->height, 6);
  EXPECT_FALSE(OrganizedCloud::Valid(cloud->at(0, 0)));  // invalid depth stays invalid
  // Pixel (7, 5): x = (7 - 3.5) * 2 / 100, y = (5 - 2.5) * 2 / 100.
  EXPECT_FLOAT_EQ(cloud->at(7, 5).x(), 0.07f);
  EXPECT_FLOAT_EQ(cloud->at(7, 5).y(), 0.05f);
  EXPECT_FLOAT_EQ(cloud->at(7, 5).z(), 2.0f);
  EXPECT_EQ(cas.View<OrganizedCloud>(kCloudView), cloud);  // made once
}

TEST(CasTest, FrameImagesAreViewsAndWrongTypesGiveNull) {
  Cas cas(PlaneFrame(4, 4, 1.0f));
  ASSERT_NE(cas.View<RgbImage>(kRgbView), nullptr);
  EXPECT_EQ(cas.View<RgbImage>(kRgbView)->at(1, 1), (Rgb8{10, 20, 30}));
  EXPECT_EQ(cas.View<DepthImage>(kRgbView), nullptr);
  EXPECT_EQ(cas.View<NormalMap>(kNormalsView), nullptr);  // nobody made it
  EXPECT_EQ(cas.View<NormalMap>("no-such-view"), nullptr);
}

TEST(CasTest, CloudIsDerivedOnceUnderConcurrentReaders) {
  Cas cas(PlaneFrame(64, 48, 1.5f));
  std::shared_ptr<const OrganizedCloud> a, b;
  std::thread t1([&] { a = cas.View<OrganizedCloud>(kCloudView); });
  std::thread t2([&] { b = cas.View<OrganizedCloud>(kCloudView); });
  t1.join();
  t2.join();
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a, b);
}

TEST(CasTest, HypothesesCarryTypedAnnotationsAndRoi) {
  Cas cas(PlaneFrame(10, 10, 1.0f));
  Hypothesis& h = cas.AddHypothesis({12, 13, 22, 35});
  EXPECT_EQ(h.id(), 0);
  EXPECT_EQ(h.roi(), (Roi{2, 1, 4, 3}));
  SemanticColor low;
  low.color = "red";
  low.confidence = 0.4;
  SemanticColor high;
  high.color = "blue";
  high.confidence = 0.9;
  h.Add(low);
  h.Add(high);
  ASSERT_NE(h.Get<SemanticColor>(), nullptr);
  EXPECT_EQ(h.Get<SemanticColor>()->color, "blue");  // highest confidence wins
  EXPECT_EQ(h.annotations().GetAll<SemanticColor>().size(), 2u);
  EXPECT_EQ(h.Get<Shape>(), nullptr);
  EXPECT_EQ(h.Get<SemanticColor>()->type_name(), "SemanticColor");
}

// RoiOfPixels divides only when a pixel leaves the previous one's row: lists in scan order, out
// of order, jumping back into a row seen before, and with negative indices (x and y then follow
// C++ division, as a per-pixel i / width and i % width give them) all get the rectangle of
// those per-pixel divisions.
TEST(CasTest, RoiOfPixelsMatchesPerPixelDivisionInAnyOrder) {
  auto reference = [](const std::vector<int32_t>& pixels, int width) {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
    for (int32_t i : pixels) {
      x0 = std::min(x0, i % width), x1 = std::max(x1, i % width);
      y0 = std::min(y0, i / width), y1 = std::max(y1, i / width);
    }
    return Roi{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  };
  const std::vector<std::vector<int32_t>> lists = {
      {12, 13, 22, 35},                 // scan order
      {35, 12, 39, 13, 22, 20, 21},     // out of order, back into rows already seen
      {5, 6, 7, 8, 9, 10, 11, 29, 30},  // runs across row ends
      {-3, -13, 4, 15},                 // negative indices
      {99},
      {0, 1, 2, 3, 17, 18, 19, 20, 21, 40, 41, 59, 60, 61, 95},  // sorted: runs per row
      {3, 4, 4, 4, 9, 10, 10}};                                  // sorted, repeats, row end
  for (const auto& pixels : lists) {
    EXPECT_EQ(RoiOfPixels(pixels, 10), reference(pixels, 10));
  }
  std::mt19937 rng(3);  // random scan-order subsets, as many rows hold a run
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<int32_t> pixels;
    const int keep = 1 + trial % 9;
    for (int32_t i = static_cast<int32_t>(rng() % 500); i < 5000; ++i) {
      if (static_cast<int>(rng() % 10) < keep) pixels.push_back(i);
    }
    pixels.resize(pixels.size() * (1 + rng() % 4) / 4);
    if (pixels.empty()) continue;
    EXPECT_EQ(RoiOfPixels(pixels, 37), reference(pixels, 37)) << "trial " << trial;
  }
  EXPECT_EQ(RoiOfPixels({}, 10), Roi{});
}

TEST(CasTest, CopiesShareAnnotationsButNotLaterChanges) {
  Cas cas(PlaneFrame(10, 10, 1.0f));
  cas.AddHypothesis({1, 2, 3}).Add(Shape{});
  Cas copy(cas);
  copy.AddHypothesis({4});
  EXPECT_EQ(cas.hypotheses().size(), 1u);
  EXPECT_EQ(copy.hypotheses().size(), 2u);
  EXPECT_EQ(copy.hypotheses()[0].Get<Shape>(), cas.hypotheses()[0].Get<Shape>());
}

TEST(CasTest, EveryBuiltinAnnotationTypeIsRegisteredUnderItsName) {
  for (const char* name : {"SemanticColor", "ColorHistogram", "Shape", "Geometry", "SemanticSize",
                           "Pose", "Classification", "Location", "Detection", "Cluster"}) {
    ASSERT_TRUE(TypeSystem::Global().AnnotationId(name).has_value()) << name;
    EXPECT_FALSE(
        TypeSystem::Global().annotation(*TypeSystem::Global().AnnotationId(name)).fields.empty())
        << name;
  }
}

TEST(FrameTest, InconsistentFramesAreNamed) {
  Frame f = *PlaneFrame(8, 6, 1.0f);
  EXPECT_EQ(FrameInconsistency(f), "");
  f.rgb = RgbImage(4, 4);
  EXPECT_EQ(FrameInconsistency(f), "rgb is 4x4 but depth is 8x6");
  f = *PlaneFrame(8, 6, 1.0f);
  f.intrinsics.fx = -1;
  EXPECT_EQ(FrameInconsistency(f), "focal lengths fx=-1 fy=100 must be positive");
}

}  // namespace
}  // namespace sherlock
