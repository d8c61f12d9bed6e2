#include "kb/knowledge_base.h"

#include <algorithm>
#include <set>

#include "kb/capabilities/capability_ontology.h"
#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

const std::string kQueryAttribute = std::string(iri::kSherlock) + "queryAttribute";
const std::string kQueryValue = std::string(iri::kSherlock) + "queryValue";

std::optional<PropertyId> PropertyByIri(const Ontology& o, const std::string& iri) {
  auto id = o.FindProperty(iri);
  if (!id.ok()) return std::nullopt;
  return *id;
}

}  // namespace

KnowledgeBase::KnowledgeBase(Ontology ontology) : ontology_(std::move(ontology)) {
  visual_property_ = PropertyByIri(ontology_, std::string(iri::kSherlock) + "hasVisualProperty");
  found_in_ = PropertyByIri(ontology_, std::string(iri::kSherlock) + "isFoundIn");
  found_on_ = PropertyByIri(ontology_, std::string(iri::kSherlock) + "isFoundOn");
  specialised_for_ = PropertyByIri(ontology_, std::string(iri::kSherlock) + "specialisedFor");
  for (ClassId c = 0; c < ontology_.class_count(); ++c) {
    const ClassInfo& info = ontology_.Class(c);
    const std::string attribute = info.Annotation(kQueryAttribute);
    const std::string value = info.Annotation(kQueryValue);
    if (!attribute.empty() && !value.empty()) appearance_.emplace(attribute + ":" + value, c);
  }
}

Result<KnowledgeBase> KnowledgeBase::Load(const Registry* registry,
                                          const std::vector<std::string>& extra_files) {
  OwlLoadOptions options;
  options.search_dirs.push_back(ProjectOntologyDir());
  if (registry != nullptr) {
    options.generated_turtle[kCapabilityOntologyName] = CapabilityOntologyTurtle(*registry);
  }
  SHERLOCK_ASSIGN_OR_RETURN(std::vector<std::string> paths, OntologyFilesIn(ProjectOntologyDir()));
  paths.insert(paths.end(), extra_files.begin(), extra_files.end());
  SHERLOCK_ASSIGN_OR_RETURN(Ontology ontology, LoadOntology(paths, options));
  return KnowledgeBase(std::move(ontology));
}

std::vector<ClassId> KnowledgeBase::SelfAndSubClasses(ClassId cls) const {
  std::vector<ClassId> out = ontology_.SubClasses(cls, false);
  out.push_back(cls);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<VisualFact> KnowledgeBase::VisualProperties(ClassId cls) const {
  std::vector<VisualFact> out;
  if (!visual_property_) return out;
  std::set<std::string> seen;
  for (const Restriction& r : ontology_.RestrictionsOn(cls, *visual_property_)) {
    if (!r.filler_class) continue;
    const ClassInfo& filler = ontology_.Class(*r.filler_class);
    const std::string attribute = filler.Annotation(kQueryAttribute);
    const std::string value = filler.Annotation(kQueryValue);
    if (attribute.empty() || value.empty() || !seen.insert(attribute).second) continue;
    out.push_back({attribute, value, *r.filler_class, r.declared_on});
  }
  return out;
}

std::vector<UsualPlace> KnowledgeBase::UsualPlaces(ClassId cls) const {
  std::vector<UsualPlace> out;
  for (const auto& [property, relation] :
       {std::pair{found_in_, "in"}, std::pair{found_on_, "on"}}) {
    if (!property) continue;
    for (const Restriction& r : ontology_.RestrictionsOn(cls, *property)) {
      if (r.filler_class) out.push_back({relation, *r.filler_class, r.declared_on});
    }
  }
  return out;
}

std::vector<VisualFact> KnowledgeBase::SpecialisedFor(const std::string& annotator_name) const {
  std::vector<VisualFact> out;
  const auto cls = ontology_.ClassByIri(std::string(iri::kCapabilities) + annotator_name);
  if (!specialised_for_ || !cls) return out;
  for (const Restriction& r : ontology_.RestrictionsOn(*cls, *specialised_for_)) {
    if (!r.filler_class) continue;
    const ClassInfo& filler = ontology_.Class(*r.filler_class);
    out.push_back({filler.Annotation(kQueryAttribute), filler.Annotation(kQueryValue),
                   *r.filler_class, r.declared_on});
  }
  return out;
}

std::optional<ClassId> KnowledgeBase::AppearanceClass(const std::string& attribute,
                                                      const std::string& value) const {
  const auto it = appearance_.find(attribute + ":" + value);
  if (it == appearance_.end()) return std::nullopt;
  return it->second;
}

bool KnowledgeBase::ValueSatisfies(const std::string& attribute, const std::string& asked,
                                   const std::string& annotated) const {
  if (asked == annotated) return true;
  const auto asked_class = AppearanceClass(attribute, asked);
  const auto annotated_class = AppearanceClass(attribute, annotated);
  return asked_class && annotated_class && IsSubClassOf(*annotated_class, *asked_class);
}

}  // namespace sherlock::kb
