// The volumetric count of the supermarket scenario ("count product AN... in a facing"): the
// product's size from the knowledge base, the facing from the query, FacingCount on the latest
// analysed frame.

#include <cstdio>

#include "annotators/experts/facing_count.h"
#include "engine/query/keywords.h"
#include "kb/planning/expert_rules.h"
#include "server/daemon/answer_format.h"
#include "server/daemon/perception_handler.h"

namespace sherlock {
namespace {

// The class the description names: its type, or a (type X) / (class X) attribute.
std::string ClassNamed(const query::Description& d) {
  if (!query::IsGenericType(d.type)) return d.type;
  for (const char* name : {"type", "class"}) {
    if (const query::Attribute* a = d.Find(name)) return query::WordOf(a->value);
  }
  return "";
}

}  // namespace

bool PerceptionHandler::CountByVolume(const query::Description& description, double x, double y,
                                      double z, double width_m, AnswerSink& sink) {
  const kb::KnowledgeBase& kb = context_.planner->kb();
  const std::string name = ClassNamed(description);
  if (name.empty()) return false;
  auto cls = kb.FindClass(name);
  if (!cls.ok()) return false;
  const auto size = kb::ProductSize(kb, *cls);
  if (!size) return false;
  const LatestAnalysis latest = context_.latest();
  if (latest.cas == nullptr) {
    sink.Finish(Unavailable("no frame has been analysed yet"));
    return true;
  }
  FacingSpec facing;
  facing.front_W = {x, y, z};
  facing.width_m = width_m;
  facing.product_size_m = {(*size)[0], (*size)[1], (*size)[2]};
  auto counted = CountFacing(*latest.cas, facing, FacingCountOptions{});
  if (!counted.ok()) {
    sink.Finish(counted.status());
    return true;
  }
  // One answer per product counted, at its place in the row (the first one seen, the others
  // behind it).
  for (int k = 0; k < counted->count; ++k) {
    kb::CandidateObject c;
    c.id = name + "@facing/" + std::to_string(k);
    c.class_name = name;
    c.extent_m = facing.product_size_m;
    Eigen::Isometry3d X_FO = Eigen::Isometry3d::Identity();
    X_FO.translation() =
        Eigen::Vector3d(0, counted->first_front_m + (k + 0.5) * (*size)[1], (*size)[2] / 2);
    c.X_WO = counted->X_WF * X_FO;
    if (!sink.Send(ToAnswer(c, 1.0))) return true;
  }
  char why[200];
  std::snprintf(why, sizeof why,
                " counted in the facing by volume (FacingCount: the first %s %.3f m behind the "
                "shelf front, the shelf %.3f m deep, %.3f m per product)",
                name.c_str(), counted->first_front_m, counted->shelf_depth_m, (*size)[1]);
  sink.Finish(Status(StatusCode::kOk, std::to_string(counted->count) + why));
  return true;
}

}  // namespace sherlock
