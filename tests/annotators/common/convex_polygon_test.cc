#include "annotators/common/convex_polygon.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace sherlock {
namespace {

// Point sets like SupportPlanes' regions: noisy grids in plane coordinates (many collinear and
// repeated points), blobs, thin strips, and points on and next to the outline.
std::vector<std::vector<cv::Point2f>> PointSets() {
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.f, 0.002f);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  std::vector<std::vector<cv::Point2f>> sets;
  for (int s = 0; s < 40; ++s) {
    std::vector<cv::Point2f> pts;
    const float cx = unit(rng) * 2.f, cy = unit(rng) * 2.f;
    const int kind = s % 4;
    for (int i = 0; i < 3000; ++i) {
      if (kind == 0) {  // grid with jitter
        pts.emplace_back(cx + 0.01f * (i % 60) + noise(rng), cy + 0.01f * (i / 60) + noise(rng));
      } else if (kind == 1) {  // exact grid: collinear outline, repeated points
        pts.emplace_back(cx + 0.01f * (i % 50), cy + 0.01f * ((i / 50) % 30));
      } else if (kind == 2) {  // disc
        const float a = unit(rng) * 3.1416f, r = 0.3f * std::sqrt(std::abs(unit(rng)));
        pts.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
      } else {  // thin strip
        pts.emplace_back(cx + unit(rng), cy + 0.001f * unit(rng));
      }
    }
    sets.push_back(pts);
  }
  sets.push_back({{0.f, 0.f}, {1.f, 0.f}, {2.f, 0.f}});        // collinear, too few for the filter
  sets.push_back(std::vector<cv::Point2f>(40, {0.5f, 0.5f}));  // one point repeated
  return sets;
}

TEST(ConvexPolygonTest, HullIsOpenCvsHullOfAllPoints) {
  for (const auto& pts : PointSets()) {
    std::vector<cv::Point2f> expected;
    cv::convexHull(pts, expected, /*clockwise=*/false);
    EXPECT_EQ(ConvexHullOf(pts), expected) << pts.size() << " points from " << pts[0];
  }
}

TEST(ConvexPolygonTest, InsideOrOnAgreesWithPointPolygonTest) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> pick(0.f, 1.f);
  size_t inside = 0, outside = 0;
  for (const auto& pts : PointSets()) {
    std::vector<cv::Point2f> hull;
    cv::convexHull(pts, hull, /*clockwise=*/false);
    const ConvexPolygon polygon(hull);
    std::vector<cv::Point2f> queries = pts;     // the points themselves, on and inside the hull
    for (size_t i = 0; i < hull.size(); ++i) {  // vertices, edge midpoints, just either side
      const cv::Point2f a = hull[i], b = hull[(i + 1) % hull.size()];
      const cv::Point2f mid = 0.5f * (a + b), out(-(b.y - a.y), b.x - a.x);
      queries.insert(queries.end(), {a, mid, mid + 1e-6f * out, mid - 1e-6f * out, mid + out});
    }
    for (int i = 0; i < 500; ++i) {
      const cv::Point2f a = pts[rng() % pts.size()];
      queries.push_back(a + cv::Point2f(pick(rng) - 0.5f, pick(rng) - 0.5f));
    }
    for (const cv::Point2f& q : queries) {
      const bool expected = cv::pointPolygonTest(hull, q, false) >= 0;
      ASSERT_EQ(polygon.InsideOrOn(q), expected) << q;
      (expected ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 10000u);
  EXPECT_GT(outside, 5000u);
}

}  // namespace
}  // namespace sherlock
