#include "server/daemon/perception_handler.h"

#include <algorithm>
#include <cstdio>

#include "engine/query/parser.h"
#include "kb/matching/candidate_from_cas.h"
#include "server/daemon/answer_format.h"
#include "server/daemon/belief_candidates.h"

namespace sherlock {
namespace {

// Gives planned hypotheses the id of the belief-state object they coincide with.
void AdoptBeliefIds(std::vector<kb::CandidateObject>& planned,
                    const std::vector<kb::CandidateObject>& believed) {
  for (auto& c : planned) {
    if (!c.X_WO) continue;
    double best = 0.05;
    for (const auto& b : believed) {
      if (!b.X_WO) continue;
      const double d = (c.X_WO->translation() - b.X_WO->translation()).norm();
      if (d < best) {
        best = d;
        c.id = b.id;
      }
    }
  }
}

}  // namespace

void PerceptionHandler::Handle(const IncomingQuery& query, AnswerSink& sink) {
  auto parsed = query::Parse(query.text);
  if (!parsed.ok()) {
    sink.Finish(parsed.status());
    return;
  }
  const query::Query& q = *parsed;
  if (const auto* detect = std::get_if<query::DetectQuery>(&q.body)) {
    Detect(q, detect->description, sink);
  } else if (const auto* inspect = std::get_if<query::InspectQuery>(&q.body)) {
    Inspect(*inspect, sink);
  } else {
    sink.Finish(
        Unimplemented("track, scan and count are not served yet: they come with the "
                      "task-specific experts"));
  }
}

void PerceptionHandler::Detect(const query::Query& query, const query::Description& description,
                               AnswerSink& sink) {
  const LatestAnalysis latest = context_.latest();
  if (latest.cas == nullptr) {
    sink.Finish(Unavailable("no frame has been analysed yet"));
    return;
  }
  const auto snapshot = context_.belief->Snapshot();
  const std::vector<kb::CandidateObject> believed = CandidatesFromSnapshot(*snapshot);
  const SnapshotBeliefs beliefs(believed);
  auto plan = context_.planner->PlanQuery(query, *context_.continuous, &beliefs);
  if (!plan.ok()) {
    sink.Finish(plan.status());
    return;
  }
  const bool needs_more = std::any_of(plan->steps.begin(), plan->steps.end(),
                                      [](const kb::PlannedStep& s) { return !s.from_continuous; });
  std::vector<kb::CandidateObject> candidates;
  std::string source = "belief state";
  if (!needs_more) {
    candidates = believed;
  } else {
    auto pipeline = Pipeline::Build(*context_.registry, plan->ToPipelineSpec("planned"));
    if (!pipeline.ok()) {
      sink.Finish(pipeline.status().WithContext("planned pipeline"));
      return;
    }
    Cas cas(latest.cas->frame_ptr());
    const FrameReport report = context_.executor->Run(*pipeline, cas);
    if (!report.ok()) {
      std::fprintf(stderr, "sherlockd: planned pipeline: %s\n",
                   report.FirstError().ToString().c_str());
    }
    candidates = kb::CandidatesFromCas(cas);
    AdoptBeliefIds(candidates, believed);
    source = "planned pipeline (" + std::to_string(pipeline->steps().size()) + " annotators)";
  }
  auto match = context_.matcher->Match(description, candidates);
  if (!match.ok()) {
    sink.Finish(match.status());
    return;
  }
  std::vector<kb::ObjectMatch> ranked = match->matches;
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.confidence > b.confidence; });
  for (const auto& m : ranked) {
    if (!sink.Send(ToAnswer(candidates[m.index], m.confidence))) return;  // the client left
  }
  if (ranked.empty()) {
    sink.Finish(Status(StatusCode::kOk, match->Explain() + " (from the " + source + ")"));
  } else {
    sink.Finish(
        Status(StatusCode::kOk, std::to_string(ranked.size()) + " matching from the " + source));
  }
}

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
  std::vector<std::string> keywords;
  for (const auto& k : inspect.keywords) keywords.push_back(k.name);
  auto answer = InspectAnswer(*it, *object, keywords);
  if (!answer.ok()) {
    sink.Finish(answer.status());
    return;
  }
  sink.Send(*answer);
  sink.Finish(Status::Ok());
}

}  // namespace sherlock
