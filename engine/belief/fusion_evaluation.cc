#include "engine/belief/fusion_evaluation.h"

#include <cstdio>
#include <unordered_map>

#include "engine/belief/frame_filter.h"
#include "engine/cas/cas.h"
#include "engine/pipeline/executor.h"
#include "engine/scene/scene.h"
#include "engine/sources/episode_source.h"

namespace sherlock {

std::string TrueWordOf(const GroundTruthObject& object, const std::string& type) {
  if (type == "SemanticColor") return object.color;
  if (type == "Shape") return object.shape;
  if (type == "SemanticSize") return object.size;
  if (type == "Classification") return object.class_name == "object" ? "" : object.class_name;
  return "";
}

std::vector<LabelledVotes> LabelVotes(const Cas& cas, const GroundTruth& truth) {
  std::vector<LabelledVotes> out;
  const size_t pixel_count = truth.labels.size();
  for (const Observation& obs : ObservationsOf(cas)) {
    const Hypothesis& hypothesis = cas.hypotheses()[obs.hypothesis_id];
    std::unordered_map<uint16_t, int> counts;
    for (int32_t index : hypothesis.pixels()) {
      if (index >= 0 && static_cast<size_t>(index) < pixel_count) {
        ++counts[truth.labels.data()[index]];
      }
    }
    uint16_t label = 0;
    int best = 0;
    for (const auto& [l, count] : counts) {
      if (count > best) best = count, label = l;
    }
    if (label == 0 || 2 * best <= static_cast<int>(hypothesis.pixels().size())) continue;
    for (const GroundTruthObject& object : truth.objects) {
      if (object.label != label) continue;
      out.push_back({label, &object, obs.votes});
      break;
    }
  }
  return out;
}

void LearnFrom(const std::vector<LabelledVotes>& frame_votes, ExpertReliabilities* reliabilities) {
  for (const LabelledVotes& labelled : frame_votes) {
    for (const ExpertVote& vote : labelled.votes) {
      const std::string truth = TrueWordOf(*labelled.truth, vote.type);
      if (!truth.empty()) reliabilities->Learn(vote.type, vote.source, vote.value, truth);
    }
  }
}

void FusionScorer::Add(const std::vector<LabelledVotes>& frame_votes) {
  for (const LabelledVotes& labelled : frame_votes) {
    ObjectEvidence& evidence = scene_[labelled.truth_label];
    evidence.truth = *labelled.truth;
    std::map<std::string, FusedAttribute> this_frame;
    for (const ExpertVote& vote : labelled.votes) {
      const std::string truth = TrueWordOf(*labelled.truth, vote.type);
      if (truth.empty()) continue;
      Tally& single = scores_[vote.type].single_per_observation[vote.source];
      ++single.total;
      single.correct += vote.value == truth;
      reliabilities_.Accumulate(vote, &this_frame[vote.type]);
      reliabilities_.Accumulate(vote, &evidence.fused[vote.type]);
      reliabilities_.Accumulate(vote, &evidence.alone[vote.type][vote.source]);
    }
    for (const auto& [type, fused] : this_frame) {
      Tally& tally = scores_[type].fused_per_observation;
      ++tally.total;
      tally.correct += fused.value == TrueWordOf(*labelled.truth, type);
    }
  }
}

void FusionScorer::EndScene() {
  for (const auto& [label, evidence] : scene_) {
    for (const auto& [type, fused] : evidence.fused) {
      const std::string truth = TrueWordOf(evidence.truth, type);
      TypeScore& score = scores_[type];
      ++score.fused_per_object.total;
      score.fused_per_object.correct += fused.value == truth;
      // An expert that never spoke about this object counts as wrong for it: the fused value
      // answers for every object, so each single expert is held to every object too.
      for (auto& [source, unused] : score.single_per_observation) {
        Tally& single = score.single_per_object[source];
        ++single.total;
        auto alone = evidence.alone.find(type);
        if (alone == evidence.alone.end()) continue;
        auto it = alone->second.find(source);
        single.correct += it != alone->second.end() && it->second.value == truth;
      }
    }
  }
  scene_.clear();
}

Result<int> ForEachLabelledFrame(
    const Scene& scene, const Pipeline& pipeline,
    const std::function<void(const std::vector<LabelledVotes>&)>& each) {
  EpisodeSource source(scene);
  Executor executor;
  FrameFilter filter{FilterOptions()};
  int used = 0;
  for (;;) {
    auto frame = source.Next();
    if (!frame.ok()) {
      if (frame.status().code() == StatusCode::kOutOfRange) break;
      return frame.status();
    }
    const std::shared_ptr<const GroundTruth> truth = (*frame)->ground_truth;
    if (truth == nullptr) return FailedPrecondition(scene.name + ": frames without ground truth");
    auto blind = std::make_shared<Frame>(**frame);
    blind->ground_truth = nullptr;
    Cas cas(std::move(blind));
    FrameReport report = executor.Run(pipeline, cas);
    if (!report.ok()) return report.FirstError().WithContext(scene.name);
    if (filter.Judge(cas) != FrameVerdict::kUse) continue;
    ++used;
    each(LabelVotes(cas, *truth));
  }
  return used;
}

std::string FormatFusionScores(const std::map<std::string, TypeScore>& scores) {
  std::string out;
  char line[160];
  std::snprintf(line, sizeof(line), "%-16s %-18s %22s %22s\n", "attribute", "expert",
                "per observation", "per object (frames)");
  out += line;
  auto row = [&](const std::string& type, const std::string& who, const Tally& a, const Tally& b) {
    std::snprintf(line, sizeof(line), "%-16s %-18s %6.1f%% (%5d/%5d)  %6.1f%% (%4d/%4d)\n",
                  type.c_str(), who.c_str(), 100 * a.accuracy(), a.correct, a.total,
                  100 * b.accuracy(), b.correct, b.total);
    out += line;
  };
  for (const auto& [type, score] : scores) {
    for (const auto& [source, tally] : score.single_per_observation) {
      auto it = score.single_per_object.find(source);
      row(type, source, tally, it == score.single_per_object.end() ? Tally{} : it->second);
    }
    row(type, "fused", score.fused_per_observation, score.fused_per_object);
  }
  return out;
}

}  // namespace sherlock
