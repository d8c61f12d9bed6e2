#pragma once

#include <Eigen/Geometry>
#include <string>

#include "annotators/experts/shelf_front.h"
#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"
#include "engine/base/result.h"

namespace sherlock {

/// A facing of a shelf, as a count query gives it (the paper's "count product X in a facing"):
/// the middle of its front on the floor (world frame, metres; z near the floor's top), its width
/// across the shelf, and the size of one product of the class counted (from the knowledge base:
/// width across the front, depth into the shelf, height).
struct FacingSpec {
  Eigen::Vector3d front_W = Eigen::Vector3d::Zero();
  double width_m = 0;
  Eigen::Vector3d product_size_m = Eigen::Vector3d::Zero();
};

/// What the volumetric count measured.
struct FacingCount {
  int count = 0;
  double first_front_m = 0;   // how far behind the shelf front the first product's face is
  double shelf_depth_m = 0;   // from the shelf front to the back panel, measured
  double occupied_m = 0;      // shelf_depth_m - first_front_m: the depth the products fill
  double floor_height_W = 0;  // the fitted floor edge's height (world z) the facing stands on
  int points = 0;             // the pixels the first product's face was measured from
  Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();  // the facing's front, x along it
};

struct FacingCountOptions {
  double inner_share = 0.7;        // of the facing's width measured (clear of the separators)
  double max_shelf_depth_m = 0.8;  // farthest a back panel may be behind the front
  double floor_snap_m = 0.1;       // a fitted floor edge this near the facing's z is its floor
  int min_points = 15;             // pixels of the first product's face (else the facing is empty)
  int min_back_points = 60;        // sampled pixels of the back panel
  experts::ShelfFrontOptions front;
  experts::FloorEdgeOptions edges;
};

/// Counts the products of one size standing one behind the other in a facing: products are
/// pushed to the back, so the occupied depth is from the first product's face (the 10th
/// percentile depth of the facing's pixels above its floor, behind the front plane) to the back
/// panel (the farthest camera-facing plane behind the front), and the count is that depth over a
/// product's depth, rounded. Products hidden behind the first one are counted that way.
/// REQUIRES: the frame's camera pose (the facing is in the world frame), cloud and normals views.
/// Errors: FailedPrecondition naming what is missing; NotFound when no shelf front or back is
/// seen.
Result<FacingCount> CountFacing(const Cas& cas, const FacingSpec& facing,
                                const FacingCountOptions& options);

/// The facing count as an annotator, the facing and the product size given as parameters: one
/// hypothesis per product counted (the facing's pixels, each with Pose at its place in the row,
/// Classification `product_class`, Detection "counted by volume"); CountFacing's errors (no
/// shelf front or back panel seen) are its own. The planner adds it, with the facing and the
/// product's size of a count query as parameters, for counts of products of known size.
/// Task-specific generator. Inputs: views cloud, normals. Thread-safety: Process() is reentrant.
class FacingCountAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit FacingCountAnnotator(const ParameterMap& params);
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  FacingSpec facing_;
  std::string product_class_;
  FacingCountOptions options_;
};

}  // namespace sherlock
