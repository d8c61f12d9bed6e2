#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "engine/cas/cas.h"
#include "engine/cas/hypothesis.h"
#include "server/service/query_handler.h"

namespace sherlock {

/// The inspected value of `keyword` from what the planned experts annotated on the inspected
/// object's hypothesis, in the world frame (`X_WC`: the frame's camera pose; identity when it
/// had none, as the belief state then keeps camera-frame positions):
/// - volume, capacity: the fitted model's volume (ModelFit), "V m^3";
/// - opening: "(center x y z) (normal x y z) (radius r)" of the circle at the container's top;
/// - grasp-points, handle: "(on handle) (points (x y z) ...) (approach (x y z) ...)";
/// - keypoints (ORB), sift (SIFT): "(count N) (descriptor-bytes B)";
/// - vfh: "(bins N)"; class, type: the classifier's class; pose: the aligned model's pose.
/// Nullopt when no expert annotation answers the keyword (the belief state may still: volume,
/// class and pose fall back to it).
std::optional<AnswerAnnotation> ExpertAnswer(const std::string& keyword,
                                             const Hypothesis& hypothesis,
                                             const Eigen::Isometry3d& X_WC);

/// :cap or :lid (`keyword`) of the inspected object: the part hypotheses CapDetector added to the
/// run's Cas (the inspected object is its hypothesis 0), "(center x y z) (axis x y z)" of the most
/// confident, world frame. Nullopt when it found none.
std::optional<AnswerAnnotation> PartAnswer(const std::string& keyword, const Cas& run,
                                           const Eigen::Isometry3d& X_WC);

/// Keywords only an expert answers (no belief-state fallback): their expert ran and found
/// nothing, so the answer says "none" at confidence 0.
bool OnlyExpertsAnswer(const std::string& keyword);

}  // namespace sherlock
