// The volumetric count of the supermarket scenario ("count product AN... in a facing"): the
// planner's count pipeline (the counting expert the knowledge base names, told the facing and
// the product's size, and the preprocessing it reads) on the latest analysed frame.

#include <cstdio>

#include "kb/matching/candidate_from_cas.h"
#include "server/daemon/answer_format.h"
#include "server/daemon/perception_handler.h"
#include "server/daemon/planned_run.h"

namespace sherlock {

void PerceptionHandler::CountByVolume(const kb::Plan& plan, AnswerSink& sink) {
  const LatestAnalysis latest = context_.latest();
  if (latest.cas == nullptr) {
    sink.Finish(Unavailable("no frame has been analysed yet"));
    return;
  }
  // No hypothesis of the latest frame is kept: the counting expert's are the products.
  auto run = RunPlanned(*context_.registry, *context_.executor, plan, *context_.continuous,
                        *latest.cas, "count", std::vector<int>{});
  if (!run.ok()) {
    sink.Finish(run.status());
    return;
  }
  // A facing the frame does not show (no shelf front, no back panel) is an error naming what
  // was not seen, not a count of 0.
  if (!run->report.ok()) {
    sink.Finish(run->report.FirstError());
    return;
  }
  std::string class_name;
  for (const kb::PlannedStep& step : plan.steps) {
    if (step.annotator != plan.counting_expert) continue;
    if (auto it = step.params.find("product_class"); it != step.params.end()) {
      if (const auto* name = std::get_if<std::string>(&it->second)) class_name = *name;
    }
  }
  // Only the counting expert makes hypotheses in this pipeline: one per product, at its place in
  // the row (the first one seen, the others behind it).
  std::vector<kb::CandidateObject> counted = kb::CandidatesFromCas(*run->cas);
  for (size_t k = 0; k < counted.size(); ++k) {
    counted[k].id = class_name + "@facing/" + std::to_string(k);
    if (!sink.Send(ToAnswer(counted[k], 1.0))) return;  // the client left
  }
  std::string steps;
  for (const kb::PlannedStep& step : plan.steps)
    steps += (steps.empty() ? "" : ", ") + step.annotator;
  sink.Finish(Status(StatusCode::kOk, std::to_string(counted.size()) +
                                          " counted in the facing by volume (" +
                                          plan.counting_expert + ", planned: " + steps + ")"));
}

}  // namespace sherlock
