#include "kb/matching/matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/query/keywords.h"
#include "engine/query/printer.h"
#include "engine/query/units.h"
#include "kb/matching/spatial_relations.h"

namespace sherlock::kb {
namespace {

bool IsQuantity(const std::string& attribute) {
  return attribute == "width" || attribute == "height" || attribute == "depth" ||
         attribute == "volume" || attribute == "capacity";
}

query::Dimension DimensionOfQuantity(const std::string& attribute) {
  return attribute == "volume" || attribute == "capacity" ? query::Dimension::kVolume
                                                          : query::Dimension::kLength;
}

std::string FormatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

}  // namespace

size_t ObjectMatch::failures() const {
  return static_cast<size_t>(std::count_if(checks.begin(), checks.end(),
                                           [](const AttributeCheck& c) { return !c.passed; }));
}

std::string MatchResult::Explain() const {
  if (!matches.empty()) {
    std::string out = std::to_string(matches.size()) + " match:";
    for (const ObjectMatch& m : matches) out += " #" + m.id;
    return out;
  }
  std::string out = "no object matches";
  if (nearest.empty()) return out + ": there are no candidate objects";
  out += "; nearest:";
  for (const ObjectMatch& m : nearest) {
    out += " #" + m.id + ":";
    bool first = true;
    for (const AttributeCheck& c : m.checks) {
      if (c.passed) continue;
      out +=
          std::string(first ? " " : ", ") + c.attribute + " wanted " + c.wanted + ", had " + c.had;
      first = false;
    }
    out += ";";
  }
  out.pop_back();
  return out;
}

// What kind of check an attribute needs, decided once per attribute rather than per object.
enum class CheckKind { kClass, kQuantity, kLocation, kContains, kPartOf, kObjPart, kPose, kSymbol };

CheckKind KindOf(const std::string& name) {
  if (name == "type" || name == "class") return CheckKind::kClass;
  if (IsQuantity(name)) return CheckKind::kQuantity;
  if (name == "location" || name == "category") return CheckKind::kLocation;
  if (name == "contains") return CheckKind::kContains;
  if (name == "part-of") return CheckKind::kPartOf;
  if (name == "obj-part") return CheckKind::kObjPart;
  if (name == "pose") return CheckKind::kPose;
  return CheckKind::kSymbol;
}

// The interval a quantity attribute asks for, in base units.
struct Bounds {
  double low = -INFINITY, high = INFINITY;
  bool low_open = false, high_open = false;
};

// What one attribute of a description needs for its check, worked out once per Match() so that
// the per-object loop does no parsing, hashing or copying of the query's values.
struct PreparedAttribute {
  CheckKind kind = CheckKind::kSymbol;
  std::string word;              // the asked word of a symbol or class attribute
  std::optional<ClassId> asked;  // the asked class of type / class attributes
  Bounds bounds;                 // quantities
  // KnowledgeBase::ValueSatisfies for the few distinct values objects are annotated with.
  std::vector<std::pair<std::string, bool>> satisfies;
};

// One Match() call: caches class lookups and the objects nested descriptions stand for.
class MatchRun {
 public:
  MatchRun(const Matcher& m, const std::vector<CandidateObject>& candidates)
      : m_(m), kb_(m.kb_), o_(m.options_), candidates_(candidates) {}

  struct Outcome {
    size_t index = 0;
    size_t failed = 0;
    double confidence = 1.0;
  };

  // Every candidate held against `d`, counting failures only (no texts: the hot path). With
  // `stop_at_failure` an object's checks end at its first failure (failed is then 0 or 1).
  Result<std::vector<Outcome>> EvaluateAll(const query::Description& d, bool stop_at_failure) {
    SHERLOCK_ASSIGN_OR_RETURN(std::optional<ClassId> type, TypeOf(d));
    SHERLOCK_ASSIGN_OR_RETURN(std::vector<PreparedAttribute> * prepared, Prepare(d));
    const bool saved = detail_;
    detail_ = false;
    std::vector<Outcome> out(candidates_.size());
    for (size_t i = 0; i < candidates_.size(); ++i) {
      auto outcome = EvaluateOne(d, *prepared, type, i, nullptr, stop_at_failure);
      if (!outcome.ok()) {
        detail_ = saved;
        return outcome.status();
      }
      out[i] = *outcome;
    }
    detail_ = saved;
    return out;
  }

