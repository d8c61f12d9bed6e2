#pragma once

#include <opencv2/features2d.hpp>

#include "engine/annotator/annotator.h"
#include "engine/cas/cas.h"

namespace sherlock {

/// How a keypoint annotator (ORB, SIFT) runs its OpenCV detector over the hypotheses.
struct KeypointRun {
  const char* source;    // the annotator's name: Keypoints.source, and the start of its errors
  int margin_px;         // image kept around a hypothesis's rectangle: descriptors need it
  int min_pixels;        // smaller hypotheses get no Keypoints
  int descriptor_bytes;  // bytes of one descriptor, given also when no keypoint was found
};

/// Runs `detector` on each hypothesis's grey crop, masked to the hypothesis's own pixels so that
/// keypoints lie on the object only, and adds a Keypoints annotation with their places in frame
/// pixels, sizes, angles and descriptors: binary descriptors (CV_8U) as they are, float ones
/// (CV_32F, SIFT's, 0-255 by construction) rounded to bytes.
Status AnnotateKeypoints(Cas& cas, const RunContext& context, cv::Feature2D& detector,
                         const KeypointRun& run);

}  // namespace sherlock
