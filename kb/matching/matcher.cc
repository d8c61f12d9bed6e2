#include "kb/matching/matcher.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/query/printer.h"
#include "engine/query/units.h"
#include "kb/matching/spatial_relations.h"

namespace sherlock::kb {
namespace {

std::string Word(const query::Value& value) {
  if (value.Is<query::Symbol>()) return value.As<query::Symbol>().name;
  if (value.Is<query::String>()) return value.As<query::String>().text;
  return {};
}

bool IsGenericType(const std::string& type) {
  return type.empty() || type == "object" || type == "object-part" || type == "scene" ||
         type == "location";
}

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

// One Match() call: caches class lookups and the objects nested descriptions stand for.
class MatchRun {
 public:
  MatchRun(const Matcher& m, const std::vector<CandidateObject>& candidates)
      : m_(m), kb_(m.kb_), o_(m.options_), candidates_(candidates) {}

  // Every candidate held against `d`.
  Result<std::vector<ObjectMatch>> Evaluate(const query::Description& d) {
    std::optional<ClassId> type;
    if (!IsGenericType(d.type)) {
      SHERLOCK_ASSIGN_OR_RETURN(type, AskedClass(d.type));
    }
    std::vector<ObjectMatch> out(candidates_.size());
    for (size_t i = 0; i < candidates_.size(); ++i) {
      ObjectMatch& match = out[i];
      match.id = candidates_[i].id;
      match.index = i;
      match.checks.reserve(d.attributes.size() + 1);
      if (type) match.checks.push_back(CheckClass("type", d.type, *type, candidates_[i]));
      for (const query::Attribute& a : d.attributes) {
        SHERLOCK_ASSIGN_OR_RETURN(AttributeCheck check, Check(a, candidates_[i], i));
        if (a.negated) {
          check.passed = !check.passed;
          check.attribute = "not " + check.attribute;
          check.confidence = 1.0;
        }
        match.checks.push_back(std::move(check));
      }
      for (const AttributeCheck& c : match.checks) match.confidence *= c.confidence;
    }
    return out;
  }