  // One candidate against `d`, with every check and its texts.
  Result<ObjectMatch> Detailed(const query::Description& d, size_t i) {
    SHERLOCK_ASSIGN_OR_RETURN(std::optional<ClassId> type, TypeOf(d));
    SHERLOCK_ASSIGN_OR_RETURN(std::vector<PreparedAttribute> * prepared, Prepare(d));
    const bool saved = detail_;
    detail_ = true;
    ObjectMatch match;
    match.id = candidates_[i].id;
    match.index = i;
    auto outcome = EvaluateOne(d, *prepared, type, i, &match.checks, false);
    detail_ = saved;
    if (!outcome.ok()) return outcome.status();
    match.confidence = outcome->confidence;
    return match;
  }

  // The indices of the candidates matching nested `d`; `the` requires exactly one.
  Result<std::vector<size_t>> Set(const query::Description& d) {
    if (auto it = sets_.find(&d); it != sets_.end()) return it->second;
    SHERLOCK_ASSIGN_OR_RETURN(std::vector<Outcome> all, EvaluateAll(d, true));
    std::vector<size_t> set;
    for (const Outcome& m : all) {
      if (m.failed == 0) set.push_back(m.index);
    }
    if (d.determiner == query::Determiner::kDefinite && set.size() != 1) {
      return Ambiguity(d, set);
    }
    sets_.emplace(&d, set);
    return set;
  }

  Status Ambiguity(const query::Description& d, const std::vector<size_t>& set) const {
    std::string ids;
    for (size_t i : set) ids += " #" + candidates_[i].id;
    return FailedPrecondition("'the' in " + query::Print(d) + " expects exactly one object, " +
                              (set.empty() ? std::string("found none")
                                           : "found " + std::to_string(set.size()) + ":" + ids));
  }

 private:
  Result<std::optional<ClassId>> TypeOf(const query::Description& d) {
    if (query::IsGenericType(d.type)) return std::optional<ClassId>();
    SHERLOCK_ASSIGN_OR_RETURN(ClassId type, AskedClass(d.type));
    return std::optional<ClassId>(type);
  }

  // The attributes of `d` prepared for checking, once per run.
  Result<std::vector<PreparedAttribute>*> Prepare(const query::Description& d) {
    if (auto it = prepared_.find(&d); it != prepared_.end()) return &it->second;
    std::vector<PreparedAttribute> prepared(d.attributes.size());
    for (size_t k = 0; k < d.attributes.size(); ++k) {
      const query::Attribute& a = d.attributes[k];
      PreparedAttribute& p = prepared[k];
      p.kind = KindOf(a.name);
      if (p.kind == CheckKind::kClass || p.kind == CheckKind::kSymbol) {
        p.word = query::WordOf(a.value);
        if (p.word.empty()) {
          return InvalidArgument(query::Print(a) + (p.kind == CheckKind::kClass
                                                        ? ": expected a class name"
                                                        : ": expected a word"));
        }
      }
      if (p.kind == CheckKind::kClass) {
        SHERLOCK_ASSIGN_OR_RETURN(ClassId asked, AskedClass(p.word));
        p.asked = asked;
      }
      if (p.kind == CheckKind::kQuantity) {
        SHERLOCK_ASSIGN_OR_RETURN(p.bounds, BoundsOf(a));
      }
    }
    return &prepared_.emplace(&d, std::move(prepared)).first->second;
  }

  Result<Outcome> EvaluateOne(const query::Description& d, std::vector<PreparedAttribute>& prepared,
                              const std::optional<ClassId>& type, size_t i,
                              std::vector<AttributeCheck>* checks, bool stop_at_failure) {
    Outcome outcome;
    outcome.index = i;
    const auto add = [&](const AttributeCheck& check) {
      outcome.failed += check.passed ? 0 : 1;
      outcome.confidence *= check.confidence;
      if (checks != nullptr) checks->push_back(check);
    };
    // One check filled by every attribute in turn: the hot path moves no strings.
    AttributeCheck check;
    if (type) {
      SHERLOCK_RETURN_IF_ERROR(CheckClass(check, "type", d.type, *type, candidates_[i]));
      add(check);
    }
    for (size_t k = 0; k < d.attributes.size() && !(stop_at_failure && outcome.failed); ++k) {
      const query::Attribute& a = d.attributes[k];
      SHERLOCK_RETURN_IF_ERROR(Check(check, a, prepared[k], candidates_[i], i));
      if (a.negated) {
        check.passed = !check.passed;
        if (detail_) check.attribute = "not " + check.attribute;
        check.confidence = 1.0;
      }
      add(check);
    }
    return outcome;
  }

