#include "engine/belief/belief_state.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/belief/belief_store.h"
#include "engine/cas/cas.h"

namespace sherlock {
namespace {

// Position, size and histogram of a matched object follow new observations with this weight.
constexpr double kSmoothing = 0.3;
// The time decay widens the gate at most this many times.
constexpr double kMaxGateGrowth = 3.0;
// Attribute words compared between an observation and an object in the matching cost.
constexpr const char* kMatchedAttributes[] = {"SemanticColor", "Shape", "Classification"};

double SizeDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double la = a.maxCoeff(), lb = b.maxCoeff();
  if (la <= 0 || lb <= 0) return 0.5;
  return std::min(1.0, std::abs(la - lb) / std::max(la, lb));
}

// Mutual best matches among `candidates` (each with a cost), repeated until none is added.
std::vector<std::pair<int, int>> MutualBest(std::vector<std::tuple<int, int, double>> candidates,
                                            int observations) {
  std::vector<std::pair<int, int>> pairs;
  std::vector<char> obs_taken(observations, 0);
  std::unordered_map<int, char> slot_taken;
  for (bool added = true; added;) {
    added = false;
    std::vector<int> best_slot(observations, -1);
    std::vector<double> best_obs_cost(observations, std::numeric_limits<double>::infinity());
    std::unordered_map<int, std::pair<int, double>> best_obs;  // slot -> (obs, cost)
    for (const auto& [o, s, cost] : candidates) {
      if (obs_taken[o] || slot_taken.count(s)) continue;
      if (cost < best_obs_cost[o]) {
        best_obs_cost[o] = cost;
        best_slot[o] = s;
      }
      auto [it, inserted] = best_obs.try_emplace(s, o, cost);
      if (!inserted && cost < it->second.second) it->second = {o, cost};
    }
    for (int o = 0; o < observations; ++o) {
      const int s = best_slot[o];
      if (s < 0 || best_obs[s].first != o) continue;
      pairs.emplace_back(o, s);
      obs_taken[o] = 1;
      slot_taken[s] = 1;
      added = true;
    }
  }
  return pairs;
}

// Where an observed object stands: its centre, at a little above its lowest point when that is
// known (a few stray points below the object must not take it out of a region).
constexpr double kStandingAbove_m = 0.05;
Eigen::Vector3d StandingPoint(const Observation& obs) {
  if (!std::isfinite(obs.bottom_z_W)) return obs.position_W;
  return {obs.position_W.x(), obs.position_W.y(), obs.bottom_z_W + kStandingAbove_m};
}

}  // namespace

BeliefState::BeliefState(BeliefStateOptions options, ExpertReliabilities reliabilities)
    : options_(std::move(options)),
      reliabilities_(std::move(reliabilities)),
      filter_(options_.filters),
      grid_(options_.identity.grid_cell_m),
      snapshot_(std::make_shared<WorldSnapshot>()) {}

BeliefState::~BeliefState() = default;

Result<std::unique_ptr<BeliefState>> BeliefState::Open(BeliefStateOptions options,
                                                       ExpertReliabilities reliabilities) {
  std::unique_ptr<BeliefState> state(new BeliefState(std::move(options), std::move(reliabilities)));
  if (!state->options_.persist_dir.empty()) {
    RecoveredBelief recovered;
    auto store = BeliefStore::Open(state->options_.persist_dir, &recovered);
    if (!store.ok()) return store.status();
    state->store_ = std::move(*store);
    state->recovery_report_ = recovered.report;
    state->next_id_ = recovered.next_id;
    int64_t stamp_ns = 0;
    for (BeliefObject& object : recovered.objects) {
      stamp_ns = std::max(stamp_ns, object.last_seen_ns);
      state->AddObject(std::make_shared<const BeliefObject>(std::move(object)));
    }
    state->Publish(stamp_ns);
  }
  return state;
}

std::shared_ptr<const WorldSnapshot> BeliefState::Snapshot() const {
  std::lock_guard<std::mutex> lock(snapshot_mu_);
  return snapshot_;
}

Status BeliefState::SetActiveRegions(std::vector<std::string> names) {
  for (const std::string& name : names) {
    const bool known = std::any_of(options_.regions.begin(), options_.regions.end(),
                                   [&](const MapRegion& r) { return r.name == name; });
    if (!known) return InvalidArgument("region '" + name + "' is not in the semantic map");
  }
  active_regions_ = std::set<std::string>(names.begin(), names.end());
  return Status::Ok();
}

