#include "server/daemon/expert_answers.h"

#include "engine/cas/annotations.h"
#include "server/daemon/answer_format.h"

namespace sherlock {
namespace {

std::string Triple(const Eigen::Vector3d& v) {
  return "(" + AnswerNumber(v.x()) + " " + AnswerNumber(v.y()) + " " + AnswerNumber(v.z()) + ")";
}

// The annotation of type T from `source` (any source when empty) with the highest confidence.
template <typename T>
const T* From(const Hypothesis& h, const std::string& source) {
  const T* best = nullptr;
  for (const T* a : h.annotations().GetAll<T>()) {
    if (!source.empty() && a->source != source) continue;
    if (best == nullptr || a->confidence > best->confidence) best = a;
  }
  return best;
}

std::optional<AnswerAnnotation> KeypointsAnswer(const std::string& keyword, const Hypothesis& h,
                                                const std::string& source) {
  const sherlock::Keypoints* k = From<sherlock::Keypoints>(h, source);
  if (k == nullptr) return std::nullopt;
  return AnswerAnnotation{keyword,
                          "(count " + std::to_string(k->points_px.size()) + ") (descriptor-bytes " +
                              std::to_string(k->descriptor_bytes) + ")",
                          k->confidence};
}

std::optional<AnswerAnnotation> Grasps(const std::string& keyword, const Hypothesis& h,
                                       const Eigen::Isometry3d& X_WC) {
  const GraspPoints* best = nullptr;
  for (const GraspPoints* g : h.annotations().GetAll<GraspPoints>()) {
    if (keyword == "handle" && g->on != "handle") continue;
    if (best == nullptr || g->confidence > best->confidence) best = g;
  }
  if (best == nullptr || best->points_C.empty()) return std::nullopt;
  std::string points, approach;
  for (const auto& p : best->points_C) points += " " + Triple(X_WC * p);
  for (const auto& a : best->approach_C) approach += " " + Triple(X_WC.linear() * a);
  return AnswerAnnotation{keyword,
                          "(on " + best->on + ") (points" + points + ")" +
                              (approach.empty() ? "" : " (approach" + approach + ")"),
                          best->confidence};
}

}  // namespace

std::optional<AnswerAnnotation> ExpertAnswer(const std::string& keyword,
                                             const Hypothesis& hypothesis,
                                             const Eigen::Isometry3d& X_WC) {
  const Hypothesis& h = hypothesis;
  if (keyword == "volume" || keyword == "capacity") {
    const ModelFit* fit = From<ModelFit>(h, "");
    if (fit == nullptr || (keyword == "capacity" && fit->model != "cylinder")) return std::nullopt;
    return AnswerAnnotation{keyword, AnswerNumber(fit->volume_m3) + " m^3", fit->confidence};
  }
  if (keyword == "opening") {
    const Opening* o = From<Opening>(h, "");
    if (o == nullptr) return std::nullopt;
    return AnswerAnnotation{keyword,
                            "(center " + Triple(X_WC * o->center_C).substr(1) + " (normal " +
                                Triple(X_WC.linear() * o->normal_C).substr(1) + " (radius " +
                                AnswerNumber(o->radius_m) + ")",
                            o->confidence};
  }
  if (keyword == "grasp-points" || keyword == "handle") return Grasps(keyword, h, X_WC);
  if (keyword == "keypoints") return KeypointsAnswer(keyword, h, "OrbKeypoints");
  if (keyword == "sift") return KeypointsAnswer(keyword, h, "SiftKeypoints");
  if (keyword == "vfh") {
    const VfhDescriptor* v = From<VfhDescriptor>(h, "");
    if (v == nullptr) return std::nullopt;
    return AnswerAnnotation{keyword, "(bins " + std::to_string(v->histogram.size()) + ")",
                            v->confidence};
  }
  if (keyword == "class" || keyword == "type") {
    const Classification* c = From<Classification>(h, "Classifier");
    if (c == nullptr) return std::nullopt;
    return AnswerAnnotation{keyword, c->class_name, c->confidence};
  }
  if (keyword == "pose") {
    const Pose* p = From<Pose>(h, "ModelAlignment");
    if (p == nullptr) return std::nullopt;
    const Eigen::Isometry3d X_WO = p->has_world ? p->X_WO : X_WC * p->X_CO;
    return AnswerAnnotation{keyword, PoseText(X_WO), p->confidence};
  }
  return std::nullopt;
}

std::optional<AnswerAnnotation> PartAnswer(const std::string& keyword, const Cas& run,
                                           const Eigen::Isometry3d& X_WC) {
  const Pose* best = nullptr;
  for (const Hypothesis& h : run.hypotheses()) {
    const Detection* part = From<Detection>(h, "CapDetector");
    const Pose* pose = From<Pose>(h, "CapDetector");
    if (part == nullptr || pose == nullptr || part->name != keyword) continue;
    if (best == nullptr || pose->confidence > best->confidence) best = pose;
  }
  if (best == nullptr) return std::nullopt;
  const Eigen::Isometry3d X_WO = best->has_world ? best->X_WO : X_WC * best->X_CO;
  return AnswerAnnotation{keyword,
                          "(center " + Triple(X_WO.translation()).substr(1) + " (axis " +
                              Triple(X_WO.linear() * Eigen::Vector3d::UnitZ()).substr(1),
                          best->confidence};
}

bool OnlyExpertsAnswer(const std::string& keyword) {
  for (const char* k :
       {"opening", "grasp-points", "handle", "keypoints", "sift", "vfh", "cap", "lid"}) {
    if (keyword == k) return true;
  }
  return false;
}

}  // namespace sherlock
