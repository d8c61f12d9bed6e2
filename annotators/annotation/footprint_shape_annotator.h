#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// A second shape expert, independent of Shape's RANSAC fits on the side surfaces: the shape of
/// the object's footprint on its support. All of a hypothesis's points (top and sides) are
/// projected onto the support; the area of their convex hull over the area of the smallest
/// rectangle around them is 1 for a box and pi/4 for a disc. flat: the height is below
/// `flat_ratio` of the larger footprint side; else round when the fill ratio is below
/// `round_below`, box otherwise. Shape.scores holds box and round scores from the fill ratio.
///
/// Inputs: views cloud, planes; Geometry. Outputs: Shape (source "FootprintShape").
/// Thread-safety: Process() is reentrant.
class FootprintShapeAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit FootprintShapeAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

  /// Area of the convex hull of `uv` over the area of the smallest rectangle around them, in
  /// [0, 1]; 0 for fewer than three points or a degenerate rectangle.
  static double FootprintFill(const std::vector<Eigen::Vector2f>& uv);

 private:
  double flat_ratio_;
  double round_below_;
};

}  // namespace sherlock
