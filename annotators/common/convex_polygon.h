#pragma once

#include <opencv2/core/types.hpp>
#include <vector>

namespace sherlock {

/// cv::convexHull(points, hull, clockwise=false) of `points`, after dropping the points strictly
/// inside the polygon of their extremes in eight directions (Akl and Toussaint): no such point
/// can be a hull vertex or lie on the hull, so the hull is the one of all points, but the sort
/// inside cv::convexHull sees a few hundred points instead of thousands.
std::vector<cv::Point2f> ConvexHullOf(const std::vector<cv::Point2f>& points);

/// A convex polygon (a cv::convexHull output) for many inside tests: the same answers as
/// cv::pointPolygonTest(vertices, q, false) >= 0, "inside or on the outline", but computed here
/// from the edges' half-planes wherever q lies over 10 micrometres from the outline (rounding
/// cannot matter there), and asked of OpenCV only near it.
class ConvexPolygon {
 public:
  explicit ConvexPolygon(const std::vector<cv::Point2f>& vertices);
  bool InsideOrOn(cv::Point2f q) const;
  const std::vector<cv::Point2f>& vertices() const { return vertices_; }

 private:
  struct Edge {
    double ax, ay, dx, dy, margin;  // start, direction (oriented: inside is left), tolerance
  };
  std::vector<cv::Point2f> vertices_;
  std::vector<Edge> edges_;  // empty: every test is OpenCV's (fewer than 3 vertices, no area)
};

}  // namespace sherlock
