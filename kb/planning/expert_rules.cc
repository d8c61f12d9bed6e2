#include "kb/planning/expert_rules.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

constexpr char kRdfsLabel[] = "http://www.w3.org/2000/01/rdf-schema#label";
constexpr char kRdfsComment[] = "http://www.w3.org/2000/01/rdf-schema#comment";

std::optional<PropertyId> Property(const Ontology& o, const char* local) {
  auto p = o.FindProperty(std::string(iri::kSherlock) + local);
  if (!p.ok()) return std::nullopt;
  return *p;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The literals of `property` restrictions on `cls`, and the classes of its someValuesFrom ones.
void Collect(const Ontology& o, ClassId cls, std::optional<PropertyId> property,
             std::vector<std::string>* literals, std::vector<ClassId>* classes) {
  if (!property) return;
  for (const Restriction& r : o.RestrictionsOn(cls, *property)) {
    if (literals != nullptr && r.kind == Restriction::Kind::kValue && !r.literal.empty()) {
      literals->push_back(r.literal);
    }
    if (classes != nullptr && r.filler_class) classes->push_back(*r.filler_class);
  }
}

}  // namespace

std::vector<ExpertRule> ExpertRules(const KnowledgeBase& kb, const Registry& registry) {
  const Ontology& o = kb.ontology();
  const auto serves = Property(o, "servesAttribute");
  const auto applies = Property(o, "appliesTo");
  const auto shape = Property(o, "requiresShape");
  std::vector<ExpertRule> out;
  for (const AnnotatorDescriptor* d : registry.Descriptors()) {
    const auto cls = o.ClassByIri(std::string(iri::kCapabilities) + d->name);
    if (!cls) continue;
    ExpertRule rule{d->name, {}, {}, {}};
    Collect(o, *cls, serves, &rule.serves, nullptr);
    Collect(o, *cls, applies, nullptr, &rule.applies_to);
    Collect(o, *cls, shape, nullptr, &rule.shapes);
    if (!rule.serves.empty()) out.push_back(std::move(rule));
  }
  return out;
}

std::vector<OutOfScopeExpert> OutOfScopeExperts(const KnowledgeBase& kb) {
  const Ontology& o = kb.ontology();
  std::vector<OutOfScopeExpert> out;
  const auto root = o.ClassByIri(std::string(iri::kSherlock) + "OutOfScopeExpert");
  if (!root) return out;
  const auto serves = Property(o, "servesAttribute");
  for (ClassId c : o.SubClasses(*root, /*direct_only=*/false)) {
    const ClassInfo& info = o.Class(c);
    OutOfScopeExpert e{info.local_name, {info.local_name}, {}, info.Annotation(kRdfsComment)};
    const auto [begin, end] = info.annotations.equal_range(kRdfsLabel);
    for (auto it = begin; it != end; ++it) e.labels.push_back(it->second);
    Collect(o, c, serves, &e.serves, nullptr);
    out.push_back(std::move(e));
  }
  return out;
}

std::optional<OutOfScopeExpert> OutOfScopeFor(const KnowledgeBase& kb, const std::string& word,
                                              const std::string& attribute) {
  const std::vector<OutOfScopeExpert> experts = OutOfScopeExperts(kb);
  const std::string lower = Lower(word);
  for (const OutOfScopeExpert& e : experts) {
    for (const std::string& label : e.labels) {
      if (!lower.empty() && Lower(label) == lower) return e;
    }
    if (Lower(attribute) == Lower(e.name)) return e;
    for (const std::string& label : e.labels) {
      if (Lower(attribute) == Lower(label)) return e;
    }
  }
  for (const OutOfScopeExpert& e : experts) {
    if (std::find(e.serves.begin(), e.serves.end(), attribute) != e.serves.end()) return e;
  }
  return std::nullopt;
}

bool RuleApplies(const KnowledgeBase& kb, const ExpertRule& rule, const InspectedObject& object,
                 std::string* why) {
  const Ontology& o = kb.ontology();
  std::string reason;
  if (!rule.applies_to.empty()) {
    if (!object.cls) return false;
    const auto it = std::find_if(rule.applies_to.begin(), rule.applies_to.end(),
                                 [&](ClassId c) { return kb.IsSubClassOf(*object.cls, c); });
    if (it == rule.applies_to.end()) return false;
    reason = o.Class(*object.cls).local_name + " is a " + o.Class(*it).local_name;
  }
  if (!rule.shapes.empty()) {
    std::string shape_reason;
    for (ClassId wanted : rule.shapes) {
      // The shape the knowledge base gives the object's class.
      if (object.cls) {
        for (const VisualFact& f : kb.VisualProperties(*object.cls)) {
          if (f.attribute == "shape" && kb.IsSubClassOf(f.appearance_class, wanted)) {
            shape_reason = "its class's shape is " + f.value;
          }
        }
      }
      // A perceived shape word below the wanted one (cylinder), or the general word it refines.
      for (const std::string& word : object.shapes) {
        if (!shape_reason.empty()) break;
        const auto perceived = kb.AppearanceClass("shape", word);
        if (perceived && kb.IsSubClassOf(*perceived, wanted)) {
          shape_reason = "it was perceived " + word;
        }
      }
      if (!shape_reason.empty()) break;
    }
    if (shape_reason.empty()) return false;
    reason += (reason.empty() ? "" : ", ") + shape_reason;
  }
  if (why != nullptr) *why = reason;
  return true;
}

std::optional<std::array<double, 3>> ProductSize(const KnowledgeBase& kb, ClassId cls) {
  std::array<double, 3> size{};
  const char* names[] = {"productWidth", "productDepth", "productHeight"};
  for (int k = 0; k < 3; ++k) {
    std::vector<std::string> literals;
    Collect(kb.ontology(), cls, Property(kb.ontology(), names[k]), &literals, nullptr);
    if (literals.empty()) return std::nullopt;
    char* end = nullptr;
    size[k] = std::strtod(literals.front().c_str(), &end);
    if (end == literals.front().c_str() || !(size[k] > 0)) return std::nullopt;
  }
  return size;
}

}  // namespace sherlock::kb
