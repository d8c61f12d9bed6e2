#include "annotators/experts/orb_keypoints.h"

#include <opencv2/features2d.hpp>

#include "annotators/experts/keypoint_annotation.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// ORB's descriptor patch is 31 pixels wide: corners closer than this to the crop's border get
// no descriptor, so the crop reaches this far beyond the region where the image allows.
constexpr int kPatchMargin_px = 32;
constexpr int kOrbBytes = 32;  // 256 binary tests

}  // namespace

const AnnotatorDescriptor& OrbKeypointsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "OrbKeypoints",
      .doc = "ORB keypoints and binary descriptors (OpenCV) in each hypothesis's image region",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView},
      .input_annotations = {"Cluster"},
      .outputs = {{"Keypoints", false, {}}},
      .capabilities = {"color"},
      .parameters = {{"max_keypoints", ParameterType::kInt, int64_t{200},
                      "most keypoints kept per hypothesis (strongest first)"},
                     {"fast_threshold", ParameterType::kInt, int64_t{12},
                      "FAST corner threshold in grey levels"},
                     {"min_pixels", ParameterType::kInt, int64_t{100},
                      "smallest hypothesis described, in pixels"}},
      .cost_ms = 2.0,  // experts_bench: ~0.4 ms CPU per hypothesis
  };
  return d;
}

OrbKeypointsAnnotator::OrbKeypointsAnnotator(const ParameterMap& params)
    : max_keypoints_(static_cast<int>(params.GetInt("max_keypoints"))),
      fast_threshold_(static_cast<int>(params.GetInt("fast_threshold"))),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))) {}

Status OrbKeypointsAnnotator::Process(Cas& cas, const RunContext& context) {
  cv::Ptr<cv::ORB> orb = cv::ORB::create(max_keypoints_, 1.2f, 4, 31, 0, 2, cv::ORB::HARRIS_SCORE,
                                         31, fast_threshold_);
  return AnnotateKeypoints(cas, context, *orb,
                           {"OrbKeypoints", kPatchMargin_px, min_pixels_, kOrbBytes});
}

}  // namespace sherlock
