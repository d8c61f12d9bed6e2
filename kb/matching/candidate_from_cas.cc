#include "kb/matching/candidate_from_cas.h"

#include <algorithm>

#include "engine/cas/annotations.h"

namespace sherlock::kb {
namespace {

std::vector<ScoredValue> Ranked(const std::map<std::string, double>& scores,
                                const std::string& best, double best_confidence) {
  std::vector<ScoredValue> out;
  for (const auto& [value, score] : scores) out.push_back({value, score});
  std::sort(out.begin(), out.end(), [&](const ScoredValue& a, const ScoredValue& b) {
    if ((a.value == best) != (b.value == best)) return a.value == best;
    return a.confidence > b.confidence;
  });
  if (out.empty() && !best.empty()) out.push_back({best, best_confidence});
  return out;
}

}  // namespace

std::vector<CandidateObject> CandidatesFromCas(const Cas& cas) {
  std::vector<CandidateObject> out;
  const auto& X_WC = cas.frame().X_WC;
  for (const Hypothesis& h : cas.hypotheses()) {
    CandidateObject c;
    c.id = "h" + std::to_string(h.id());
    if (const auto* color = h.Get<SemanticColor>()) {
      c.symbols["color"] = Ranked(color->shares, color->color, color->confidence);
    }
    if (const auto* shape = h.Get<Shape>()) {
      c.symbols["shape"] = Ranked(shape->scores, shape->shape, shape->confidence);
    }
    if (const auto* size = h.Get<SemanticSize>()) {
      c.symbols["size"] = Ranked(size->scores, size->size, size->confidence);
    }
    if (const auto* cls = h.Get<Classification>()) {
      c.class_name = cls->class_name;
      c.class_confidence = cls->confidence;
    }
    if (const auto* g = h.Get<Geometry>()) {
      c.extent_m = g->extent_m;
      c.quantities["width"] = std::max(g->extent_m.x(), g->extent_m.y());
      c.quantities["depth"] = std::min(g->extent_m.x(), g->extent_m.y());
      c.quantities["height"] = g->extent_m.z();
      c.quantities["volume"] = g->volume_m3;
      if (X_WC) {
        Eigen::Isometry3d X_CO = Eigen::Isometry3d::Identity();
        X_CO.linear() = g->orientation_C.toRotationMatrix();
        X_CO.translation() = g->center_C;
        c.X_WO = *X_WC * X_CO;
      }
    }
    // A fitted cylinder measures the volume better than the box; its inner volume is the
    // capacity of a container (expert_knowledge.ttl).
    if (const auto* fit = h.Get<ModelFit>()) {
      c.quantities["volume"] = fit->volume_m3;
      if (fit->model == "cylinder") c.quantities["capacity"] = fit->volume_m3;
    }
    if (const auto* pose = h.Get<Pose>()) {
      if (pose->has_world) {
        c.X_WO = pose->X_WO;
      } else if (X_WC) {
        c.X_WO = *X_WC * pose->X_CO;
      }
    }
    // Without a box or a pose (a glass: no depth inside its outline) an object is where its
    // generator put it.
    if (!c.X_WO && X_WC) {
      if (const auto* cluster = h.Get<Cluster>()) {
        Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
        X_WO.translation() = *X_WC * cluster->centroid_C;
        c.X_WO = X_WO;
      }
    }
    if (const auto* location = h.Get<Location>()) {
      c.region = location->region;
      c.region_category = location->category;
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace sherlock::kb
