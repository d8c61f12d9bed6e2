#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "annotators/evaluation/object_matching.h"
#include "engine/base/result.h"
#include "engine/pipeline/executor.h"
#include "engine/scene/scene.h"

namespace sherlock {

/// Which rendered objects an evaluation on the synthetic scenes counts. The renderer's label image
/// says which pixels of each object are visible (not hidden by the shelf, another object or the
/// frame's edge) and the sensor model which of them have depth; rendering the object alone from
/// the same camera says how many it would cover unhidden. An object counts when
///  - every extent is at least `min_extent_m` (the "objects of 3 cm and more"),
///  - at least `min_visible_pixels` of its pixels are visible with depth: 200 px is a 14 x 14 px
///    patch, about 3 x 3 cm at 1 m, so a counted object shows a face of 3 cm or more, and
///  - at least `min_visible_share` of its unhidden outline is visible: half of it. A product
///    behind another one in a shelf row shows only a strip of its top; telling it from the one in
///    front is volumetric counting (issue 9's FacingCount), not table-top segmentation.
/// Hypotheses of objects that do not count (a spoon, a tube, a product hidden behind another)
/// count neither way.
/// A counted object's size is scored only when its top is in view: some visible point of it is
/// within `top_tolerance_m` of its highest point. A bottle in a shelf's back row whose shoulders
/// and cap are behind the floor above shows a lower bound of its height, and no measurement of
/// the part in view tells 0.25 m from 0.28 m (Geometry says so: GeometryAnnotator::TopOccluded).
/// Nor is it scored when the object's common boundary with another object does not show: in the
/// noiseless render, at least `seam_min_pixels` neighbouring pixel pairs of the two, and
/// `seam_min_share` of all such pairs, have the same colour (within `seam_color_step` per
/// channel) and a depth step over the seam within `seam_depth_step_m` of the step within the
/// faces on either side. Tea boxes pushed flush one behind the other in a shelf row show one
/// magenta top, 28 cm deep, with nothing in depth or colour where one box ends: what is in view is
/// the row, not the box. (Cans in a row meet along a short stretch of their rims only: about a
/// third of their common boundary.)
/// The report says how many matched objects each rule leaves unscored and how many are right.
struct VisibilityRule {
  double min_extent_m = 0.03;
  size_t min_visible_pixels = 200;
  double min_visible_share = 0.5;
  double top_tolerance_m = 0.01;
  size_t seam_min_pixels = 10;
  double seam_min_share = 0.9;
  int seam_color_step = 2;
  double seam_depth_step_m = 0.005;
};

/// The render seeds never used while tuning the continuous pipeline's parameters: twenty, so that
/// the 0.99 allows a few errors among their 640 counted objects (on three seeds' 96 it
/// allowed none). The scene files' own seeds (7, 11, 13), kSyntheticTuningSeeds and 104-160 were
/// the ones looked at.
inline constexpr uint64_t kSyntheticHeldOutSeeds[] = {9001, 9002, 9003, 9004, 9005, 9006, 9007,
                                                      9008, 9009, 9010, 9011, 9012, 9013, 9014,
                                                      9015, 9016, 9017, 9018, 9019, 9020};
inline constexpr uint64_t kSyntheticTuningSeeds[] = {101, 102, 103};

/// What happened to one counted object of one frame.
struct SyntheticObjectResult {
  std::string scene;
  uint64_t seed = 0;
  std::string id;
  size_t visible_pixels = 0;
  bool found = false;       // a hypothesis matched it one to one (centroids within 5 cm)
  bool top_in_view = true;  // VisibilityRule: its top is in view
  bool flush = false;       // VisibilityRule: it meets another object along a seam not in view
  // Why it was not found: "not segmented" (no hypothesis holds 30% of its pixels), "merged with
  // <ids>" (its hypothesis also holds most of another object), "split into N parts", "off centre".
  std::string miss_reason;
  std::string color, shape, size;                 // of the matched hypothesis, "-" if none
  double size_confidence = 0.0;                   // below 1 when Geometry saw its top hidden
  std::string want_color, want_shape, want_size;  // the ground truth
  std::string also_holds;  // the largest other shares of its hypothesis ("tea#1/1 300 px, ...")
  bool color_ok() const { return found && color == want_color; }
  bool shape_ok() const { return found && shape == want_shape; }
  bool size_scored() const { return found && top_in_view && !flush; }
  bool size_ok() const { return size_scored() && size == want_size; }
};

/// A hypothesis matched to no counted object, with what its pixels mostly show.
struct SyntheticExtraHypothesis {
  std::string scene;
  uint64_t seed = 0;
  Eigen::Vector3d centroid_W = Eigen::Vector3d::Zero();  // camera frame when there is no pose
  size_t pixels = 0;
  std::string shows;  // "<id> (fragment)", "furniture", "background"
};

struct SyntheticReport {
  std::vector<SyntheticObjectResult> objects;
  std::vector<SyntheticExtraHypothesis> extras;
  int hypotheses = 0;  // the counted ones (not of uncounted objects)
  int small = 0;       // objects in view left out: below min_extent_m
  int hidden = 0;      // objects in view left out: too few pixels or too small a share visible

  int matched() const;
  double recall() const;
  double precision() const;
  // Shares of the matched objects whose attribute is right.
  double color_share() const;
  double shape_share() const;
  double size_share() const;  // of the matched objects whose size is scored
  int size_scored() const;    // matched, top in view, no seam out of view
  int top_hidden_matched() const;
  int top_hidden_size_right() const;
  int flush_matched() const;  // matched, top in view, but flush with another object
  int flush_size_right() const;
  // Geometry's top test (TopOccluded lowers the confidence of a size below big) against the
  // truth, over the matched objects sized below big: [0] those whose top is hidden, [1] those
  // whose top is in view.
  struct TopTest {
    int said_hidden[2] = {0, 0};
    int objects[2] = {0, 0};
  };
  TopTest top_test() const;
};

/// Renders each of `scenes` (built-in names) from its default camera with every seed, runs
/// `pipeline` and scores the hypotheses against the renderer's ground truth under `rule`.
/// `inspect`, when given, sees each frame's Cas after the pipeline ran.
/// Thread-safety: uses `executor` from this thread only.
Result<SyntheticReport> EvaluateSynthetic(
    const Pipeline& pipeline, Executor& executor, const std::vector<std::string>& scenes,
    const std::vector<uint64_t>& seeds, const VisibilityRule& rule = {},
    const std::function<void(const std::string&, uint64_t, const Cas&)>& inspect = nullptr);

/// The figures (recall, precision, colour, shape, size), per scene and over all, then, when
/// `details`, every miss and wrong attribute and every extra hypothesis.
std::string FormatSyntheticReport(const SyntheticReport& report, bool details);

}  // namespace sherlock