  // A class named in the query, looked up once per run.
  Result<ClassId> AskedClass(const std::string& name) {
    auto it = asked_.find(name);
    if (it == asked_.end()) {
      auto cls = kb_.FindClass(name);
      Result<ClassId> r = cls.ok() ? Result<ClassId>(*cls)
                                   : Result<ClassId>(FailedPrecondition(cls.status().message() +
                                                                        " in the knowledge base"));
      it = asked_.emplace(name, std::move(r)).first;
    }
    return it->second;
  }

  // Fills a check; its texts are kept only when details are asked for (the hot path only
  // counts).
  Status Make(AttributeCheck& out, std::string_view attribute, bool passed, std::string_view wanted,
              std::string_view had, double confidence = 1.0) const {
    out.passed = passed;
    out.confidence = confidence;
    if (detail_) {
      out.attribute = attribute;
      out.wanted = wanted;
      out.had = had;
    }
    return {};
  }

  // KnowledgeBase::ValueSatisfies, remembered per attribute for the few distinct values objects
  // are annotated with.
  bool Satisfies(const query::Attribute& a, PreparedAttribute& p, const std::string& annotated) {
    if (p.word == annotated) return true;
    for (const auto& [value, result] : p.satisfies) {
      if (value == annotated) return result;
    }
    const bool result = kb_.ValueSatisfies(a.name, p.word, annotated);
    p.satisfies.emplace_back(annotated, result);
    return result;
  }

  // The printed form of a query node, made once per run.
  template <typename Node>
  const std::string& Printed(const Node& node) {
    auto it = printed_.find(&node);
    if (it == printed_.end()) it = printed_.emplace(&node, query::Print(node)).first;
    return it->second;
  }

  // The class of an object by its class name, cached. A belief state holds few distinct class
  // names: a short list compared by content beats hashing every object's name.
  std::optional<ClassId> ObjectClass(const std::string& name) {
    if (name.empty()) return std::nullopt;
    for (const auto& [known, cls] : classes_) {
      if (known == name) return cls;
    }
    auto cls = kb_.FindClass(name);
    classes_.emplace_back(name, cls.ok() ? std::optional<ClassId>(*cls) : std::nullopt);
    return classes_.back().second;
  }

  // The object's class is the asked one or below it; or the object, recognised as a class above
  // the asked one, shows every visual property of a class below both (recognised CerealBox, green
  // and of medium size: a KnusperHonig, so Food): the paper's expansion of a class to the visual
  // properties of its subclasses, for what no recogniser names.
  Status CheckClass(AttributeCheck& out, const std::string& attribute, const std::string& wanted,
                    ClassId asked, const CandidateObject& c) {
    const auto cls = ObjectClass(c.class_name);
    if (!cls) return Make(out, attribute, false, wanted, "no class", c.class_confidence);
    if (kb_.IsSubClassOf(*cls, asked)) {
      return Make(out, attribute, true, wanted, c.class_name, c.class_confidence);
    }
    for (const Refinement& r : Refinements(*cls, asked)) {
      if (!std::all_of(r.facts.begin(), r.facts.end(),
                       [&](const VisualFact& f) { return Shows(c, f); })) {
        continue;
      }
      return Make(out, attribute, true, wanted,
                  detail_ ? c.class_name + ", a " + r.name + " by its looks" : std::string(),
                  c.class_confidence);
    }
    return Make(out, attribute, false, wanted, c.class_name, c.class_confidence);
  }

  // A class below both an object's recognised class and an asked class, and the visual
  // properties an object of the recognised class must show to be one.
  struct Refinement {
    std::string name;
    std::vector<VisualFact> facts;
  };

