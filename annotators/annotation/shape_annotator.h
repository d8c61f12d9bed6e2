#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Primitive shape of each hypothesis (the paper's box, round, flat) from RANSAC fits on the
/// projection of its side surfaces onto the support.
///
/// flat: the object is lower than `flat_height_m` and than a fifth of its footprint. Otherwise the
/// points whose normal is within 60 degrees of horizontal are projected onto the support; a circle
/// and a pair of lines at right angles (an L, the visible faces of a box) are fitted by seeded
/// RANSAC with `inlier_m`, each point counting only where its normal agrees with the fit; round
/// wins when the circle explains `round_margin` more of the points than the lines and its radius is
/// plausible. Shape.scores holds each word's score in [0, 1].
///
/// Inputs: views cloud, normals, planes; Geometry. Outputs: Shape.
/// Thread-safety: Process() is reentrant (the RANSAC generator is per call, seeded).
class ShapeAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ShapeAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// Share of `uv` within `inlier_m` of the best circle (and its radius); of the best two lines.
  /// With `normals` (unit, in the same plane coordinates, one per point; empty for none), a point
  /// counts for a line only when its normal is within 20 degrees of the line's, and for a circle
  /// only when it is within 30 degrees of the radius through it.
  struct Fits {
    double circle = 0.0, circle_radius_m = 0.0, lines = 0.0;
  };
  static Fits FitPrimitives(const std::vector<Eigen::Vector2f>& uv,
                            const std::vector<Eigen::Vector2f>& normals, double inlier_m,
                            int iterations, unsigned seed);

 private:
  double flat_height_m_;
  double inlier_m_;
  double round_margin_;
  int iterations_;
};

}  // namespace sherlock
