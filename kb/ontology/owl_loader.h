#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/base/result.h"
#include "kb/ontology/ontology.h"

namespace sherlock::kb {

/// Where owl:imports are looked for. An import IRI is resolved, in order, through
/// `import_files` (IRI -> path), then as a file named like the IRI's last path segment (as it is,
/// and with .owl, .ttl and .rdf) in the importing file's folder and in `search_dirs`.
/// Unresolvable imports are warnings, not errors.
struct OwlLoadOptions {
  std::map<std::string, std::string> import_files;
  std::vector<std::string> search_dirs;
  /// Generated ontologies to load with the files: name -> Turtle text (the capability ontology).
  std::map<std::string, std::string> generated_turtle;
};

/// Loads ontologies in RDF/XML or Turtle (as Protégé and KnowRob write them) and their imports
/// into one finalized Ontology. Understood: owl:Class/rdfs:Class, rdfs:subClassOf,
/// owl:equivalentClass (between named classes both ways; to a class expression as necessary
/// conditions), owl:intersectionOf of the above, restrictions with owl:someValuesFrom and
/// owl:hasValue, object/data/annotation properties with rdfs:subPropertyOf, individuals with
/// rdf:type and property assertions, literal annotations. Anything else is reported once per
/// construct in Ontology::warnings() and skipped. Errors: a missing or malformed file (file, line
/// and column).
/// Thread-safety: safe to call concurrently.
Result<Ontology> LoadOntology(const std::vector<std::string>& paths,
                              const OwlLoadOptions& options = {});

/// Loads every .owl and .ttl file under `dir` (sorted by name; imports among them resolve to
/// each other).
Result<Ontology> LoadOntologyDir(const std::string& dir, const OwlLoadOptions& options = {});

/// The .owl and .ttl files directly in `dir`, sorted; kNotFound if there are none.
Result<std::vector<std::string>> OntologyFilesIn(const std::string& dir);

/// The folder of the project's ontologies (kb/ontologies in the source tree), or
/// $SHERLOCK_KB_DIR when set.
std::string ProjectOntologyDir();

}  // namespace sherlock::kb