  // The indices of the candidates matching nested `d`; `the` requires exactly one.
  Result<std::vector<size_t>> Set(const query::Description& d) {
    if (auto it = sets_.find(&d); it != sets_.end()) return it->second;
    SHERLOCK_ASSIGN_OR_RETURN(std::vector<ObjectMatch> all, Evaluate(d));
    std::vector<size_t> set;
    for (const ObjectMatch& m : all) {
      if (m.failures() == 0) set.push_back(m.index);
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
  Result<ClassId> AskedClass(const std::string& name) {
    auto cls = kb_.FindClass(name);
    if (!cls.ok()) return FailedPrecondition(cls.status().message() + " in the knowledge base");
    return *cls;
  }

  // The class of an object by its class name, cached; nullopt when unknown to the ontology.
  std::optional<ClassId> ObjectClass(const std::string& name) {
    if (name.empty()) return std::nullopt;
    auto [it, inserted] = classes_.try_emplace(name);
    if (inserted) {
      auto cls = kb_.FindClass(name);
      if (cls.ok()) it->second = *cls;
    }
    return it->second;
  }

  AttributeCheck CheckClass(const std::string& attribute, const std::string& wanted, ClassId asked,
                            const CandidateObject& c) {
    AttributeCheck check{attribute, false, wanted, c.class_name.empty() ? "no class" : c.class_name,
                         c.class_confidence};
    const auto cls = ObjectClass(c.class_name);
    check.passed = cls && kb_.IsSubClassOf(*cls, asked);
    return check;
  }

  Result<AttributeCheck> Check(const query::Attribute& a, const CandidateObject& c, size_t self) {
    const std::string& name = a.name;
    if (name == "type" || name == "class") {
      const std::string word = Word(a.value);
      if (word.empty()) return InvalidArgument(query::Print(a) + ": expected a class name");
      SHERLOCK_ASSIGN_OR_RETURN(ClassId asked, AskedClass(word));
      return CheckClass(name, word, asked, c);
    }
    if (IsQuantity(name)) return CheckQuantity(a, c);
    if (name == "location" || name == "category") return CheckLocation(a, c, self);
    if (name == "contains") return CheckContains(a, c);
    if (name == "part-of") return CheckPartOf(a, c, self);
    if (name == "obj-part") return CheckObjPart(a, c);
    if (name == "pose") {
      return AttributeCheck{name, c.X_WO.has_value(), "a pose", c.X_WO ? "a pose" : "no pose"};
    }
    return CheckSymbol(a, c);
  }

  // color, shape, size, logo, ...: the best annotated value, or any with at least min_share.
  Result<AttributeCheck> CheckSymbol(const query::Attribute& a, const CandidateObject& c) {
    const std::string asked = Word(a.value);
    if (asked.empty()) return InvalidArgument(query::Print(a) + ": expected a word");
    AttributeCheck check{a.name, false, asked, "nothing annotated", 1.0};
    const auto it = c.symbols.find(a.name);
    if (it == c.symbols.end() || it->second.empty()) return check;
    check.had = it->second.front().value;
    check.confidence = it->second.front().confidence;
    for (size_t k = 0; k < it->second.size(); ++k) {
      const ScoredValue& v = it->second[k];
      if ((k == 0 || v.confidence >= o_.min_share) && kb_.ValueSatisfies(a.name, asked, v.value)) {
        check.passed = true;
        check.had = v.value;
        check.confidence = v.confidence;
        break;
      }
    }
    return check;
  }

  Result<AttributeCheck> CheckQuantity(const query::Attribute& a, const CandidateObject& c) {
    const query::Dimension dimension = DimensionOfQuantity(a.name);
    const auto in_base = [&](const query::Number& n) -> Result<double> {
      if (query::DimensionOf(n) != dimension && !n.unit.empty()) {
        return InvalidArgument(query::Print(a) + ": " + n.unit + " is not a unit of " + a.name);
      }
      return query::InBaseUnit(n);
    };
    double low = -INFINITY, high = INFINITY;
    bool low_open = false, high_open = false;
    if (a.value.Is<query::Number>()) {
      SHERLOCK_ASSIGN_OR_RETURN(double v, in_base(a.value.As<query::Number>()));
      low = v * (1 - o_.tolerance);
      high = v * (1 + o_.tolerance);
    } else if (a.value.Is<query::Comparison>()) {
      const auto& cmp = a.value.As<query::Comparison>();
      SHERLOCK_ASSIGN_OR_RETURN(double v, in_base(cmp.bound));
      using Op = query::ComparisonOp;
      if (cmp.op == Op::kGreater || cmp.op == Op::kGreaterEqual) low = v;
      if (cmp.op == Op::kLess || cmp.op == Op::kLessEqual) high = v;
      low_open = cmp.op == Op::kGreater;
      high_open = cmp.op == Op::kLess;
    } else if (a.value.Is<query::Range>()) {
      SHERLOCK_ASSIGN_OR_RETURN(low, in_base(a.value.As<query::Range>().low));
      SHERLOCK_ASSIGN_OR_RETURN(high, in_base(a.value.As<query::Range>().high));
    } else {
      return InvalidArgument(query::Print(a) + ": expected a number, a comparison or a range");
    }
    const std::string unit = dimension == query::Dimension::kVolume ? " m^3" : " m";
    AttributeCheck check{a.name, false, query::Print(a.value), "unknown", 1.0};
    const auto it = c.quantities.find(a.name);
    if (it == c.quantities.end()) return check;
    const double v = it->second;
    check.had = FormatNumber(v) + unit;
    check.passed = (low_open ? v > low : v >= low) && (high_open ? v < high : v <= high);
    return check;
  }

  Result<AttributeCheck> CheckLocation(const query::Attribute& a, const CandidateObject& c,
                                       size_t self) {
    const query::Value& v = a.value;
    const std::string region = c.region.empty() ? "no region" : c.region;
    if (v.Is<query::Category>()) {
      const std::string& want = v.As<query::Category>().name;
      return AttributeCheck{a.name, c.region_category == want, want, c.region_category};
    }
    if (!v.Is<query::Relation>()) {
      const std::string want = Word(v);
      if (want.empty()) return InvalidArgument(query::Print(a) + ": expected a region or relation");
      return AttributeCheck{a.name, c.region == want || c.region_category == want, want, region};
    }
    const auto& relation = v.As<query::Relation>();
    const query::Value& target = *relation.target;
    const std::string wanted = query::Print(v);
    if (target.Is<query::Category>() || !Word(target).empty()) {
      // A region of the semantic map, by name or category.
      const std::string want =
          target.Is<query::Category>() ? target.As<query::Category>().name : Word(target);
      return AttributeCheck{a.name, c.region == want || c.region_category == want, wanted, region};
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
        return AttributeCheck{a.name, true, wanted, "#" + candidates_[r].id};
      }
    }
    return AttributeCheck{a.name, false, wanted,
                          references.empty() ? "no such reference object" : "elsewhere"};
  }

  Result<AttributeCheck> CheckContains(const query::Attribute& a, const CandidateObject& c) {
    const std::string had =
        c.contains.empty() ? "nothing" : std::to_string(c.contains.size()) + " objects";
    if (a.value.Is<query::Nothing>())
      return AttributeCheck{a.name, c.contains.empty(), "nothing", had};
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
      if (!inside) return AttributeCheck{a.name, false, query::Print(*d), had};
    }
    return AttributeCheck{a.name, true, query::Print(a.value), had};
  }

