#include "annotators/experts/sift_keypoints.h"

#include <opencv2/features2d.hpp>

#include "annotators/experts/keypoint_annotation.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// A SIFT descriptor covers 4 x 4 cells of 3 keypoint sigmas each around the keypoint: keypoints
// of the region's largest scales need this much image beyond the region's rectangle.
constexpr int kSupportMargin_px = 40;
constexpr int kSiftBytes = 128;

}  // namespace

const AnnotatorDescriptor& SiftKeypointsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "SiftKeypoints",
      .doc =
          "SIFT keypoints and descriptors (OpenCV) in each hypothesis's image region: "
          "invariant to rotation and scale",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kRgbView},
      .input_annotations = {"Cluster"},
      .outputs = {{"Keypoints", false, {}}},
      .capabilities = {"color"},
      .parameters = {{"max_keypoints", ParameterType::kInt, int64_t{200},
                      "most keypoints kept per hypothesis (strongest first)"},
                     {"contrast_threshold", ParameterType::kDouble, 0.03,
                      "SIFT's contrast threshold: weaker extrema are dropped"},
                     {"min_pixels", ParameterType::kInt, int64_t{100},
                      "smallest hypothesis described, in pixels"}},
      .cost_ms = 120.0,  // experts_bench: ~25 ms CPU per hypothesis (40x ORB), 5 on breakfast
  };
  return d;
}

SiftKeypointsAnnotator::SiftKeypointsAnnotator(const ParameterMap& params)
    : max_keypoints_(static_cast<int>(params.GetInt("max_keypoints"))),
      contrast_threshold_(params.GetDouble("contrast_threshold")),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))) {}

Status SiftKeypointsAnnotator::Process(Cas& cas, const RunContext& context) {
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(max_keypoints_, 3, contrast_threshold_);
  return AnnotateKeypoints(cas, context, *sift,
                           {"SiftKeypoints", kSupportMargin_px, min_pixels_, kSiftBytes});
}

}  // namespace sherlock
