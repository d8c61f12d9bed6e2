#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "engine/belief/belief_object.h"
#include "engine/belief/observation.h"

namespace sherlock {

/// How far each expert can be trusted, learned from labelled data: for every annotation type and
/// source, a confusion table of the word it said against the true word. Fusion treats the experts
/// as independent given the true value (the paper's probabilistic ensemble, naive-Bayes form):
/// it sums their log-likelihoods over experts and frames and adds the log prior of the true word
/// once. The prior matters where two experts err in opposite directions: Shape calls some round
/// objects "box" and FootprintShape some boxes "round", and when they disagree the likelihoods
/// are nearly even, so how often each true word occurs decides (without it fusion took the
/// rarer word and was worse per observation than Shape alone).
/// Thread-safety: const methods may run concurrently; Learn() and Load() need exclusive access.
class ExpertReliabilities {
 public:
  /// Accuracy assumed for an expert without a learned table. Default: 0.7.
  explicit ExpertReliabilities(double default_accuracy = 0.7)
      : default_accuracy_(default_accuracy) {}

  /// Counts one labelled example: `source` said `said` for `type` where the truth is `truth`.
  void Learn(const std::string& type, const std::string& source, const std::string& said,
             const std::string& truth);

  /// log P(expert says `said` | truth is `truth`), Laplace-smoothed over the type's words.
  double LogLikelihood(const std::string& type, const std::string& source, const std::string& said,
                       const std::string& truth) const;
  /// The share of learned examples the expert got right; default_accuracy when it has none.
  double Accuracy(const std::string& type, const std::string& source) const;
  /// Every word seen for `type` (said or true), sorted.
  std::vector<std::string> Domain(const std::string& type) const;
  /// Sources with a learned table for `type`.
  std::vector<std::string> Sources(const std::string& type) const;

  /// log P(truth) relative to a true word of average frequency: log(share of the learned
  /// examples whose truth is `truth` x number of learned true words). 0 for a word never learned
  /// as a truth (nothing known: it is neither favoured nor ruled out, so an expert's word the
  /// learning data never had, like "white", can still win).
  double LogPrior(const std::string& type, const std::string& truth) const;

  /// log P(`vote` | truth is `truth`): the learned table's likelihood when the vote's source has
  /// one; otherwise the default accuracy, weighted by the vote's own confidence (a classifier's
  /// probability): confidence c mixes it with an uninformative vote, c * P + (1 - c) / words.
  double VoteLogLikelihood(const ExpertVote& vote, const std::string& truth) const;
  /// True when `source` has a learned table for `type`.
  bool Learned(const std::string& type, const std::string& source) const;

  /// Adds the evidence of `vote` to `attribute` and recomputes its value and confidence.
  void Accumulate(const ExpertVote& vote, FusedAttribute* attribute) const;
  /// The value and confidence of `attribute` (of annotation type `type`) from its accumulated
  /// log-likelihoods plus the log prior of each word: the posterior's most probable word.
  void Decide(const std::string& type, FusedAttribute* attribute) const;

  /// YAML: {<type>: {<source>: {<truth>: {<said>: count}}}}. Save writes atomically.
  Status Save(const std::string& path) const;
  static Result<ExpertReliabilities> Load(const std::string& path);

 private:
  // counts_[type][source][truth][said]
  using Table = std::map<std::string, std::map<std::string, double>>;
  std::map<std::string, std::map<std::string, Table>> counts_;
  std::map<std::string, std::map<std::string, int>> domain_;  // type -> word -> 1
  // truth_counts_[type][truth]: learned examples of every source with that true word.
  std::map<std::string, std::map<std::string, double>> truth_counts_;
  double default_accuracy_;
};

/// The reliabilities of the belief config's `reliabilities_file` (BeliefStateOptions): a relative
/// path resolves against `config_dir`; an empty one gives every expert the default accuracy.
/// A missing or bad file is an error naming the file and the key.
Result<ExpertReliabilities> LoadConfiguredReliabilities(const std::string& file,
                                                        const std::string& config_dir);

}  // namespace sherlock
