#include "server/daemon/answer_format.h"

#include <cstdio>

namespace sherlock {
namespace {

std::vector<double> PoseVector(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.rotation());
  const Eigen::Vector3d t = X.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

std::string AnswerNumber(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::string PoseText(const Eigen::Isometry3d& X_WO) {
  std::string text;
  for (double v : PoseVector(X_WO)) text += (text.empty() ? "" : " ") + AnswerNumber(v);
  return text;
}

AnswerObjectData ToAnswer(const kb::CandidateObject& c, double confidence) {
  AnswerObjectData a;
  a.id = c.id;
  a.class_name = c.class_name.empty() ? "object" : c.class_name;
  a.confidence = confidence;
  if (c.X_WO) a.pose_world = PoseVector(*c.X_WO);
  for (const auto& [attribute, values] : c.symbols) {
    if (!values.empty())
      a.annotations.push_back({attribute, values.front().value, values.front().confidence});
  }
  for (const auto& [quantity, value] : c.quantities) {
    a.annotations.push_back(
        {quantity, AnswerNumber(value) + (quantity == "volume" ? " m^3" : " m"), 1.0});
  }
  if (!c.region.empty()) a.annotations.push_back({"location", c.region, 1.0});
  return a;
}

Result<AnswerObjectData> InspectAnswer(const kb::CandidateObject& c, const BeliefObject& object,
                                       const std::vector<std::string>& keywords) {
  AnswerObjectData a = ToAnswer(c, 1.0);
  for (const std::string& k : keywords) {
    if (k == "pose") {
      if (!c.X_WO) return FailedPrecondition("#" + c.id + " has no pose");
      a.inspected.push_back({"pose", PoseText(*c.X_WO), 1.0});
    } else if (k == "color" || k == "shape" || k == "size") {
      const kb::ScoredValue* best = c.Best(k);
      a.inspected.push_back({k, best ? best->value : "unknown", best ? best->confidence : 0.0});
    } else if (k == "class" || k == "type") {
      a.inspected.push_back({k, a.class_name, c.class_name.empty() ? 0.0 : c.class_confidence});
    } else if (c.quantities.count(k) != 0) {
      a.inspected.push_back(
          {k, AnswerNumber(c.quantities.at(k)) + (k == "volume" ? " m^3" : " m"), 1.0});
    } else if (k == "location") {
      a.inspected.push_back({k, object.region.empty() ? "none" : object.region, 1.0});
    } else if (k == "last-seen") {
      a.inspected.push_back({k, std::to_string(object.last_seen_ns), 1.0});
    } else {
      return Unimplemented(":" + k + " cannot be inspected yet: no expert for it is available");
    }
  }
  return a;
}

}  // namespace sherlock
