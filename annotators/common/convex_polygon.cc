#include "annotators/common/convex_polygon.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace sherlock {
namespace {

// Twice the signed area of the triangle (a, b, q): positive when q lies left of a -> b.
double Cross(cv::Point2f a, cv::Point2f b, cv::Point2f q) {
  return (static_cast<double>(b.x) - a.x) * (static_cast<double>(q.y) - a.y) -
         (static_cast<double>(b.y) - a.y) * (static_cast<double>(q.x) - a.x);
}

constexpr double kClear_m = 1e-5;  // distance from an edge beyond which rounding cannot matter

}  // namespace

std::vector<cv::Point2f> ConvexHullOf(const std::vector<cv::Point2f>& points) {
  std::vector<cv::Point2f> hull;
  if (points.size() < 16) {
    if (!points.empty()) cv::convexHull(points, hull, /*clockwise=*/false);
    return hull;
  }
  // Extremes in the directions E, NE, N, NW, W, SW, S, SE: counter-clockwise (y up) around the
  // hull, each a hull vertex.
  auto scores = [](cv::Point2f p, float* s) {
    s[0] = p.x, s[1] = p.x + p.y, s[2] = p.y, s[3] = p.y - p.x;
    s[4] = -p.x, s[5] = -p.x - p.y, s[6] = -p.y, s[7] = p.x - p.y;
  };
  float best[8], s[8];
  size_t extreme[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  scores(points[0], best);
  for (size_t i = 1; i < points.size(); ++i) {
    scores(points[i], s);
#pragma GCC unroll 8
    for (int k = 0; k < 8; ++k) {
      if (s[k] > best[k]) best[k] = s[k], extreme[k] = i;
    }
  }
  std::vector<cv::Point2f> poly;
  for (int k = 0; k < 8; ++k) {
    const cv::Point2f p = points[extreme[k]];
    if (poly.empty() || p != poly.back()) poly.push_back(p);
  }
  while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
  if (poly.size() < 3) {
    cv::convexHull(points, hull, /*clockwise=*/false);
    return hull;
  }
  struct Edge {
    double ax, ay, dx, dy, margin;  // start, direction, kClear_m times its length
  };
  std::vector<Edge> edges;
  for (size_t e = 0; e < poly.size(); ++e) {
    const cv::Point2f a = poly[e], b = poly[(e + 1) % poly.size()];
    const double dx = static_cast<double>(b.x) - a.x, dy = static_cast<double>(b.y) - a.y;
    edges.push_back({a.x, a.y, dx, dy, kClear_m * std::hypot(dx, dy)});
  }
  std::vector<cv::Point2f> kept;
  kept.reserve(points.size() / 4);
  for (const cv::Point2f& q : points) {
    for (const Edge& e : edges) {
      if (e.dx * (q.y - e.ay) - e.dy * (q.x - e.ax) <= e.margin) {  // not well inside this edge
        kept.push_back(q);
        break;
      }
    }
  }
  cv::convexHull(kept, hull, /*clockwise=*/false);
  return hull;
}

ConvexPolygon::ConvexPolygon(const std::vector<cv::Point2f>& vertices) : vertices_(vertices) {
  const size_t n = vertices.size();
  if (n < 3) return;
  double area2 = 0.0;
  for (size_t e = 0; e < n; ++e) area2 += Cross(vertices[0], vertices[e], vertices[(e + 1) % n]);
  if (area2 == 0.0) return;
  const double orientation = area2 > 0.0 ? 1.0 : -1.0;
  for (size_t e = 0; e < n; ++e) {
    const cv::Point2f a = vertices[e], b = vertices[(e + 1) % n];
    const double dx = orientation * (static_cast<double>(b.x) - a.x),
                 dy = orientation * (static_cast<double>(b.y) - a.y);
    if (dx == 0.0 && dy == 0.0) continue;  // a repeated vertex bounds nothing
    edges_.push_back({a.x, a.y, dx, dy, kClear_m * std::hypot(dx, dy)});
  }
}

bool ConvexPolygon::InsideOrOn(cv::Point2f q) const {
  bool clear = !edges_.empty();
  for (const Edge& e : edges_) {
    const double side = e.dx * (q.y - e.ay) - e.dy * (q.x - e.ax);
    if (side < -e.margin) return false;  // well beyond this edge
    if (side <= e.margin) clear = false;
  }
  if (clear) return true;  // well inside every edge
  return cv::pointPolygonTest(vertices_, q, /*measureDist=*/false) >= 0;
}

}  // namespace sherlock
