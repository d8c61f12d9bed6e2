#pragma once

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <optional>

#include "engine/cas/annotations.h"
#include "engine/cas/hypothesis.h"
#include "engine/frame/image.h"

namespace sherlock {

/// What a keypoint detector (ORB, SIFT) looks at for one hypothesis: the grey image of its
/// rectangle widened by `margin_px` (a detector needs image around a keypoint to describe it) and
/// the mask of the hypothesis's own pixels, so that keypoints lie on the object only.
struct KeypointCrop {
  cv::Mat grey;  // CV_8UC1
  cv::Mat mask;  // CV_8UC1, 255 on the hypothesis
  int x0 = 0, y0 = 0;
};

/// The crop of `hyp` in `rgb`; nothing if the widened rectangle is empty.
std::optional<KeypointCrop> CropForKeypoints(const RgbImage& rgb, const Hypothesis& hyp,
                                             int margin_px);

/// Adds a detected keypoint's place (back in frame pixels), size and angle to `out`.
void AddKeypointPlace(const KeypointCrop& crop, const cv::KeyPoint& kp, Keypoints& out);

}  // namespace sherlock
