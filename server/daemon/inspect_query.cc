// (inspect #uid :k ...): the planner picks the experts the object's class and shape call for
// (expert_knowledge.ttl); they run on the latest frame and answer what they measured; the belief
// state answers the rest.

#include <algorithm>
#include <optional>

#include "engine/belief/observation.h"
#include "server/daemon/answer_format.h"
#include "server/daemon/belief_candidates.h"
#include "server/daemon/expert_answers.h"
#include "server/daemon/perception_handler.h"
#include "server/daemon/planned_run.h"

namespace sherlock {
namespace {

// Keywords the belief state alone knows: nothing perceives them, so they are not planned.
bool BeliefOnly(const std::string& keyword) { return keyword == "last-seen"; }

// How far the latest frame's hypothesis may lie from where the belief state holds the object
// (its position is smoothed over frames) when the belief state did not use that frame.
constexpr double kSameObject_m = 0.06;

// The latest frame's hypothesis of object `id`: the one the belief state assigned to it, or,
// when the belief state skipped the frame (a static scene, a blurred frame), the one nearest
// where it is believed.
std::optional<int> HypothesisOf(const LatestAnalysis& latest, const std::string& id,
                                const Eigen::Vector3d& position_W) {
  for (const auto& [hypothesis, object] : latest.assignments) {
    if (object == id) return hypothesis;
  }
  std::optional<int> best;
  double best_m = kSameObject_m;
  for (const Observation& obs : ObservationsOf(*latest.cas)) {
    const double d = (obs.position_W - position_W).norm();
    if (d < best_m) best_m = d, best = obs.hypothesis_id;
  }
  return best;
}

// Keywords an expert measures and the belief object keeps (AddInspected). Class and pose are
// not: the belief state fuses the class over frames, and the pose is its position.
bool Kept(const std::string& keyword) {
  return OnlyExpertsAnswer(keyword) || keyword == "volume" || keyword == "capacity";
}

// What the object is, not where: holds after a move.
bool Intrinsic(const std::string& keyword) {
  for (const char* k : {"volume", "capacity", "keypoints", "sift", "vfh"}) {
    if (keyword == k) return true;
  }
  return false;
}

// The kept measurement of `keyword`, unless it is bound to a place the object has left.
const InspectedAttribute* StillHolds(const std::string& keyword, const BeliefObject& object) {
  const auto it = object.inspected.find(keyword);
  if (it == object.inspected.end()) return nullptr;
  const double moved_m = (object.position_W - it->second.object_position_W).norm();
  return Intrinsic(keyword) || moved_m < kSameObject_m ? &it->second : nullptr;
}

// Every planned keyword of `perceived` measured before and still holding.
bool AllMeasuredBefore(const query::InspectQuery& perceived, const BeliefObject& object) {
  return !perceived.keywords.empty() &&
         std::all_of(perceived.keywords.begin(), perceived.keywords.end(),
                     [&](const auto& k) { return StillHolds(k.name, object) != nullptr; });
}

std::string Experts(const kb::Plan& plan) {
  std::string out;
  for (const kb::PlannedStep& step : plan.steps) {
    if (!step.from_continuous) out += (out.empty() ? "" : ", ") + step.annotator;
  }
  return out;
}

}  // namespace

void PerceptionHandler::Inspect(const query::InspectQuery& inspect, AnswerSink& sink) {
  const auto snapshot = context_.belief->Snapshot();
  const auto object = snapshot->Find(inspect.object_id);
  if (object == nullptr) {
    sink.Finish(NotFound("no object #" + inspect.object_id + " in the belief state"));
    return;
  }
  std::vector<kb::CandidateObject> all = CandidatesFromSnapshot(*snapshot, true);
  auto it = std::find_if(all.begin(), all.end(),
                         [&](const auto& c) { return c.id == inspect.object_id; });
  if (it == all.end()) {
    sink.Finish(FailedPrecondition("#" + inspect.object_id + " is still tentative"));
    return;
  }
  const kb::CandidateObject candidate = *it;
  // The experts the keywords need for this object, planned from what the belief state knows of
  // it (its fused class and shape).
  query::Query planned;
  query::InspectQuery perceived{inspect.object_id, {}};
  for (const auto& k : inspect.keywords) {
    if (!BeliefOnly(k.name)) perceived.keywords.push_back(k);
  }
  planned.body = perceived;
  std::unique_ptr<Cas> measured_cas;
  const Hypothesis* measured = nullptr;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  std::string source = "from the belief state";
  std::string measured_by;  // the experts that ran, when they did
  if (!perceived.keywords.empty()) {
    const SnapshotBeliefs beliefs(std::move(all));
    auto plan = context_.planner->PlanQuery(planned, *context_.continuous, &beliefs);
    if (!plan.ok()) {
      sink.Finish(plan.status());
      return;
    }
    if (NeedsExperts(*plan)) {
      const LatestAnalysis latest = context_.latest();
      if (latest.cas == nullptr) {
        sink.Finish(Unavailable("no frame has been analysed yet"));
        return;
      }
      const std::string experts = Experts(*plan);
      const std::optional<int> seen = HypothesisOf(latest, inspect.object_id, object->position_W);
      if (!seen && AllMeasuredBefore(perceived, *object)) {
        const InspectedAttribute& first = *StillHolds(perceived.keywords.front().name, *object);
        source = "from the belief state: #" + inspect.object_id +
                 " is not seen in the latest frame; measured by " + first.measured_by +
                 " on the frame of " + std::to_string(first.stamp_ns) + " ns";
      } else if (!seen) {
        sink.Finish(NotFound("#" + inspect.object_id + " is not seen in the latest frame, so " +
                             experts + " cannot measure it"));
        return;
      } else {
        auto run = RunPlanned(*context_.registry, *context_.executor, *plan, *context_.continuous,
                              *latest.cas, "inspect", std::vector<int>{*seen});
        if (!run.ok()) {
          sink.Finish(run.status());
          return;
        }
        measured_cas = std::move(run->cas);
        measured = &measured_cas->hypotheses().front();
        X_WC = measured_cas->frame().X_WC.value_or(Eigen::Isometry3d::Identity());
        measured_by = experts;
        source = "measured by " + experts + " on the latest frame";
        if (!run->report.ok()) source += " (" + run->report.FirstError().ToString() + ")";
      }
    }
  }
  auto answer = InspectAnswer(candidate, *object, {});
  if (!answer.ok()) {
    sink.Finish(answer.status());
    return;
  }
  std::map<std::string, InspectedAttribute> kept;  // added to the object in the belief state
  for (const auto& k : inspect.keywords) {
    if (measured != nullptr) {
      const bool part = k.name == "cap" || k.name == "lid";
      if (auto value = part ? PartAnswer(k.name, *measured_cas, X_WC)
                            : ExpertAnswer(k.name, *measured, X_WC)) {
        answer->inspected.push_back(*value);
        if (Kept(k.name)) {
          kept[k.name] = {value->value, value->confidence, measured_by,
                          measured_cas->frame().stamp_ns, object->position_W};
        }
        continue;
      }
      if (OnlyExpertsAnswer(k.name)) {  // its expert ran and found nothing
        answer->inspected.push_back({k.name, "none", 0.0});
        continue;
      }
    } else if (const InspectedAttribute* before = StillHolds(k.name, *object)) {
      // Not measured now: what its experts measured when it was seen.
      answer->inspected.push_back({k.name, before->value, before->confidence});
      continue;
    }
    auto believed = InspectAnswer(candidate, *object, {k.name});
    if (!believed.ok()) {
      sink.Finish(believed.status());
      return;
    }
    answer->inspected.push_back(believed->inspected.front());
  }
  context_.belief->AddInspected(inspect.object_id, std::move(kept));
  sink.Send(*answer);
  sink.Finish(Status(StatusCode::kOk, source));
}

}  // namespace sherlock
