#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/belief/expert_reliability.h"
#include "engine/belief/observation.h"
#include "engine/frame/frame.h"

namespace sherlock {

class Cas;
class Pipeline;
struct Scene;

/// The true word of a ground-truth object for an annotation type: SemanticColor -> color,
/// Shape -> shape, SemanticSize -> size, Classification -> class_name; "" for any other type or
/// when the ground truth does not say. The only place that maps annotation types to labels, so
/// a new expert of one of these types is learned and scored without changes.
std::string TrueWordOf(const GroundTruthObject& object, const std::string& type);

/// The votes of one hypothesis and the ground-truth object most of its pixels show.
struct LabelledVotes {
  int truth_label = 0;                       // GroundTruthObject::label
  const GroundTruthObject* truth = nullptr;  // valid while the frame's ground truth lives
  std::vector<ExpertVote> votes;
};

/// Pairs each hypothesis of `cas` with the ground-truth object that covers more than half of its
/// pixels (hypotheses without one are left out). REQUIRES: truth.labels has the frame's size.
std::vector<LabelledVotes> LabelVotes(const Cas& cas, const GroundTruth& truth);

/// Correct answers out of all answers.
struct Tally {
  int correct = 0;
  int total = 0;
  double accuracy() const { return total > 0 ? static_cast<double>(correct) / total : 0.0; }
};

/// Accuracy of every single expert and of the fused value for one annotation type, at two levels:
/// per observation (one object in one frame: the experts of that frame) and per object (every
/// frame of a scene fused, the belief state's view). A single expert's per-object value is its
/// own votes fused over the frames.
struct TypeScore {
  std::map<std::string, Tally> single_per_observation;  // by source
  Tally fused_per_observation;
  std::map<std::string, Tally> single_per_object;  // by source
  Tally fused_per_object;
};

/// Scores fusion with `reliabilities` over labelled scenes. Feed the frames of one scene with
/// Add(), then EndScene() before the next scene.
class FusionScorer {
 public:
  explicit FusionScorer(const ExpertReliabilities& reliabilities) : reliabilities_(reliabilities) {}
  void Add(const std::vector<LabelledVotes>& frame_votes);
  void EndScene();
  /// By annotation type; only types whose ground truth has words.
  const std::map<std::string, TypeScore>& scores() const { return scores_; }

 private:
  struct ObjectEvidence {
    GroundTruthObject truth;  // a copy: the frame it came from is gone by EndScene()
    std::map<std::string, FusedAttribute> fused;                         // type -> all experts
    std::map<std::string, std::map<std::string, FusedAttribute>> alone;  // type -> source
  };
  const ExpertReliabilities& reliabilities_;
  std::map<int, ObjectEvidence> scene_;  // ground-truth label -> evidence so far
  std::map<std::string, TypeScore> scores_;
};

/// Counts every vote of `frame_votes` whose type has a true word into `reliabilities`.
void LearnFrom(const std::vector<LabelledVotes>& frame_votes, ExpertReliabilities* reliabilities);

/// Plays `scene` through `pipeline` (frames without their ground truth) and calls `each` with the
/// labelled votes of every frame the default frame filters keep (the frames the belief state
/// fuses). Returns the number of frames used.
Result<int> ForEachLabelledFrame(
    const Scene& scene, const Pipeline& pipeline,
    const std::function<void(const std::vector<LabelledVotes>&)>& each);

/// A table of `scores`: per type, each expert and the fused value, per observation and per object.
std::string FormatFusionScores(const std::map<std::string, TypeScore>& scores);

}  // namespace sherlock
