#pragma once

// The geometry the shelf experts share (ShelfFloors, ShelfSeparators, ShelfLabelStrips,
// FacingCount): the shelf's front plane and the floors' front edges as fitted lines on it.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/base/result.h"
#include "engine/cas/cas.h"
#include "engine/cas/views.h"

namespace sherlock::experts {

/// Coordinates of a point relative to the shelf front, camera frame C: `depth` along the
/// horizontal viewing direction (forward_C), `along` the front to the right (along_C), `height`
/// up (up_C). The three axes are orthonormal, so p_C = forward*depth + along*along + up*height.
struct ShelfAxes {
  Eigen::Vector3f up_C = -Eigen::Vector3f::UnitY();
  Eigen::Vector3f forward_C = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f along_C = Eigen::Vector3f::UnitX();

  float Depth(const Eigen::Vector3f& p_C) const { return forward_C.dot(p_C); }
  float Along(const Eigen::Vector3f& p_C) const { return along_C.dot(p_C); }
  float Height(const Eigen::Vector3f& p_C) const { return up_C.dot(p_C); }
  Eigen::Vector3f Point(float depth, float along, float height) const {
    return forward_C * depth + along_C * along + up_C * height;
  }
};

/// The axes for a frame: up from the frame's camera pose, else from the supports' view, else the
/// image's -y; forward is the camera's optical axis made horizontal.
ShelfAxes AxesOf(const Cas& cas);

/// Where the shelf front is: the nearest depth at which at least `min_points` sampled pixels of
/// camera-facing vertical surface lie (within 1 cm), refined to their median.
struct ShelfFront {
  ShelfAxes axes;
  float depth_m = 0.f;
  float along_min_m = 0.f, along_max_m = 0.f;  // lateral extent of the front's pixels
};

struct ShelfFrontOptions {
  int min_points = 150;              // sampled (every 2nd row and column) front pixels
  float facing_min = 0.75f;          // -normal . forward of a camera-facing pixel
  float plane_tolerance_m = 0.015f;  // pixels nearer the front plane than this are on it
};

/// The front, or NotFound naming what is missing (no cloud, no normals, no front).
Result<ShelfFront> FindShelfFront(const Cas& cas, const ShelfFrontOptions& options);

/// One shelf floor's front edge: the top edge of a horizontal band of the front plane, fitted as
/// a line (cv::fitLine over the band's top points, one per 1 cm of `along`).
struct FloorEdge {
  float height_m = 0.f;  // of the top edge at the band's middle (up . p_C)
  float slope = 0.f;     // d height / d along of the fitted line
  float bottom_m = 0.f;  // the band's lowest height (a price tag's lower edge)
  float along_min_m = 0.f, along_max_m = 0.f;
  std::vector<int32_t> pixels;  // the band's pixels, ascending
  float HeightAt(float along) const {
    return height_m + slope * (along - (along_min_m + along_max_m) / 2);
  }
};

struct FloorEdgeOptions {
  float bin_m = 0.005f;        // height bins of the band search
  float min_coverage = 0.35f;  // share of the front's width a band row must cover
  float max_band_m = 0.06f;    // taller runs of covered rows are no floor front
  int min_top_points = 8;      // top-edge points a line is fitted to
};

/// The floors' front edges on `front`, lowest first.
std::vector<FloorEdge> FindFloorEdges(const Cas& cas, const ShelfFront& front,
                                      const ShelfFrontOptions& front_options,
                                      const FloorEdgeOptions& options);

/// A pose whose origin is `p_C`, x along the front, y into the shelf, z up; in the world too
/// when the frame's camera pose is known.
void SetShelfPose(const Cas& cas, const ShelfAxes& axes, const Eigen::Vector3f& p_C,
                  Hypothesis& hyp, const std::string& source);

}  // namespace sherlock::experts