bool BeliefState::InActiveRegion(const Eigen::Vector3d& p_W) const {
  if (!options_.filters.region_of_interest || options_.regions.empty()) return true;
  for (const MapRegion& region : options_.regions) {
    if ((active_regions_.empty() || active_regions_.count(region.name)) && region.Contains(p_W)) {
      return true;
    }
  }
  return false;
}

std::string BeliefState::RegionOf(const Eigen::Vector3d& p_W) const {
  for (const MapRegion& region : options_.regions) {
    if (region.Contains(p_W)) return region.name;
  }
  return "";
}

UpdateReport BeliefState::Update(const Cas& cas) {
  UpdateReport report;
  report.verdict = filter_.Judge(cas);
  // An unchanged scene changes nothing believed, but a tentative object is confirmed by counting
  // the frames it is seen in: skipping would leave what a still camera saw first tentative for
  // good (a daemon fed a recording at twice its rate saw one of two views only, and believed
  // nothing). So such a frame is used until nothing is tentative.
  if (report.verdict == FrameVerdict::kStaticScene &&
      std::any_of(objects_.begin(), objects_.end(), [](const auto& o) { return !o->confirmed; })) {
    report.verdict = FrameVerdict::kUse;
  }
  if (report.verdict != FrameVerdict::kUse) {
    if (ApplyInspected()) Publish(cas.frame().stamp_ns);
    return report;
  }
  const Frame& frame = cas.frame();
  CameraView view{frame.X_WC, frame.intrinsics, &frame.depth_m, frame.stamp_ns};
  return Integrate(ObservationsOf(cas), view);
}

double BeliefState::AppearanceCost(const Observation& obs, const BeliefObject& object) const {
  const IdentityOptions& o = options_.identity;
  double cost = o.histogram_weight * HistogramDistance(obs.histogram, object.histogram) +
                o.size_weight * SizeDistance(obs.extent_m, object.extent_m);
  for (const char* type : kMatchedAttributes) {
    auto it = object.attributes.find(type);
    if (it == object.attributes.end()) continue;
    for (const ExpertVote& vote : obs.votes) {
      if (vote.type == type) {
        if (vote.value != it->second.value) cost += o.attribute_weight * it->second.confidence;
        break;
      }
    }
  }
  return cost;
}

bool BeliefState::ExpectedVisible(const BeliefObject& object, const CameraView& view) const {
  const IdentityOptions& o = options_.identity;
  const Eigen::Isometry3d X_CW = view.X_WC ? view.X_WC->inverse() : Eigen::Isometry3d::Identity();
  const Eigen::Vector3d centre_C = X_CW * object.position_W;
  if (centre_C.z() < 0.2 || centre_C.norm() > o.max_view_distance_m) return false;
  const bool has_depth = view.depth_m != nullptr && view.depth_m->width() == view.intrinsics.width;
  // Points on the object's top face (its centre and a 3 x 3 grid a little inside its edges): the
  // centre alone misjudges an object behind another, whose centre is hidden while its top shows
  // (judged hidden, it is never missed once picked) or the reverse. The object counts as visible
  // when enough of the points project inside the image onto a depth that does not hide them.
  const double top_z = object.position_W.z() + 0.5 * object.extent_m.z();
  const double half_x = 0.35 * object.extent_m.x(), half_y = 0.35 * object.extent_m.y();
  int points = 0, visible = 0;
  for (int i = -1; i <= 1; ++i) {
    for (int j = -1; j <= 1; ++j) {
      ++points;
      const Eigen::Vector3d p_W(object.position_W.x() + i * half_x,
                                object.position_W.y() + j * half_y, top_z);
      const Eigen::Vector3d p_C = X_CW * p_W;
      if (p_C.z() < 0.2) continue;
      const Eigen::Vector2f uv = view.intrinsics.Project(p_C.cast<float>());
      const long u = std::lround(uv.x()), v = std::lround(uv.y());
      if (u < o.border_px || v < o.border_px || u >= view.intrinsics.width - o.border_px ||
          v >= view.intrinsics.height - o.border_px) {
        continue;
      }
      if (!has_depth) {
        ++visible;
        continue;
      }
      const float depth = view.depth_m->data()[static_cast<size_t>(v) * view.depth_m->width() + u];
      // No depth there: cannot tell, so not counted as seen.
      if (std::isfinite(depth) && depth >= p_C.z() - o.occlusion_margin_m) ++visible;
    }
  }
  return visible >= o.min_visible_share * points;
}