  Result<AttributeCheck> CheckPartOf(const query::Attribute& a, const CandidateObject& c,
                                     size_t self) {
    const std::string had = c.part_of.empty() ? "no whole" : "#" + c.part_of;
    if (a.value.Is<query::ObjectId>()) {
      const std::string& id = a.value.As<query::ObjectId>().id;
      return AttributeCheck{a.name, c.part_of == id, "#" + id, had};
    }
    if (const query::Description* d = a.value.description()) {
      SHERLOCK_ASSIGN_OR_RETURN(std::vector<size_t> set, Set(*d));
      const bool part = std::any_of(set.begin(), set.end(), [&](size_t i) {
        return i != self && candidates_[i].id == c.part_of;
      });
      return AttributeCheck{a.name, part, query::Print(*d), had};
    }
    const std::string word = Word(a.value);
    return AttributeCheck{a.name, !word.empty() && c.part_of == word, word, had};
  }

  // (obj-part handle): some candidate that is part of this one is of the named class.
  Result<AttributeCheck> CheckObjPart(const query::Attribute& a, const CandidateObject& c) {
    const std::string word = Word(a.value);
    if (word.empty()) return InvalidArgument(query::Print(a) + ": expected a part's class");
    SHERLOCK_ASSIGN_OR_RETURN(ClassId asked, AskedClass(word));
    for (const CandidateObject& other : candidates_) {
      if (other.part_of != c.id) continue;
      const auto cls = ObjectClass(other.class_name);
      if (cls && kb_.IsSubClassOf(*cls, asked)) {
        return AttributeCheck{a.name, true, word, "#" + other.id};
      }
    }
    return AttributeCheck{a.name, false, word, "no such part"};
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
  std::unordered_map<std::string, std::optional<ClassId>> classes_;
  std::unordered_map<const query::Description*, std::vector<size_t>> sets_;
};

Matcher::Matcher(const KnowledgeBase& kb, MatchOptions options)
    : kb_(kb), options_(std::move(options)) {}

Result<MatchResult> Matcher::Match(const query::Description& description,
                                   const std::vector<CandidateObject>& candidates) const {
  MatchRun run(*this, candidates);
  SHERLOCK_ASSIGN_OR_RETURN(std::vector<ObjectMatch> all, run.Evaluate(description));
  MatchResult result;
  for (ObjectMatch& m : all) {
    if (m.failures() == 0) result.matches.push_back(std::move(m));
  }
  const auto best_first = [](const ObjectMatch& a, const ObjectMatch& b) {
    if (a.confidence != b.confidence) return a.confidence > b.confidence;
    return a.id < b.id;
  };
  std::sort(result.matches.begin(), result.matches.end(), best_first);
  if (description.determiner == query::Determiner::kDefinite && result.matches.size() > 1) {
    std::vector<size_t> set;
    for (const ObjectMatch& m : result.matches) set.push_back(m.index);
    return run.Ambiguity(description, set);
  }
  if (result.matches.empty()) {
    std::stable_sort(all.begin(), all.end(), [](const ObjectMatch& a, const ObjectMatch& b) {
      return a.failures() < b.failures();
    });
    all.resize(std::min(all.size(), options_.nearest_count));
    result.nearest = std::move(all);
  }
  return result;
}

}  // namespace sherlock::kb
