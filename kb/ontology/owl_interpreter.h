#pragma once

#include <vector>

#include "kb/ontology/ontology.h"
#include "kb/ontology/rdf_reader.h"

namespace sherlock::kb {

/// Turns the RDF triples of several documents into OWL entities and axioms of `ontology` (see
/// LoadOntology() for the subset understood). Does not finalize it.
void InterpretOwl(const std::vector<RdfDocument>& documents, Ontology& ontology);

}  // namespace sherlock::kb