void BeliefState::Absorb(const Observation& obs, int64_t stamp_ns, bool jump,
                         BeliefObject* object) const {
  const double a = (jump || object->observations == 0) ? 1.0 : kSmoothing;
  object->position_W = (1 - a) * object->position_W + a * obs.position_W;
  object->extent_m = (1 - a) * object->extent_m + a * obs.extent_m;
  if (object->histogram.size() != obs.histogram.size()) {
    object->histogram = obs.histogram;
  } else {
    for (size_t i = 0; i < obs.histogram.size(); ++i) {
      object->histogram[i] = (1 - a) * object->histogram[i] + a * obs.histogram[i];
    }
  }
  for (const ExpertVote& vote : obs.votes) {
    reliabilities_.Accumulate(vote, &object->attributes[vote.type]);
  }
  object->region = RegionOf(object->position_W);
  if (object->observations == 0) object->first_seen_ns = stamp_ns;
  object->last_seen_ns = stamp_ns;
  ++object->observations;
  object->misses = 0;
  object->disappeared = false;
  if (object->observations >= options_.identity.confirm_after) object->confirmed = true;
}

UpdateReport BeliefState::Integrate(std::vector<Observation> observations, const CameraView& view) {
  const IdentityOptions& o = options_.identity;
  ApplyInspected();  // published with this frame's changes
  UpdateReport report;
  const size_t before = observations.size();
  std::erase_if(observations,
                [&](const Observation& obs) { return !InActiveRegion(StandingPoint(obs)); });
  report.outside_region = static_cast<int>(before - observations.size());
  report.observations = static_cast<int>(observations.size());
  const int n = static_cast<int>(observations.size());

  // 1. Candidates near each observation, gated by a radius that widens with the time since the
  //    object was last seen.
  std::vector<std::tuple<int, int, double>> candidates;
  std::vector<int> near;
  for (int i = 0; i < n; ++i) {
    const Observation& obs = observations[i];
    near.clear();
    grid_.Near(obs.position_W, o.gate_radius_m * kMaxGateGrowth, &near);
    for (int slot : near) {
      const BeliefObject& object = *objects_[slot];
      const double age_s = std::max<double>(0.0, (view.stamp_ns - object.last_seen_ns) * 1e-9);
      const double gate =
          o.gate_radius_m * std::min(kMaxGateGrowth, 1.0 + o.gate_growth_per_s * age_s);
      const double distance = (obs.position_W - object.position_W).norm();
      if (distance > gate) continue;
      const double cost = o.position_weight * distance / gate + AppearanceCost(obs, object);
      if (cost <= o.max_cost) candidates.emplace_back(i, slot, cost);
    }
  }
  std::vector<std::pair<int, int>> matches = MutualBest(std::move(candidates), n);
  std::vector<int> slot_of_obs(n, -1);
  std::set<int> matched_slots;
  for (const auto& [i, slot] : matches) {
    slot_of_obs[i] = slot;
    matched_slots.insert(slot);
  }
  report.matched = static_cast<int>(matches.size());

  // 2. Objects the camera should have seen but did not (outside the frustum, occluded, or out of
  //    the region of interest they keep their state).
  std::vector<int> in_view;
  if (view.X_WC) {
    const Eigen::Vector3d c = view.X_WC->translation();
    const double r = o.max_view_distance_m;
    grid_.InBox({c.x() - r, c.y() - r}, {c.x() + r, c.y() + r}, &in_view);
  } else {
    grid_.InBox({-o.max_view_distance_m, -o.max_view_distance_m},
                {o.max_view_distance_m, o.max_view_distance_m}, &in_view);
  }
  std::vector<int> missed;
  for (int slot : in_view) {
    if (matched_slots.count(slot)) continue;
    const BeliefObject& object = *objects_[slot];
    if (object.disappeared || !InActiveRegion(object.position_W)) continue;
    if (ExpectedVisible(object, view)) missed.push_back(slot);
  }

  // 3. Observations left over take the id of a confirmed object that vanished elsewhere (missed
  //    now, or disappeared before) when they look alike: a picked-and-placed object keeps its id.
  std::vector<std::tuple<int, int, double>> reappear;
  std::vector<int> vanished(vanished_slots_.begin(), vanished_slots_.end());
  for (int slot : missed) {
    if (objects_[slot]->confirmed) vanished.push_back(slot);
  }
  for (int i = 0; i < n; ++i) {
    if (slot_of_obs[i] >= 0) continue;
    for (int slot : vanished) {
      const double cost = AppearanceCost(observations[i], *objects_[slot]);
      if (cost <= o.reappear_max_cost) reappear.emplace_back(i, slot, cost);
    }
  }
  std::vector<int> reidentified_slots;
  for (const auto& [i, slot] : MutualBest(std::move(reappear), n)) {
    slot_of_obs[i] = slot;
    matched_slots.insert(slot);
    reidentified_slots.push_back(slot);
    ++report.reidentified;
  }

  // 4. Apply: matched objects absorb their observation (copy-on-write), missed ones count a miss,
  //    the rest become new tentative objects.
  for (int i = 0; i < n; ++i) {
    const int slot = slot_of_obs[i];
    if (slot < 0) continue;
    auto updated = std::make_shared<BeliefObject>(*objects_[slot]);
    const bool jump = std::find(reidentified_slots.begin(), reidentified_slots.end(), slot) !=
                      reidentified_slots.end();
    Absorb(observations[i], view.stamp_ns, jump, updated.get());
    report.assignments.emplace_back(observations[i].hypothesis_id, updated->id);
    ReplaceObject(slot, std::move(updated));
  }
  std::vector<int> forget;
  std::vector<std::string> newly_disappeared;
  for (int slot : missed) {
    if (matched_slots.count(slot)) continue;
    ++report.missed;
    auto updated = std::make_shared<BeliefObject>(*objects_[slot]);
    ++updated->misses;
    if (!updated->confirmed && updated->misses >= o.forget_tentative_after) {
      forget.push_back(slot);
      continue;
    }
    if (updated->confirmed && !updated->disappeared && updated->misses >= o.disappear_after) {
      updated->disappeared = true;
      ++report.disappeared;
      newly_disappeared.push_back(updated->id);
    }
    ReplaceObject(slot, std::move(updated));
  }
  // Remove from the highest slot down: RemoveObject moves the last slot into the freed one.
  std::sort(forget.rbegin(), forget.rend());
  for (int slot : forget) {
    RemoveObject(slot);
    ++report.forgotten;
  }
  for (int i = 0; i < n; ++i) {
    if (slot_of_obs[i] >= 0) continue;
    auto object = std::make_shared<BeliefObject>();
    object->id = "obj-" + std::to_string(next_id_++);
    Absorb(observations[i], view.stamp_ns, true, object.get());
    report.assignments.emplace_back(observations[i].hypothesis_id, object->id);
    AddObject(std::move(object));
    ++report.created;
  }
  report.reidentified += MergeMovedObjects(newly_disappeared);
  Publish(view.stamp_ns);
  return report;
}

