#include "engine/belief/expert_reliability.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace sherlock {
namespace {

// Laplace smoothing of the confusion counts: one pseudo-example per cell.
constexpr double kPseudoCount = 1.0;
// Evidence of one vote is bounded so that one confident wrong expert cannot veto forever.
constexpr double kMinLogLikelihood = -6.0;

}  // namespace

void ExpertReliabilities::Learn(const std::string& type, const std::string& source,
                                const std::string& said, const std::string& truth) {
  counts_[type][source][truth][said] += 1.0;
  truth_counts_[type][truth] += 1.0;
  domain_[type][said] = 1;
  domain_[type][truth] = 1;
}

double ExpertReliabilities::LogLikelihood(const std::string& type, const std::string& source,
                                          const std::string& said, const std::string& truth) const {
  auto domain_it = domain_.find(type);
  const double words = std::max<double>(
      2.0, domain_it == domain_.end() ? 2.0 : static_cast<double>(domain_it->second.size()));
  auto type_it = counts_.find(type);
  if (type_it != counts_.end()) {
    auto source_it = type_it->second.find(source);
    if (source_it != type_it->second.end()) {
      auto truth_it = source_it->second.find(truth);
      double row_total = 0.0, cell = 0.0;
      if (truth_it != source_it->second.end()) {
        for (const auto& [word, count] : truth_it->second) row_total += count;
        auto cell_it = truth_it->second.find(said);
        if (cell_it != truth_it->second.end()) cell = cell_it->second;
      }
      const double p = (cell + kPseudoCount) / (row_total + kPseudoCount * words);
      return std::max(kMinLogLikelihood, std::log(p));
    }
  }
  const double p = said == truth ? default_accuracy_ : (1.0 - default_accuracy_) / (words - 1.0);
  return std::max(kMinLogLikelihood, std::log(p));
}

double ExpertReliabilities::Accuracy(const std::string& type, const std::string& source) const {
  auto type_it = counts_.find(type);
  if (type_it == counts_.end()) return default_accuracy_;
  auto source_it = type_it->second.find(source);
  if (source_it == type_it->second.end()) return default_accuracy_;
  double right = 0.0, total = 0.0;
  for (const auto& [truth, row] : source_it->second) {
    for (const auto& [said, count] : row) {
      total += count;
      if (said == truth) right += count;
    }
  }
  return total > 0 ? right / total : default_accuracy_;
}

std::vector<std::string> ExpertReliabilities::Domain(const std::string& type) const {
  std::vector<std::string> out;
  auto it = domain_.find(type);
  if (it != domain_.end()) {
    for (const auto& [word, unused] : it->second) out.push_back(word);
  }
  return out;
}

std::vector<std::string> ExpertReliabilities::Sources(const std::string& type) const {
  std::vector<std::string> out;
  auto it = counts_.find(type);
  if (it != counts_.end()) {
    for (const auto& [source, unused] : it->second) out.push_back(source);
  }
  return out;
}

void ExpertReliabilities::Accumulate(const ExpertVote& vote, FusedAttribute* attribute) const {
  // Candidates: the learned words of the type plus every word any expert said for this object.
  std::vector<std::string> candidates = Domain(vote.type);
  for (const auto& [word, unused] : attribute->log_evidence) candidates.push_back(word);
  candidates.push_back(vote.value);
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  // A word new to this object gets the evidence the earlier votes would have given it: as a word
  // none of them said, the smallest of theirs is a fair stand-in.
  double least = 0.0;
  bool any = false;
  for (const auto& [word, evidence] : attribute->log_evidence) {
    least = any ? std::min(least, evidence) : evidence;
    any = true;
  }
  for (const std::string& truth : candidates) attribute->log_evidence.try_emplace(truth, least);
  for (const std::string& truth : candidates) {
    attribute->log_evidence[truth] += VoteLogLikelihood(vote, truth);
  }
  Decide(vote.type, attribute);
}

bool ExpertReliabilities::Learned(const std::string& type, const std::string& source) const {
  auto type_it = counts_.find(type);
  return type_it != counts_.end() && type_it->second.count(source) != 0;
}

double ExpertReliabilities::VoteLogLikelihood(const ExpertVote& vote,
                                              const std::string& truth) const {
  // A learned table was counted from the expert's votes of every confidence: it already says
  // how far its words hold, and weighting by confidence again would count the doubt twice.
  if (Learned(vote.type, vote.source)) {
    return LogLikelihood(vote.type, vote.source, vote.value, truth);
  }
  // Without one (a classifier, an expert added later) the vote's own confidence is all there is:
  // with that probability the expert's word is evidence at the default accuracy, else it says
  // nothing (every word alike). A vote of confidence 1 weighs as before; one of 0 not at all.
  auto domain_it = domain_.find(vote.type);
  const double words = std::max<double>(
      2.0, domain_it == domain_.end() ? 2.0 : static_cast<double>(domain_it->second.size()));
  const double c = std::clamp(vote.confidence, 0.0, 1.0);
  const double informed =
      vote.value == truth ? default_accuracy_ : (1.0 - default_accuracy_) / (words - 1.0);
  return std::max(kMinLogLikelihood, std::log(c * informed + (1.0 - c) / words));
}

