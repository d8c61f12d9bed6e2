#pragma once

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "engine/annotator/registry.h"
#include "engine/base/result.h"
#include "kb/ontology/ontology.h"
#include "kb/ontology/owl_loader.h"

namespace sherlock::kb {

/// A visual property of a class in the query language's words: (color green), with the
/// appearance class it comes from and the class that declares it.
struct VisualFact {
  std::string attribute;  // color, shape, size, logo, text
  std::string value;      // green, box, medium, Mondamin
  ClassId appearance_class = 0;
  ClassId declared_on = 0;
};

/// Where objects of a class are usually found: in or on objects of `place`.
struct UsualPlace {
  std::string relation;  // "in" or "on"
  ClassId place = 0;
  ClassId declared_on = 0;
};

/// The knowledge the planner and the matcher read, over one finalized Ontology: the project's
/// ontologies, the capability ontology generated from the annotator registry, and any extra
/// files. Appearance classes carry sk:queryAttribute/sk:queryValue, which is how (color yellow)
/// and YellowColor are tied together.
/// Thread-safety: immutable after construction; const methods are safe from any thread.
class KnowledgeBase {
 public:
  explicit KnowledgeBase(Ontology ontology);

  /// kb/ontologies (ProjectOntologyDir()), the capability ontology of `registry` (when given)
  /// and `extra_files`. Load warnings stay available in ontology().warnings().
  static Result<KnowledgeBase> Load(const Registry* registry,
                                    const std::vector<std::string>& extra_files = {});

  const Ontology& ontology() const { return ontology_; }

  /// Resolves a name of the query language to a class: `KnusperHonig`, `cup`, `tube-rack`,
  /// `sk:Food`. Errors as Ontology::FindClass.
  Result<ClassId> FindClass(std::string_view name) const { return ontology_.FindClass(name); }
  bool IsSubClassOf(ClassId sub, ClassId super) const { return ontology_.IsSubClassOf(sub, super); }
  /// `cls` and every class below it, sorted by id.
  std::vector<ClassId> SelfAndSubClasses(ClassId cls) const;

  /// The visual properties of `cls`, its own and inherited, nearest first; for each attribute
  /// only the nearest (most specific) value is kept.
  std::vector<VisualFact> VisualProperties(ClassId cls) const;
  /// Where objects of `cls` are usually found (sk:isFoundIn / sk:isFoundOn), own and inherited.
  std::vector<UsualPlace> UsualPlaces(ClassId cls) const;

  /// The visual properties annotator `annotator_name` is specialised for (sk:specialisedFor in
  /// annotator_knowledge.ttl), e.g. FlatObjects: (shape flat). Empty for general annotators.
  std::vector<VisualFact> SpecialisedFor(const std::string& annotator_name) const;

  /// The appearance class written (attribute value), e.g. (shape cylinder) -> CylinderShape.
  std::optional<ClassId> AppearanceClass(const std::string& attribute,
                                         const std::string& value) const;
  /// True if an object annotated `annotated` for `attribute` satisfies a query for `asked`:
  /// equal words, or the annotated appearance class is below the asked one (cylinder is round).
  bool ValueSatisfies(const std::string& attribute, const std::string& asked,
                      const std::string& annotated) const;

 private:
  Ontology ontology_;
  std::optional<PropertyId> visual_property_;
  std::optional<PropertyId> found_in_;
  std::optional<PropertyId> found_on_;
  std::optional<PropertyId> specialised_for_;
  std::unordered_map<std::string, ClassId> appearance_;  // "attribute:value" -> class
};

}  // namespace sherlock::kb