int BeliefState::MergeMovedObjects(const std::vector<std::string>& disappeared_ids) {
  const IdentityOptions& o = options_.identity;
  if (o.reappear_window_s <= 0) return 0;
  const auto window_ns = static_cast<int64_t>(o.reappear_window_s * 1e9);
  int merged = 0;
  for (const std::string& id : disappeared_ids) {
    auto it = slot_of_id_.find(id);
    if (it == slot_of_id_.end()) continue;
    const BeliefObject& gone = *objects_[it->second];
    // The newer object as if observed now: its position, size, colours and fused words.
    int best_slot = -1;
    double best_cost = o.reappear_max_cost;
    for (size_t slot = 0; slot < objects_.size(); ++slot) {
      const BeliefObject& newer = *objects_[slot];
      if (newer.disappeared || newer.first_seen_ns <= gone.last_seen_ns ||
          newer.first_seen_ns - gone.last_seen_ns > window_ns) {
        continue;
      }
      Observation as_seen;
      as_seen.position_W = newer.position_W;
      as_seen.extent_m = newer.extent_m;
      as_seen.histogram = newer.histogram;
      for (const auto& [type, attribute] : newer.attributes) {
        as_seen.votes.push_back({type, "belief", attribute.value, attribute.confidence});
      }
      const double cost = AppearanceCost(as_seen, gone);
      if (cost <= best_cost) best_cost = cost, best_slot = static_cast<int>(slot);
    }
    if (best_slot < 0) continue;
    // The vanished object takes over the newer one's state and evidence, and keeps its id.
    const BeliefObject& newer = *objects_[best_slot];
    auto moved = std::make_shared<BeliefObject>(newer);
    moved->id = gone.id;
    moved->first_seen_ns = gone.first_seen_ns;
    moved->observations = gone.observations + newer.observations;
    moved->confirmed = true;
    // What inspect measured of it before it was moved still holds unless measured again since.
    moved->inspected.insert(gone.inspected.begin(), gone.inspected.end());
    for (const auto& [type, attribute] : gone.attributes) {
      FusedAttribute& sum = moved->attributes[type];
      if (sum.log_evidence.empty()) {
        sum = attribute;
        continue;
      }
      for (const auto& [word, evidence] : attribute.log_evidence)
        sum.log_evidence[word] += evidence;
      reliabilities_.Decide(type, &sum);
    }
    const std::string newer_id = newer.id;
    ReplaceObject(slot_of_id_.at(gone.id), std::move(moved));
    RemoveObject(slot_of_id_.at(newer_id));
    ++merged;
  }
  return merged;
}