  // The classes below `asked` and strictly below `recognised` with a visual property of their own
  // (declared below `recognised`), cached per pair.
  const std::vector<Refinement>& Refinements(ClassId recognised, ClassId asked) {
    for (const auto& [key, list] : refinements_) {
      if (key == std::pair{recognised, asked}) return list;
    }
    std::vector<Refinement> list;
    for (ClassId sub : kb_.SelfAndSubClasses(asked)) {
      if (sub == recognised || !kb_.IsSubClassOf(sub, recognised)) continue;
      std::vector<VisualFact> facts = kb_.VisualProperties(sub);
      const bool own = std::any_of(facts.begin(), facts.end(), [&](const VisualFact& f) {
        return !kb_.IsSubClassOf(recognised, f.declared_on);
      });
      if (own) list.push_back({kb_.ontology().Class(sub).local_name, std::move(facts)});
    }
    refinements_.emplace_back(std::pair{recognised, asked}, std::move(list));
    return refinements_.back().second;
  }

  // Whether the object's best value for the fact's attribute satisfies it.
  bool Shows(const CandidateObject& c, const VisualFact& f) const {
    const ScoredValue* best = c.Best(f.attribute);
    return best != nullptr && kb_.ValueSatisfies(f.attribute, f.value, best->value);
  }

  Status Check(AttributeCheck& out, const query::Attribute& a, PreparedAttribute& p,
               const CandidateObject& c, size_t self) {
    switch (p.kind) {
      case CheckKind::kClass:
        return CheckClass(out, a.name, p.word, *p.asked, c);
      case CheckKind::kQuantity:
        return CheckQuantity(out, a, p.bounds, c);
      case CheckKind::kLocation:
        return CheckLocation(out, a, c, self);
      case CheckKind::kContains:
        return CheckContains(out, a, c);
      case CheckKind::kPartOf:
        return CheckPartOf(out, a, c, self);
      case CheckKind::kObjPart:
        return CheckObjPart(out, a, c);
      case CheckKind::kPose:
        return Make(out, a.name, c.X_WO.has_value(), "a pose", c.X_WO ? "a pose" : "no pose");
      case CheckKind::kSymbol:
        break;
    }
    return CheckSymbol(out, a, p, c);
  }

  // color, shape, size, logo, ...: the best annotated value, or any with at least min_share.
  Status CheckSymbol(AttributeCheck& out, const query::Attribute& a, PreparedAttribute& p,
                     const CandidateObject& c) {
    const std::string& asked = p.word;
    const auto it = c.symbols.find(a.name);
    if (it == c.symbols.end() || it->second.empty()) {
      return Make(out, a.name, false, asked, "nothing annotated");
    }
    for (size_t k = 0; k < it->second.size(); ++k) {
      const ScoredValue& v = it->second[k];
      if ((k == 0 || v.confidence >= o_.min_share) && Satisfies(a, p, v.value)) {
        return Make(out, a.name, true, asked, v.value, v.confidence);
      }
    }
    return Make(out, a.name, false, asked, it->second.front().value, it->second.front().confidence);
  }

  // The interval a quantity attribute asks for, in base units.
  Result<Bounds> BoundsOf(const query::Attribute& a) {
    const query::Dimension dimension = DimensionOfQuantity(a.name);
    const auto in_base = [&](const query::Number& n) -> Result<double> {
      if (query::DimensionOf(n) != dimension && !n.unit.empty()) {
        return InvalidArgument(query::Print(a) + ": " + n.unit + " is not a unit of " + a.name);
      }
      return query::InBaseUnit(n);
    };
    Bounds b;
    if (a.value.Is<query::Number>()) {
      SHERLOCK_ASSIGN_OR_RETURN(double v, in_base(a.value.As<query::Number>()));
      b.low = v * (1 - o_.tolerance);
      b.high = v * (1 + o_.tolerance);
    } else if (a.value.Is<query::Comparison>()) {
      const auto& cmp = a.value.As<query::Comparison>();
      SHERLOCK_ASSIGN_OR_RETURN(double v, in_base(cmp.bound));
      using Op = query::ComparisonOp;
      if (cmp.op == Op::kGreater || cmp.op == Op::kGreaterEqual) b.low = v;
      if (cmp.op == Op::kLess || cmp.op == Op::kLessEqual) b.high = v;
      b.low_open = cmp.op == Op::kGreater;
      b.high_open = cmp.op == Op::kLess;
    } else if (a.value.Is<query::Range>()) {
      SHERLOCK_ASSIGN_OR_RETURN(b.low, in_base(a.value.As<query::Range>().low));
      SHERLOCK_ASSIGN_OR_RETURN(b.high, in_base(a.value.As<query::Range>().high));
    } else {
      return InvalidArgument(query::Print(a) + ": expected a number, a comparison or a range");
    }
    return b;
  }

