#include "server/daemon/belief_candidates.h"

#include <algorithm>
#include <cmath>

namespace sherlock {
namespace {

// The posterior of each word from the accumulated log-evidence, best first.
std::vector<kb::ScoredValue> Posterior(const FusedAttribute& a) {
  std::vector<kb::ScoredValue> out;
  if (a.log_evidence.empty()) {
    if (!a.value.empty()) out.push_back({a.value, a.confidence});
    return out;
  }
  double top = -INFINITY;
  for (const auto& [word, le] : a.log_evidence) top = std::max(top, le);
  double sum = 0;
  for (const auto& [word, le] : a.log_evidence) sum += std::exp(le - top);
  for (const auto& [word, le] : a.log_evidence) out.push_back({word, std::exp(le - top) / sum});
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return x.confidence != y.confidence ? x.confidence > y.confidence : x.value < y.value;
  });
  return out;
}

}  // namespace

std::vector<kb::CandidateObject> CandidatesFromSnapshot(const WorldSnapshot& snapshot,
                                                        bool include_disappeared) {
  static const std::pair<const char*, const char*> kSymbols[] = {
      {"SemanticColor", "color"}, {"Shape", "shape"}, {"SemanticSize", "size"}};
  std::vector<kb::CandidateObject> out;
  for (const auto& o : snapshot.Confirmed()) {
    if (o->disappeared && !include_disappeared) continue;
    kb::CandidateObject c;
    c.id = o->id;
    for (const auto& [type, attribute] : kSymbols) {
      auto it = o->attributes.find(type);
      if (it != o->attributes.end()) c.symbols[attribute] = Posterior(it->second);
    }
    if (auto it = o->attributes.find("Classification"); it != o->attributes.end()) {
      c.class_name = it->second.value;
      c.class_confidence = it->second.confidence;
    }
    c.extent_m = o->extent_m;
    c.quantities["width"] = std::max(o->extent_m.x(), o->extent_m.y());
    c.quantities["depth"] = std::min(o->extent_m.x(), o->extent_m.y());
    c.quantities["height"] = o->extent_m.z();
    c.quantities["volume"] = o->extent_m.prod();
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    X_WO.translation() = o->position_W;
    c.X_WO = X_WO;
    c.region = o->region;
    out.push_back(std::move(c));
  }
  return out;
}

SnapshotCandidates::Candidates SnapshotCandidates::Of(
    std::shared_ptr<const WorldSnapshot> snapshot) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (snapshot == snapshot_) return candidates_;
  }
  // Made outside the lock: workers asking about the current snapshot meanwhile are not held up.
  auto made =
      std::make_shared<const std::vector<kb::CandidateObject>>(CandidatesFromSnapshot(*snapshot));
  std::lock_guard<std::mutex> lock(mutex_);
  snapshot_ = std::move(snapshot);
  candidates_ = made;
  return made;
}

}  // namespace sherlock
