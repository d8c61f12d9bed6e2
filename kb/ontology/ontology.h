#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/base/result.h"
#include "kb/ontology/class_closure.h"

namespace sherlock::kb {

using ClassId = uint32_t;
using PropertyId = uint32_t;
using IndividualId = uint32_t;

enum class PropertyKind { kObject, kData, kAnnotation, kUnknown };

/// A named entity of the ontology: its IRI, the name after '#' or the last '/', and the
/// literal annotations on it (rdfs:label, rdfs:comment, sherlock:queryAttribute, ...).
struct Entity {
  std::string iri;
  std::string local_name;
  std::multimap<std::string, std::string> annotations;  // property IRI -> literal
  /// The first annotation with `property_iri`, or empty.
  std::string Annotation(std::string_view property_iri) const;
};

/// `property some filler_class` or `property value filler_individual|literal`, declared on
/// `declared_on` (a restriction holds for every subclass of it too).
struct Restriction {
  enum class Kind { kSome, kValue };
  Kind kind = Kind::kSome;
  PropertyId property = 0;
  std::optional<ClassId> filler_class;            // kSome
  std::optional<IndividualId> filler_individual;  // kValue with an IRI
  std::string literal;                            // kValue with a literal
  ClassId declared_on = 0;
};

/// `individual property object` (an individual) or `individual property "literal"`.
struct Assertion {
  PropertyId property = 0;
  std::optional<IndividualId> object;
  std::string literal;
  std::string datatype;
};

struct ClassInfo : Entity {
  std::vector<ClassId> direct_supers;
  std::vector<Restriction> restrictions;  // declared on this class only
};

struct PropertyInfo : Entity {
  PropertyKind kind = PropertyKind::kUnknown;
  std::vector<PropertyId> direct_supers;
};

struct IndividualInfo : Entity {
  std::vector<ClassId> types;
  std::vector<Assertion> assertions;
};

/// A TBox and ABox in OWL's subset that Sherlock reasons with, and the reasoning the query path
/// needs, precomputed by Finalize(): the subsumption closure as a bitset over dense class ids
/// (IsSubClassOf is two loads and a shift), restrictions inherited down the hierarchy,
/// sub-property closure. owl:Thing is always class 0 and every class is below it.
///
/// Built by LoadOntology() (owl_loader.h) or in code through the Add* methods, which are valid
/// only before Finalize(); the query methods only after it.
/// Thread-safety: after Finalize(), const methods are safe from any number of threads.
class Ontology {
 public:
  Ontology();

  // --- building (before Finalize) ---
  ClassId AddClass(const std::string& iri);
  PropertyId AddProperty(const std::string& iri, PropertyKind kind);
  IndividualId AddIndividual(const std::string& iri);
  void AddSubClassOf(ClassId sub, ClassId super);
  void AddRestriction(ClassId on, Restriction restriction);
  void AddSubPropertyOf(PropertyId sub, PropertyId super);
  void AddType(IndividualId individual, ClassId type);
  void AddAssertion(IndividualId individual, Assertion assertion);
  void AddAnnotation(const std::string& subject_iri, const std::string& property_iri,
                     const std::string& literal);
  void AddPrefix(const std::string& prefix, const std::string& namespace_iri);
  void AddWarning(std::string warning) { warnings_.push_back(std::move(warning)); }
  /// Computes the closures. Call once, after the last Add*.
  void Finalize();

  // --- lookup ---
  /// A class by full IRI, by `prefix:Local`, or by local name when exactly one class has it;
  /// a local name is also tried case-insensitively and with dashes removed (`tube-rack` finds
  /// TubeRack). Errors: kNotFound "no class 'X'", kInvalidArgument "'X' is ambiguous: <iris>".
  Result<ClassId> FindClass(std::string_view name) const;
  Result<PropertyId> FindProperty(std::string_view name) const;
  Result<IndividualId> FindIndividual(std::string_view name) const;
  std::optional<ClassId> ClassByIri(std::string_view iri) const;

  size_t class_count() const { return classes_.size(); }
  size_t property_count() const { return properties_.size(); }
  size_t individual_count() const { return individuals_.size(); }
  const ClassInfo& Class(ClassId id) const { return classes_[id]; }
  const PropertyInfo& Property(PropertyId id) const { return properties_[id]; }
  const IndividualInfo& Individual(IndividualId id) const { return individuals_[id]; }
  /// What the loader skipped or could not resolve, each kind of construct reported once.
  const std::vector<std::string>& warnings() const { return warnings_; }
  const std::map<std::string, std::string>& prefixes() const { return prefixes_; }

  // --- reasoning (after Finalize) ---
  /// sub ⊑ super, reflexive. Constant time (one bit of the closure).
  bool IsSubClassOf(ClassId sub, ClassId super) const { return closure_.Test(sub, super); }
  bool IsSubPropertyOf(PropertyId sub, PropertyId super) const;
  /// Direct or all (transitive, excluding the class itself) superclasses, sorted by id.
  std::vector<ClassId> SuperClasses(ClassId id, bool direct_only) const;
  std::vector<ClassId> SubClasses(ClassId id, bool direct_only) const;
  /// The restrictions of `id` and of all its superclasses, nearest first.
  const std::vector<Restriction>& InheritedRestrictions(ClassId id) const { return inherited_[id]; }
  /// The inherited restrictions whose property is `property` or one of its sub-properties.
  std::vector<Restriction> RestrictionsOn(ClassId id, PropertyId property) const;
  /// True if some asserted type of `individual` is subsumed by `type`.
  bool IsInstanceOf(IndividualId individual, ClassId type) const;

 private:
  std::optional<uint32_t> FindByName(const std::vector<const Entity*>& entities,
                                     std::string_view name, std::string* error) const;

  std::vector<ClassInfo> classes_;
  std::vector<PropertyInfo> properties_;
  std::vector<IndividualInfo> individuals_;
  std::unordered_map<std::string, ClassId> class_by_iri_;
  std::unordered_map<std::string, PropertyId> property_by_iri_;
  std::unordered_map<std::string, IndividualId> individual_by_iri_;
  std::map<std::string, std::string> prefixes_;
  std::vector<std::string> warnings_;
  ClassClosure closure_;
  ClassClosure property_closure_;
  std::vector<std::vector<Restriction>> inherited_;
  std::unordered_map<std::string, std::vector<ClassId>> classes_by_local_name_;
};

}  // namespace sherlock::kb
