#include "kb/ontology/ontology.h"

#include <algorithm>
#include <cctype>

#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

std::string LocalName(const std::string& iri) {
  const size_t cut = iri.find_last_of("#/");
  return cut == std::string::npos ? iri : iri.substr(cut + 1);
}

// Lower case without dashes or underscores: `tube-rack`, `Tube_Rack` and `TubeRack` compare
// equal.
std::string Folded(std::string_view name) {
  std::string out;
  for (char c : name) {
    if (c == '-' || c == '_') continue;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

template <typename Info>
uint32_t AddEntity(const std::string& iri, std::vector<Info>& entities,
                   std::unordered_map<std::string, uint32_t>& by_iri) {
  auto [it, inserted] = by_iri.try_emplace(iri, static_cast<uint32_t>(entities.size()));
  if (inserted) {
    Info info;
    info.iri = iri;
    info.local_name = LocalName(iri);
    entities.push_back(std::move(info));
  }
  return it->second;
}

template <typename Info>
std::vector<const Entity*> Pointers(const std::vector<Info>& entities) {
  std::vector<const Entity*> out;
  out.reserve(entities.size());
  for (const auto& e : entities) out.push_back(&e);
  return out;
}

}  // namespace

std::string Entity::Annotation(std::string_view property_iri) const {
  const auto it = annotations.find(std::string(property_iri));
  return it == annotations.end() ? std::string() : it->second;
}

Ontology::Ontology() { AddClass(iri::kOwlThing); }

ClassId Ontology::AddClass(const std::string& iri) {
  return AddEntity(iri, classes_, class_by_iri_);
}

PropertyId Ontology::AddProperty(const std::string& iri, PropertyKind kind) {
  const PropertyId id = AddEntity(iri, properties_, property_by_iri_);
  if (kind != PropertyKind::kUnknown) properties_[id].kind = kind;
  return id;
}

IndividualId Ontology::AddIndividual(const std::string& iri) {
  return AddEntity(iri, individuals_, individual_by_iri_);
}

void Ontology::AddSubClassOf(ClassId sub, ClassId super) {
  auto& supers = classes_[sub].direct_supers;
  if (sub != super && std::find(supers.begin(), supers.end(), super) == supers.end()) {
    supers.push_back(super);
  }
}

void Ontology::AddRestriction(ClassId on, Restriction restriction) {
  restriction.declared_on = on;
  classes_[on].restrictions.push_back(std::move(restriction));
}

void Ontology::AddSubPropertyOf(PropertyId sub, PropertyId super) {
  properties_[sub].direct_supers.push_back(super);
}

void Ontology::AddType(IndividualId individual, ClassId type) {
  auto& types = individuals_[individual].types;
  if (std::find(types.begin(), types.end(), type) == types.end()) types.push_back(type);
}

void Ontology::AddAssertion(IndividualId individual, Assertion assertion) {
  individuals_[individual].assertions.push_back(std::move(assertion));
}

void Ontology::AddAnnotation(const std::string& subject_iri, const std::string& property_iri,
                             const std::string& literal) {
  Entity* entity = nullptr;
  if (auto it = class_by_iri_.find(subject_iri); it != class_by_iri_.end()) {
    entity = &classes_[it->second];
  } else if (auto p = property_by_iri_.find(subject_iri); p != property_by_iri_.end()) {
    entity = &properties_[p->second];
  } else if (auto i = individual_by_iri_.find(subject_iri); i != individual_by_iri_.end()) {
    entity = &individuals_[i->second];
  }
  if (entity != nullptr) entity->annotations.emplace(property_iri, literal);
}

void Ontology::AddPrefix(const std::string& prefix, const std::string& namespace_iri) {
  prefixes_.emplace(prefix, namespace_iri);
}

void Ontology::Finalize() {
  std::vector<std::vector<uint32_t>> edges(classes_.size());
  for (ClassId c = 1; c < classes_.size(); ++c) {
    edges[c] = classes_[c].direct_supers;
    edges[c].push_back(0);  // owl:Thing
  }
  closure_.Compute(edges);
  for (ClassId c = 0; c < classes_.size(); ++c) {
    classes_by_local_name_[classes_[c].local_name].push_back(c);
  }

  std::vector<std::vector<uint32_t>> property_edges(properties_.size());
  for (PropertyId p = 0; p < properties_.size(); ++p) {
    property_edges[p] = properties_[p].direct_supers;
  }
  property_closure_.Compute(property_edges);

  // Nearest first: the class's own restrictions, then those of its ancestors, deeper ones (with
  // more ancestors of their own) before shallower ones.
  std::vector<ClassId> restricted;
  std::vector<size_t> reach(classes_.size());
  for (ClassId a = 0; a < classes_.size(); ++a) {
    if (!classes_[a].restrictions.empty()) restricted.push_back(a);
    reach[a] = closure_.CountReachable(a);
  }
  inherited_.assign(classes_.size(), {});
  for (ClassId c = 0; c < classes_.size(); ++c) {
    std::vector<std::pair<size_t, ClassId>> ancestors;  // (order key, class)
    for (ClassId a : restricted) {
      if (closure_.Test(c, a)) ancestors.push_back({a == c ? 0 : SIZE_MAX - reach[a], a});
    }
    std::sort(ancestors.begin(), ancestors.end());
    for (const auto& [depth, a] : ancestors) {
      inherited_[c].insert(inherited_[c].end(), classes_[a].restrictions.begin(),
                           classes_[a].restrictions.end());
    }
  }
}

std::optional<uint32_t> Ontology::FindByName(const std::vector<const Entity*>& entities,
                                             std::string_view name, std::string* error) const {
  std::string wanted(name);
  if (const size_t colon = wanted.find(':');
      colon != std::string::npos && wanted.find("://") == std::string::npos) {
    if (auto it = prefixes_.find(wanted.substr(0, colon)); it != prefixes_.end()) {
      wanted = it->second + wanted.substr(colon + 1);
    }
  }
  std::vector<uint32_t> exact, by_local, by_folded;
  const std::string folded = Folded(name);
  for (uint32_t i = 0; i < entities.size(); ++i) {
    const Entity& e = *entities[i];
    if (e.iri == wanted) exact.push_back(i);
    if (e.local_name == name) by_local.push_back(i);
    if (Folded(e.local_name) == folded) by_folded.push_back(i);
  }
  for (const auto* found : {&exact, &by_local, &by_folded}) {
    if (found->size() == 1) return found->front();
    if (found->size() > 1) {
      *error = "'" + std::string(name) + "' is ambiguous:";
      for (uint32_t i : *found) *error += " " + entities[i]->iri;
      return std::nullopt;
    }
  }
  return std::nullopt;
}

Result<ClassId> Ontology::FindClass(std::string_view name) const {
  if (auto it = class_by_iri_.find(std::string(name)); it != class_by_iri_.end()) {
    return it->second;
  }
  if (auto it = classes_by_local_name_.find(std::string(name));
      it != classes_by_local_name_.end() && it->second.size() == 1) {
    return it->second.front();
  }
  std::string error;
  if (auto id = FindByName(Pointers(classes_), name, &error)) return *id;
  if (!error.empty()) return InvalidArgument(error);
  return NotFound("no class '" + std::string(name) + "'");
}

Result<PropertyId> Ontology::FindProperty(std::string_view name) const {
  if (auto it = property_by_iri_.find(std::string(name)); it != property_by_iri_.end()) {
    return it->second;
  }
  std::string error;
  if (auto id = FindByName(Pointers(properties_), name, &error)) return *id;
  if (!error.empty()) return InvalidArgument(error);
  return NotFound("no property '" + std::string(name) + "'");
}

Result<IndividualId> Ontology::FindIndividual(std::string_view name) const {
  if (auto it = individual_by_iri_.find(std::string(name)); it != individual_by_iri_.end()) {
    return it->second;
  }
  std::string error;
  if (auto id = FindByName(Pointers(individuals_), name, &error)) return *id;
  if (!error.empty()) return InvalidArgument(error);
  return NotFound("no individual '" + std::string(name) + "'");
}

std::optional<ClassId> Ontology::ClassByIri(std::string_view iri) const {
  const auto it = class_by_iri_.find(std::string(iri));
  if (it == class_by_iri_.end()) return std::nullopt;
  return it->second;
}

bool Ontology::IsSubPropertyOf(PropertyId sub, PropertyId super) const {
  return property_closure_.Test(sub, super);
}

std::vector<ClassId> Ontology::SuperClasses(ClassId id, bool direct_only) const {
  std::vector<ClassId> out;
  if (direct_only) {
    out = classes_[id].direct_supers;
    if (out.empty() && id != 0) out.push_back(0);
  } else {
    for (ClassId c = 0; c < classes_.size(); ++c) {
      if (c != id && closure_.Test(id, c)) out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<ClassId> Ontology::SubClasses(ClassId id, bool direct_only) const {
  std::vector<ClassId> out;
  for (ClassId c = 1; c < classes_.size(); ++c) {
    if (c == id) continue;
    if (direct_only) {
      const auto& supers = classes_[c].direct_supers;
      const bool direct =
          id == 0 ? supers.empty() : std::find(supers.begin(), supers.end(), id) != supers.end();
      if (direct) out.push_back(c);
    } else if (closure_.Test(c, id)) {
      out.push_back(c);
    }
  }
  return out;
}

std::vector<Restriction> Ontology::RestrictionsOn(ClassId id, PropertyId property) const {
  std::vector<Restriction> out;
  for (const Restriction& r : inherited_[id]) {
    if (IsSubPropertyOf(r.property, property)) out.push_back(r);
  }
  return out;
}

bool Ontology::IsInstanceOf(IndividualId individual, ClassId type) const {
  for (ClassId t : individuals_[individual].types) {
    if (closure_.Test(t, type)) return true;
  }
  return false;
}

}  // namespace sherlock::kb
