#include "annotators/experts/sift_keypoints.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "annotators/experts/keypoint_crop.h"
#include "engine/cas/annotations.h"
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
  const RgbImage& rgb = cas.frame().rgb;
  if (rgb.empty()) return FailedPrecondition("SiftKeypoints: needs the rgb view");
  cv::Ptr<cv::SIFT> sift = cv::SIFT::create(max_keypoints_, 3, contrast_threshold_);
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("SiftKeypoints: told to stop");
    if (static_cast<int>(hyp.pixels().size()) < min_pixels_) continue;
    const std::optional<KeypointCrop> crop = CropForKeypoints(rgb, hyp, kSupportMargin_px);
    if (!crop) continue;
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    sift->detectAndCompute(crop->grey, crop->mask, keypoints, descriptors);
    Keypoints out;
    out.source = "SiftKeypoints";
    out.descriptor_bytes = kSiftBytes;
    for (size_t k = 0; k < keypoints.size() && static_cast<int>(k) < descriptors.rows; ++k) {
      AddKeypointPlace(*crop, keypoints[k], out);
      const float* row = descriptors.ptr<float>(static_cast<int>(k));
      for (int j = 0; j < kSiftBytes; ++j) {
        out.descriptors.push_back(
            static_cast<uint8_t>(std::clamp(std::lround(row[j]), long{0}, long{255})));
      }
    }
    hyp.Add(std::move(out));
  }
  return Status::Ok();
}

}  // namespace sherlock
