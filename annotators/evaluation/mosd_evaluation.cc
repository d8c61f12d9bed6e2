#include "annotators/evaluation/mosd_evaluation.h"

#include <cstdio>

#include "engine/sources/pcd_file.h"

namespace sherlock {

std::string MosdCategory(int index) {
  if (index < 0 || index > 44) return "";
  if (index <= 16) return "boxes";
  if (index <= 24) return "stacked";
  if (index <= 32) return "occluded";
  return "cylindric";
}

Result<std::vector<MosdSceneResult>> EvaluateMosd(
    const std::string& folder, const Pipeline& pipeline, Executor& executor,
    const std::vector<int>& scenes,
    const std::function<void(const MosdSceneResult&, const Cas&)>& inspect) {
  std::vector<MosdSceneResult> results;
  for (int index : scenes) {
    const std::string path = folder + "/learn" + std::to_string(index) + ".pcd";
    SHERLOCK_ASSIGN_OR_RETURN(Frame frame, LoadPcdFrame(path));
    if (frame.ground_truth == nullptr) return DataLoss(path + ": no label field");
    auto shared = std::make_shared<const Frame>(std::move(frame));
    Cas cas(shared);
    const FrameReport report = executor.Run(pipeline, cas);
    if (!report.ok()) return report.FirstError().WithContext(path);
    std::vector<Eigen::Vector3d> truth;
    for (const LabelledObject& o : MosdObjects(*shared)) truth.push_back(o.centroid_C);
    MosdSceneResult r;
    r.index = index;
    r.category = MosdCategory(index);
    r.counts = MatchCentroids(truth, HypothesisCentroids(cas), kMosdMatchDistance_m);
    if (inspect) inspect(r, cas);
    results.push_back(r);
  }
  return results;
}

std::vector<std::pair<std::string, MosdSummary>> SummarizeMosd(
    const std::vector<MosdSceneResult>& results, const std::function<bool(int)>& keep) {
  std::vector<std::pair<std::string, MosdSummary>> out;
  for (const char* category : {"boxes", "stacked", "occluded", "cylindric", "all"}) {
    MosdSummary s;
    for (const auto& r : results) {
      if (!keep(r.index) || (std::string(category) != "all" && r.category != category)) continue;
      s.counts += r.counts;
      ++s.scenes;
      s.exact += r.exact_count() ? 1 : 0;
    }
    out.emplace_back(category, s);
  }
  return out;
}

std::string FormatMosdReport(const std::vector<MosdSceneResult>& results) {
  std::string out;
  char line[200];
  const std::pair<const char*, std::function<bool(int)>> sets[] = {
      {"even (tuning)", [](int i) { return i % 2 == 0; }},
      {"odd (held out)", [](int i) { return i % 2 == 1; }},
      {"all", [](int) { return true; }}};
  for (const auto& [title, keep] : sets) {
    std::snprintf(line, sizeof(line), "%s\n%-10s %6s %7s %7s %7s %9s %7s\n", title, "category",
                  "scenes", "objects", "hyps", "recall", "precision", "exact");
    out += line;
    for (const auto& [category, s] : SummarizeMosd(results, keep)) {
      if (s.scenes == 0) continue;
      std::snprintf(line, sizeof(line), "%-10s %6d %7d %7d %7.3f %9.3f %7.3f\n", category.c_str(),
                    s.scenes, s.counts.truth, s.counts.hypotheses, s.counts.recall(),
                    s.counts.precision(), s.exact_share());
      out += line;
    }
  }
  return out;
}

}  // namespace sherlock