double ExpertReliabilities::LogPrior(const std::string& type, const std::string& truth) const {
  // Every source's rows count: the experts of a type saw the same objects, so this is their mean.
  auto type_it = truth_counts_.find(type);
  if (type_it == truth_counts_.end()) return 0.0;
  auto it = type_it->second.find(truth);
  if (it == type_it->second.end() || it->second <= 0.0) return 0.0;
  double total = 0.0;
  for (const auto& [word, count] : type_it->second) total += count;
  return std::log(it->second * static_cast<double>(type_it->second.size()) / total);
}

void ExpertReliabilities::Decide(const std::string& type, FusedAttribute* attribute) const {
  // Posterior (up to a constant) of each word; log_evidence keeps the likelihoods alone, so that
  // evidence summed from two objects (a moved object's merge) still holds the prior once.
  std::map<std::string, double> posterior;
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& [word, evidence] : attribute->log_evidence) {
    const double p = evidence + LogPrior(type, word);
    posterior[word] = p;
    if (p > best) {
      best = p;
      attribute->value = word;
    }
  }
  double total = 0.0;
  for (const auto& [word, p] : posterior) total += std::exp(p - best);
  attribute->confidence = total > 0.0 ? 1.0 / total : 0.0;
}

Status ExpertReliabilities::Save(const std::string& path) const {
  YAML::Emitter out;
  out << YAML::BeginMap;
  for (const auto& [type, sources] : counts_) {
    out << YAML::Key << type << YAML::Value << YAML::BeginMap;
    for (const auto& [source, table] : sources) {
      out << YAML::Key << source << YAML::Value << YAML::BeginMap;
      for (const auto& [truth, row] : table) {
        out << YAML::Key << truth << YAML::Value << YAML::Flow << YAML::BeginMap;
        for (const auto& [said, count] : row) out << YAML::Key << said << YAML::Value << count;
        out << YAML::EndMap;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  const std::string temp = path + ".tmp";
  {
    std::ofstream file(temp);
    if (!file) return Unavailable(temp + ": cannot write");
    file << "# Expert reliabilities: type -> source -> true word -> {said word: count}.\n"
         << out.c_str() << "\n";
    if (!file) return Unavailable(temp + ": write failed");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) return Unavailable(path + ": rename failed");
  return Status::Ok();
}

Result<ExpertReliabilities> ExpertReliabilities::Load(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return NotFound(path + ": cannot read the file");
  } catch (const YAML::Exception& e) {
    return InvalidArgument(path + ": " + e.what());
  }
  ExpertReliabilities out;
  if (!root.IsMap()) return InvalidArgument(path + ": expected a map of annotation types");
  for (const auto& type : root) {
    const std::string type_name = type.first.as<std::string>();
    if (!type.second.IsMap()) return InvalidArgument(path + ": " + type_name + ": expected a map");
    for (const auto& source : type.second) {
      const std::string source_name = source.first.as<std::string>();
      const std::string at = path + ": " + type_name + "." + source_name;
      if (!source.second.IsMap()) return InvalidArgument(at + ": expected a map");
      for (const auto& truth : source.second) {
        if (!truth.second.IsMap()) return InvalidArgument(at + ": expected {said: count} maps");
        for (const auto& said : truth.second) {
          double count = 0;
          try {
            count = said.second.as<double>();
          } catch (const YAML::Exception&) {
            return InvalidArgument(at + "." + truth.first.as<std::string>() + "." +
                                   said.first.as<std::string>() + ": count is not a number");
          }
          const std::string truth_word = truth.first.as<std::string>();
          const std::string said_word = said.first.as<std::string>();
          out.counts_[type_name][source_name][truth_word][said_word] += count;
          out.truth_counts_[type_name][truth_word] += count;
          out.domain_[type_name][said_word] = 1;
          out.domain_[type_name][truth_word] = 1;
        }
      }
    }
  }
  return out;
}

Result<ExpertReliabilities> LoadConfiguredReliabilities(const std::string& file,
                                                        const std::string& config_dir) {
  if (file.empty()) return ExpertReliabilities();
  const std::string path =
      file.front() == '/' || config_dir.empty() ? file : config_dir + "/" + file;
  auto loaded = ExpertReliabilities::Load(path);
  if (!loaded.ok()) return loaded.status().WithContext("belief.reliabilities_file");
  return loaded;
}

}  // namespace sherlock
