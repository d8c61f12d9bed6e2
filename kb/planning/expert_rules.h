#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/annotator/registry.h"
#include "kb/knowledge_base.h"

namespace sherlock::kb {

/// What an expert answers, for which objects (kb/ontologies/expert_knowledge.ttl):
/// cap:SacModelFitter serves volume and capacity of Containers with CylinderShape.
struct ExpertRule {
  std::string annotator;
  std::vector<std::string> serves;  // attributes and inspect keywords
  std::vector<ClassId> applies_to;  // empty: any object
  std::vector<ClassId> shapes;      // appearance classes; empty: any shape
};

/// An expert of the paper that Sherlock refuses by name (SimTrack, Goggles, deep features).
struct OutOfScopeExpert {
  std::string name;                 // the class's local name
  std::vector<std::string> labels;  // the names a query may use
  std::vector<std::string> serves;
  std::string refusal;  // why, from rdfs:comment
};

/// The rules of the registered annotators, in registry order (so planning stays deterministic).
std::vector<ExpertRule> ExpertRules(const KnowledgeBase& kb, const Registry& registry);

/// Every sk:OutOfScopeExpert subclass, by class id.
std::vector<OutOfScopeExpert> OutOfScopeExperts(const KnowledgeBase& kb);

/// The out-of-scope expert a word names (case-insensitive, by label or local name), or that alone
/// would serve `attribute`; nullopt if none.
std::optional<OutOfScopeExpert> OutOfScopeFor(const KnowledgeBase& kb, const std::string& word,
                                              const std::string& attribute);

/// What the planner knows of an inspected object: its class (if recognised) and shape words.
struct InspectedObject {
  std::optional<ClassId> cls;
  std::vector<std::string> shapes;  // perceived shape words, best first
};

/// True when `rule` applies to `object`: its class is below one of the rule's classes, and its
/// class's shape or a perceived shape is below one of the rule's shapes. `why` says how.
bool RuleApplies(const KnowledgeBase& kb, const ExpertRule& rule, const InspectedObject& object,
                 std::string* why);

/// The size of one product of `cls` in metres (width across a shelf front, depth into the shelf,
/// height): sk:productWidth, sk:productDepth and sk:productHeight of expert_knowledge.ttl, own or
/// inherited. Nullopt unless all three are given as positive numbers.
std::optional<std::array<double, 3>> ProductSize(const KnowledgeBase& kb, ClassId cls);

}  // namespace sherlock::kb