int BeliefState::AddObject(std::shared_ptr<const BeliefObject> object) {
  const int slot = static_cast<int>(objects_.size());
  grid_.Insert(slot, object->position_W);
  slot_of_id_[object->id] = slot;
  if (object->confirmed && object->disappeared) vanished_slots_.insert(slot);
  dirty_ids_.insert(object->id);
  erased_ids_.erase(object->id);
  objects_.push_back(std::move(object));
  return slot;
}

void BeliefState::ReplaceObject(int slot, std::shared_ptr<const BeliefObject> object) {
  const BeliefObject& old = *objects_[slot];
  if (old.position_W != object->position_W) {
    grid_.Remove(slot, old.position_W);
    grid_.Insert(slot, object->position_W);
  }
  if (object->confirmed && object->disappeared) {
    vanished_slots_.insert(slot);
  } else {
    vanished_slots_.erase(slot);
  }
  dirty_ids_.insert(object->id);
  objects_[slot] = std::move(object);
}

void BeliefState::RemoveObject(int slot) {
  const int last = static_cast<int>(objects_.size()) - 1;
  const std::string id = objects_[slot]->id;
  grid_.Remove(slot, objects_[slot]->position_W);
  vanished_slots_.erase(slot);
  slot_of_id_.erase(id);
  dirty_ids_.erase(id);
  erased_ids_.insert(id);
  if (slot != last) {
    grid_.Remove(last, objects_[last]->position_W);
    grid_.Insert(slot, objects_[last]->position_W);
    if (vanished_slots_.erase(last)) vanished_slots_.insert(slot);
    slot_of_id_[objects_[last]->id] = slot;
    objects_[slot] = std::move(objects_[last]);
  }
  objects_.pop_back();
}

void BeliefState::AddInspected(const std::string& id,
                               std::map<std::string, InspectedAttribute> values) {
  if (values.empty()) return;
  std::lock_guard lock(inspected_mu_);
  pending_inspected_.emplace_back(id, std::move(values));
}

bool BeliefState::ApplyInspected() {
  std::vector<std::pair<std::string, std::map<std::string, InspectedAttribute>>> pending;
  {
    std::lock_guard lock(inspected_mu_);
    pending.swap(pending_inspected_);
  }
  bool changed = false;
  for (auto& [id, values] : pending) {
    const auto it = slot_of_id_.find(id);
    if (it == slot_of_id_.end()) continue;
    auto updated = std::make_shared<BeliefObject>(*objects_[it->second]);
    for (auto& [keyword, value] : values) updated->inspected[keyword] = std::move(value);
    if (*updated == *objects_[it->second]) continue;
    ReplaceObject(it->second, std::move(updated));
    changed = true;
  }
  return changed;
}

void BeliefState::Publish(int64_t stamp_ns) {
  auto snapshot = std::make_shared<const WorldSnapshot>(objects_, ++version_, stamp_ns);
  std::lock_guard<std::mutex> lock(snapshot_mu_);
  snapshot_ = std::move(snapshot);
}

Status BeliefState::Acknowledge() {
  if (store_ == nullptr) return Status::Ok();
  for (const std::string& id : erased_ids_) store_->Erase(id, next_id_);
  for (const std::string& id : dirty_ids_) {
    auto it = slot_of_id_.find(id);
    if (it != slot_of_id_.end()) store_->Put(*objects_[it->second], next_id_);
  }
  SHERLOCK_RETURN_IF_ERROR(store_->Sync());
  erased_ids_.clear();
  dirty_ids_.clear();
  if (store_->log_records() >= options_.compact_after_records) {
    SHERLOCK_RETURN_IF_ERROR(store_->Compact(objects_, next_id_));
  }
  return Status::Ok();
}

}  // namespace sherlock
