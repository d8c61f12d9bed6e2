#include "server/daemon/perception_handler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>

#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "engine/query/units.h"
#include "kb/matching/candidate_from_cas.h"
#include "kb/planning/count_region.h"
#include "server/daemon/answer_format.h"
#include "server/daemon/belief_candidates.h"
#include "server/daemon/planned_run.h"

namespace sherlock {
namespace {

// Whether two boxes could be one object seen twice: their sizes, sorted, agree within
// kSameSizeM or a third on every axis. Without a box (a glass has no depth inside) any size goes.
constexpr double kSameSizeM = 0.03;

bool SameSize(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (a.isZero() || b.isZero()) return true;
  std::array<double, 3> x{a.x(), a.y(), a.z()}, y{b.x(), b.y(), b.z()};
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  for (size_t k = 0; k < 3; ++k) {
    if (std::abs(x[k] - y[k]) > std::max(kSameSizeM, std::max(x[k], y[k]) / 3)) return false;
  }
  return true;
}

// Gives planned hypotheses the id of the belief-state object they coincide with: within 5 cm and
// of a like size, nearest pairs first, each id once. A tube found in its rack, 4.8 cm from the
// rack's centre, is not the rack.
void AdoptBeliefIds(std::vector<kb::CandidateObject>& planned,
                    const std::vector<kb::CandidateObject>& believed) {
  constexpr double kSamePlaceM = 0.05;
  struct Pair {
    double distance;
    size_t planned, believed;
  };
  std::vector<Pair> pairs;
  for (size_t i = 0; i < planned.size(); ++i) {
    if (!planned[i].X_WO) continue;
    for (size_t j = 0; j < believed.size(); ++j) {
      if (!believed[j].X_WO) continue;
      const double d = (planned[i].X_WO->translation() - believed[j].X_WO->translation()).norm();
      if (d < kSamePlaceM && SameSize(planned[i].extent_m, believed[j].extent_m)) {
        pairs.push_back({d, i, j});
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  std::vector<char> named(planned.size(), 0), taken(believed.size(), 0);
  for (const Pair& p : pairs) {
    if (named[p.planned] || taken[p.believed]) continue;
    planned[p.planned].id = believed[p.believed].id;
    named[p.planned] = taken[p.believed] = 1;
  }
}

}  // namespace

void PerceptionHandler::Handle(const IncomingQuery& query, AnswerSink& sink) {
  if (context_.freshness) sink.SetFreshness(context_.freshness());
  auto parsed = query::Parse(query.text);
  if (!parsed.ok()) {
    sink.Finish(parsed.status());
    return;
  }
  const query::Query& q = *parsed;
  if (const auto* detect = std::get_if<query::DetectQuery>(&q.body)) {
    Detect(query.text, q, detect->description, sink);
  } else if (const auto* inspect = std::get_if<query::InspectQuery>(&q.body)) {
    Inspect(*inspect, sink);
  } else {
    Task(query, std::get<query::TaskQuery>(q.body), sink);
  }
}

PlanCache::Entry PerceptionHandler::PlanOf(const std::string& text, const query::Query& query,
                                           const std::vector<kb::CandidateObject>& believed) {
  return plans_.GetOrPlan(PlanCache::Key(text, kb::Planner::BeliefKey(query, believed)), [&] {
    const SnapshotBeliefs beliefs(believed);
    return context_.planner->PlanQuery(query, *context_.continuous, &beliefs);
  });
}

Result<FoundObjects> PerceptionHandler::Find(const std::string& text, const query::Query& query,
                                             const query::Description& description) {
  SnapshotCandidates::Candidates believed = believed_.Of(context_.belief->Snapshot());
  const PlanCache::Entry plan = PlanOf(text, query, *believed);
  if (!plan->ok()) return plan->status();
  return FindPlanned(**plan, description, std::move(believed));
}

Result<FoundObjects> PerceptionHandler::FindPlanned(const kb::Plan& plan,
                                                    const query::Description& description,
                                                    SnapshotCandidates::Candidates believed) {
  FoundObjects found;
  found.source = "belief state";
  if (!NeedsExperts(plan)) {
    // Whether a frame was analysed, without a reference to the latest Cas: holding one, this
    // worker could be the one to drop it after the loop moved on, and free its megabytes of
    // views before answering (a tail of the belief state's answers).
    if (context_.wait_for_frame(0, std::chrono::milliseconds(0)) == 0) {
      return Unavailable("no frame has been analysed yet");
    }
    found.candidates = std::move(believed);
  } else {
    const LatestAnalysis latest = context_.latest();
    if (latest.cas == nullptr) return Unavailable("no frame has been analysed yet");
    SHERLOCK_ASSIGN_OR_RETURN(PlannedRun run,
                              RunPlanned(*context_.registry, *context_.executor, plan,
                                         *context_.continuous, *latest.cas, "planned"));
    if (!run.report.ok()) {
      std::fprintf(stderr, "sherlockd: planned pipeline: %s\n",
                   run.report.FirstError().ToString().c_str());
    }
    std::vector<kb::CandidateObject> planned = kb::CandidatesFromCas(*run.cas);
    AdoptBeliefIds(planned, *believed);
    found.candidates = std::make_shared<const std::vector<kb::CandidateObject>>(std::move(planned));
    found.source = "planned pipeline (" + std::to_string(run.annotators) + " annotators)";
  }
  SHERLOCK_ASSIGN_OR_RETURN(auto match, context_.matcher->Match(description, *found.candidates));
  found.ranked = match.matches;
  std::stable_sort(found.ranked.begin(), found.ranked.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  if (found.ranked.empty()) found.explanation = match.Explain();
  return found;
}

void PerceptionHandler::Detect(const std::string& text, const query::Query& query,
                               const query::Description& description, AnswerSink& sink) {
  auto found = Find(text, query, description);
  if (!found.ok()) {
    sink.Finish(found.status());
    return;
  }
  for (const auto& m : found->ranked) {
    if (!sink.Send(ToAnswer((*found->candidates)[m.index], m.confidence)))
      return;  // the client left
  }
  if (found->ranked.empty()) {
    sink.Finish(Status(StatusCode::kOk, found->explanation + " (from the " + found->source + ")"));
  } else {
    sink.Finish(Status(StatusCode::kOk, std::to_string(found->ranked.size()) +
                                            " matching from the " + found->source));
  }
}

}  // namespace sherlock

namespace sherlock {
namespace {

// (id #obj-3) in a track's target: the object to follow, without matching.
std::optional<std::string> TargetId(const query::Description& d) {
  const query::Attribute* a = d.Find("id");
  if (a == nullptr) return std::nullopt;
  if (const auto* id = std::get_if<query::ObjectId>(&a->value.node)) return id->id;
  return std::nullopt;
}

const char* VerbName(query::Verb v) {
  return v == query::Verb::kTrack ? "track" : v == query::Verb::kScan ? "scan" : "count";
}

}  // namespace

void PerceptionHandler::Task(const IncomingQuery& incoming, const query::TaskQuery& task,
                             AnswerSink& sink) {
  const std::string target = task.target ? query::Print(*task.target) : "";
  if (task.command == query::TaskCommand::kStop) {
    const int n = context_.tasks->Stop(incoming.client_id, task.verb, task.query_id, target);
    if (n == 0) {
      sink.Finish(NotFound(std::string("no running ") + VerbName(task.verb) + " of this client " +
                           (task.query_id ? "started by query " + std::to_string(*task.query_id)
                                          : "with target " + target)));
    } else {
      sink.Finish(Status(StatusCode::kOk, std::string("stopped ") + std::to_string(n) + " " +
                                              VerbName(task.verb) + (n == 1 ? "" : "s")));
    }
    return;
  }
  if (!task.target) {
    sink.Finish(InvalidArgument(std::string(VerbName(task.verb)) + " needs a target"));
    return;
  }
  switch (task.verb) {
    case query::Verb::kCount:
      Count(incoming.text, task, sink);
      return;
    case query::Verb::kTrack:
      Track(incoming, *task.target, sink);
      return;
    default:
      Scan(incoming, *task.target, sink);
      return;
  }
}

void PerceptionHandler::Count(const std::string& text, const query::TaskQuery& task,
                              AnswerSink& sink) {
  auto region = kb::CountRegionOf(*task.target);
  if (!region.ok()) {
    sink.Finish(region.status());
    return;
  }
  const query::Description description = kb::WithoutTaskAttributes(*task.target);
  // Planned like every query: a product of known size in a facing is counted by volume by the
  // expert the knowledge base names; anything else from what a detect of the target finds.
  // One plan: a count's plan without a counting expert is the plan of a detect of the target.
  query::Query count;
  count.body = task;
  SnapshotCandidates::Candidates believed = believed_.Of(context_.belief->Snapshot());
  const PlanCache::Entry plan = PlanOf(text, count, *believed);
  if (!plan->ok()) {
    sink.Finish(plan->status());
    return;
  }
  if (!(*plan)->counting_expert.empty()) {
    CountByVolume(**plan, sink);
    return;
  }
  auto found = FindPlanned(**plan, description, std::move(believed));
  if (!found.ok()) {
    sink.Finish(found.status());
    return;
  }
  int n = 0;
  for (const auto& m : found->ranked) {
    const kb::CandidateObject& c = (*found->candidates)[m.index];
    if (*region) {
      if (!c.X_WO) continue;
      const Eigen::Vector3d p = c.X_WO->translation();
      const double half_width_m = (*region)->width_m / 2;
      if (std::abs(p.x() - (*region)->x) > half_width_m ||
          std::abs(p.y() - (*region)->y) > half_width_m) {
        continue;
      }
    }
    if (!sink.Send(ToAnswer(c, m.confidence))) return;
    ++n;
  }
  std::string why = found->explanation;
  if (n == 0 && why.empty()) why = "none of the matching objects stands in the region";
  sink.Finish(Status(StatusCode::kOk, std::to_string(n) + " counted from the " + found->source +
                                          (n == 0 ? ": " + why : "")));
}

void PerceptionHandler::Track(const IncomingQuery& incoming, const query::Description& target,
                              AnswerSink& sink) {
  auto registered = context_.tasks->Begin(incoming.client_id, incoming.query_id,
                                          query::Verb::kTrack, query::Print(target));
  if (!registered.ok()) {
    sink.Finish(registered.status());
    return;
  }
  const std::shared_ptr<RunningTask> task = *registered;
  std::optional<std::string> id = TargetId(target);
  const query::Description description = kb::WithoutTaskAttributes(target);
  uint64_t seen = 0;
  int updates = 0;
  Status end = Status(StatusCode::kOk, "stopped by (command stop)");
  while (!task->stop) {
    const uint64_t frame = context_.wait_for_frame(seen, std::chrono::milliseconds(200));
    if (!sink.ClientPresent()) break;  // the client went away, even while the object is unseen
    if (frame == seen || task->stop) continue;
    seen = frame;
    const auto snapshot = context_.belief->Snapshot();
    const std::vector<kb::CandidateObject> believed = CandidatesFromSnapshot(*snapshot);
    if (!id) {  // the best match of the description when it is first seen; then that object
      auto match = context_.matcher->Match(description, believed);
      if (!match.ok()) {
        end = match.status();
        break;
      }
      const kb::ObjectMatch* best = nullptr;
      for (const auto& m : match->matches) {
        if (best == nullptr || m.confidence > best->confidence) best = &m;
      }
      if (best == nullptr) continue;
      id = believed[best->index].id;
    }
    auto it = std::find_if(believed.begin(), believed.end(),
                           [&](const kb::CandidateObject& c) { return c.id == *id; });
    if (it == believed.end()) continue;  // not believed (yet, or any more): nothing to say
    AnswerObjectData update = ToAnswer(*it, 1.0);
    update.annotations.push_back({"frame", std::to_string(frame), 1.0});
    if (!sink.Send(update)) break;  // the client went away
    ++updates;
  }
  if (context_.tasks->stopping()) end = Cancelled("sherlockd is stopping");
  context_.tasks->End(task);
  sink.Finish(Status(end.code(), end.message() + " after " + std::to_string(updates) +
                                     " pose updates" + (id ? " of #" + *id : "")));
}

}  // namespace sherlock

namespace sherlock {

void PerceptionHandler::Scan(const IncomingQuery& incoming, const query::Description& target,
                             AnswerSink& sink) {
  auto registered = context_.tasks->Begin(incoming.client_id, incoming.query_id, query::Verb::kScan,
                                          query::Print(target));
  if (!registered.ok()) {
    sink.Finish(registered.status());
    return;
  }
  const std::shared_ptr<RunningTask> task = *registered;
  auto end_task = [&](const Status& s) {
    context_.tasks->End(task);
    sink.Finish(s);
  };
  // The scanning pipeline: what the planner adds to the continuous pipeline for the target.
  query::Query scan;
  scan.body = query::DetectQuery{target};
  const auto believed = CandidatesFromSnapshot(*context_.belief->Snapshot());
  const SnapshotBeliefs beliefs(believed);
  auto plan = context_.planner->PlanQuery(scan, *context_.continuous, &beliefs);
  if (!plan.ok()) return end_task(plan.status());
  auto pipeline = Pipeline::Build(*context_.registry, plan->ToPipelineSpec("scan"));
  if (!pipeline.ok()) return end_task(pipeline.status().WithContext("scanning pipeline"));
  const size_t steps = pipeline->steps().size();
  context_.swap_pipeline(std::make_shared<const Pipeline>(std::move(pipeline).value()));
  // From here the loop runs the scanning pipeline and the belief state fuses its results over
  // the frames; every object that comes to match is sent once.
  std::set<std::string> sent;
  uint64_t seen = context_.wait_for_frame(0, std::chrono::milliseconds(0));
  const uint64_t first = seen;
  Status end = Status(StatusCode::kOk, "stopped by (command stop)");
  while (!task->stop && sink.ClientPresent()) {
    const uint64_t frame = context_.wait_for_frame(seen, std::chrono::milliseconds(200));
    if (frame == seen) continue;
    seen = frame;
    const auto now = CandidatesFromSnapshot(*context_.belief->Snapshot());
    auto match = context_.matcher->Match(target, now);
    if (!match.ok()) {
      end = match.status();
      break;
    }
    bool gone = false;
    for (const auto& m : match->matches) {
      if (!sent.insert(now[m.index].id).second) continue;
      if (!sink.Send(ToAnswer(now[m.index], m.confidence))) gone = true;
    }
    if (gone) break;
  }
  context_.swap_pipeline(nullptr);  // back to the continuous pipeline
  if (context_.tasks->stopping()) end = Cancelled("sherlockd is stopping");
  end_task(Status(end.code(), end.message() + " after " + std::to_string(seen - first) +
                                  " frames of the scanning pipeline (" + std::to_string(steps) +
                                  " annotators): " + std::to_string(sent.size()) + " found"));
}

}  // namespace sherlock