  Status CheckQuantity(AttributeCheck& out, const query::Attribute& a, const Bounds& b,
                       const CandidateObject& c) {
    const double low = b.low, high = b.high;
    const bool low_open = b.low_open, high_open = b.high_open;
    const query::Dimension dimension = DimensionOfQuantity(a.name);
    const auto it = c.quantities.find(a.name);
    const std::string_view wanted = detail_ ? std::string_view(Printed(a.value)) : "";
    if (it == c.quantities.end()) return Make(out, a.name, false, wanted, "unknown");
    const double v = it->second;
    const bool passed = (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
    return Make(out, a.name, passed, wanted,
                detail_ ? FormatNumber(v) + (dimension == query::Dimension::kVolume ? " m^3" : " m")
                        : std::string());
  }

  Status CheckLocation(AttributeCheck& out, const query::Attribute& a, const CandidateObject& c,
                       size_t self) {
    const query::Value& v = a.value;
    const std::string_view region = c.region.empty() ? std::string_view("no region") : c.region;
    if (v.Is<query::Category>()) {
      const std::string& want = v.As<query::Category>().name;
      return Make(out, a.name, c.region_category == want, want, c.region_category);
    }
    if (!v.Is<query::Relation>()) {
      const std::string want = query::WordOf(v);
      if (want.empty()) return InvalidArgument(query::Print(a) + ": expected a region or relation");
      return Make(out, a.name, c.region == want || c.region_category == want, want, region);
    }
    const auto& relation = v.As<query::Relation>();
    const query::Value& target = *relation.target;
    const std::string& wanted = Printed(v);
    if (target.Is<query::Category>() || !query::WordOf(target).empty()) {
      // A region of the semantic map, by name or category.
      const std::string want =
          target.Is<query::Category>() ? target.As<query::Category>().name : query::WordOf(target);
      return Make(out, a.name, c.region == want || c.region_category == want, wanted, region);
    }
    std::vector<size_t> references;
    if (target.Is<query::ObjectId>()) {
      references = IndicesOfId(target.As<query::ObjectId>().id);
    } else if (const query::Description* d = target.description()) {
      SHERLOCK_ASSIGN_OR_RETURN(references, Set(*d));
    } else {
      return InvalidArgument(query::Print(a) + ": a relation needs an object or a region");
    }
    for (size_t r : references) {
      if (r != self && HoldsSpatially(relation.kind, c, candidates_[r], o_.viewer_W, o_.near_m,
                                      o_.on_tolerance_m)) {
        return Make(out, a.name, true, wanted, "#" + candidates_[r].id);
      }
    }
    return Make(out, a.name, false, wanted,
                references.empty() ? "no such reference object" : "elsewhere");
  }

  Status CheckContains(AttributeCheck& out, const query::Attribute& a, const CandidateObject& c) {
    const std::string had =
        c.contains.empty() ? "nothing" : std::to_string(c.contains.size()) + " objects";
    if (a.value.Is<query::Nothing>()) return Make(out, a.name, c.contains.empty(), "nothing", had);
    std::vector<const query::Description*> wanted;
    if (const query::Description* d = a.value.description()) wanted.push_back(d);
    if (a.value.Is<query::List>()) {
      for (const query::Value& item : a.value.As<query::List>().items) {
        if (item.description() != nullptr) wanted.push_back(item.description());
      }
    }
    if (wanted.empty()) return InvalidArgument(query::Print(a) + ": expected nothing or objects");
    for (const query::Description* d : wanted) {
      SHERLOCK_ASSIGN_OR_RETURN(std::vector<size_t> set, Set(*d));
      const bool inside = std::any_of(set.begin(), set.end(), [&](size_t i) {
        return std::find(c.contains.begin(), c.contains.end(), candidates_[i].id) !=
               c.contains.end();
      });
      if (!inside) return Make(out, a.name, false, Printed(*d), had);
    }
    return Make(out, a.name, true, Printed(a.value), had);
  }

  Status CheckPartOf(AttributeCheck& out, const query::Attribute& a, const CandidateObject& c,
                     size_t self) {
    const std::string had = c.part_of.empty() ? "no whole" : "#" + c.part_of;
    if (a.value.Is<query::ObjectId>()) {
      const std::string& id = a.value.As<query::ObjectId>().id;
      return Make(out, a.name, c.part_of == id, "#" + id, had);
    }
    if (const query::Description* d = a.value.description()) {
      SHERLOCK_ASSIGN_OR_RETURN(std::vector<size_t> set, Set(*d));
      const bool part = std::any_of(set.begin(), set.end(), [&](size_t i) {
        return i != self && candidates_[i].id == c.part_of;
      });
      return Make(out, a.name, part, Printed(*d), had);
    }
    const std::string word = query::WordOf(a.value);
    return Make(out, a.name, !word.empty() && c.part_of == word, word, had);
  }

  // (obj-part handle): some candidate that is part of this one is of the named class.
  Status CheckObjPart(AttributeCheck& out, const query::Attribute& a, const CandidateObject& c) {
    const std::string word = query::WordOf(a.value);
    if (word.empty()) return InvalidArgument(query::Print(a) + ": expected a part's class");
    SHERLOCK_ASSIGN_OR_RETURN(ClassId asked, AskedClass(word));
    for (const CandidateObject& other : candidates_) {
      if (other.part_of != c.id) continue;
      const auto cls = ObjectClass(other.class_name);
      if (cls && kb_.IsSubClassOf(*cls, asked)) {
        return Make(out, a.name, true, word, "#" + other.id);
      }
    }
    return Make(out, a.name, false, word, "no such part");
  }

  std::vector<size_t> IndicesOfId(const std::string& id) const {
    std::vector<size_t> out;
    for (size_t i = 0; i < candidates_.size(); ++i) {
      if (candidates_[i].id == id) out.push_back(i);
    }
    return out;
  }

  const Matcher& m_;
  const KnowledgeBase& kb_;
  const MatchOptions& o_;
  const std::vector<CandidateObject>& candidates_;
  std::vector<std::pair<std::string, std::optional<ClassId>>> classes_;
  std::vector<std::pair<std::pair<ClassId, ClassId>, std::vector<Refinement>>> refinements_;
  std::unordered_map<const query::Description*, std::vector<size_t>> sets_;
  bool detail_ = false;
  std::unordered_map<std::string, Result<ClassId>> asked_;
  std::unordered_map<const void*, std::string> printed_;
  std::unordered_map<const query::Description*, std::vector<PreparedAttribute>> prepared_;
};

Matcher::Matcher(const KnowledgeBase& kb, MatchOptions options)
    : kb_(kb), options_(std::move(options)) {}

Result<MatchResult> Matcher::Match(const query::Description& description,
                                   const std::vector<CandidateObject>& candidates) const {
  MatchRun run(*this, candidates);
  SHERLOCK_ASSIGN_OR_RETURN(auto all, run.EvaluateAll(description, true));
  std::vector<size_t> matched;
  for (const auto& outcome : all) {
    if (outcome.failed == 0) matched.push_back(outcome.index);
  }
  std::sort(matched.begin(), matched.end(), [&](size_t a, size_t b) {
    if (all[a].confidence != all[b].confidence) return all[a].confidence > all[b].confidence;
    return candidates[a].id < candidates[b].id;
  });
  if (description.determiner == query::Determiner::kDefinite && matched.size() > 1) {
    return run.Ambiguity(description, matched);
  }
  MatchResult result;
  for (size_t i : matched) {
    SHERLOCK_ASSIGN_OR_RETURN(ObjectMatch m, run.Detailed(description, i));
    result.matches.push_back(std::move(m));
  }
  if (result.matches.empty()) {
    // The explanation needs every failure of every object: a second, complete pass.
    SHERLOCK_ASSIGN_OR_RETURN(all, run.EvaluateAll(description, false));
    std::vector<size_t> order(all.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return all[a].failed < all[b].failed; });
    order.resize(std::min(order.size(), options_.nearest_count));
    for (size_t i : order) {
      SHERLOCK_ASSIGN_OR_RETURN(ObjectMatch m, run.Detailed(description, i));
      result.nearest.push_back(std::move(m));
    }
  }
  return result;
}

}  // namespace sherlock::kb
