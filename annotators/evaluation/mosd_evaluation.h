#pragma once

#include <functional>
#include <string>
#include <vector>

#include "annotators/evaluation/object_matching.h"
#include "engine/base/result.h"
#include "engine/pipeline/executor.h"

namespace sherlock {

/// The mOSD learn category of scene `index`: boxes (0-16), stacked (17-24), occluded (25-32),
/// cylindric (33-44); empty outside 0..44.
std::string MosdCategory(int index);

/// The outcome on one scene: labelled objects matched to hypotheses by centroid (5 cm).
struct MosdSceneResult {
  int index = 0;
  std::string category;
  MatchCounts counts;
  bool exact_count() const { return counts.truth == counts.hypotheses; }
};

/// Totals over a set of scenes.
struct MosdSummary {
  MatchCounts counts;
  int scenes = 0;
  int exact = 0;  // scenes whose hypothesis count equals the labelled object count
  double exact_share() const { return scenes == 0 ? 0.0 : static_cast<double>(exact) / scenes; }
};

/// The centroid distance below which a hypothesis matches a labelled object.
inline constexpr double kMosdMatchDistance_m = 0.05;

/// Runs `pipeline` on folder/learn<i>.pcd for every i in `scenes` and matches the hypotheses to
/// the human labels. A missing or unreadable scene is an error naming the file.
/// `inspect`, when given, sees each scene's Cas after the pipeline ran (for diagnostics).
/// Thread-safety: uses `executor` from this thread only.
Result<std::vector<MosdSceneResult>> EvaluateMosd(
    const std::string& folder, const Pipeline& pipeline, Executor& executor,
    const std::vector<int>& scenes,
    const std::function<void(const MosdSceneResult&, const Cas&)>& inspect = nullptr);

/// Totals of the results accepted by `keep`, by category ("all" for every one of them).
std::vector<std::pair<std::string, MosdSummary>> SummarizeMosd(
    const std::vector<MosdSceneResult>& results, const std::function<bool(int)>& keep);

/// A table: per category (and all), recall, precision and exact-count share, for even scenes,
/// odd scenes and all of them.
std::string FormatMosdReport(const std::vector<MosdSceneResult>& results);

}  // namespace sherlock
