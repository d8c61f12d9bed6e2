#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/belief/belief_object.h"
#include "kb/matching/candidate_object.h"
#include "server/service/query_handler.h"

namespace sherlock {

/// A number as answers write it: four significant digits ("%.4g").
std::string AnswerNumber(double v);

/// A world pose as answers write it: "x y z qx qy qz qw".
std::string PoseText(const Eigen::Isometry3d& X_WO);

/// An answer object for a matched candidate: its id, class, pose in the world, and its
/// attributes in the query language's words (color, shape, size, width, depth, height, volume,
/// location) with their confidences.
AnswerObjectData ToAnswer(const kb::CandidateObject& candidate, double confidence);

/// The answer to (inspect #id :k...): the object's attributes with `keywords` filled into the
/// inspected list. Keywords no expert serves yet are refused by name (kUnimplemented).
Result<AnswerObjectData> InspectAnswer(const kb::CandidateObject& candidate,
                                       const BeliefObject& object,
                                       const std::vector<std::string>& keywords);

}  // namespace sherlock
