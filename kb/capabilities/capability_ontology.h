#pragma once

#include <string>

#include "engine/annotator/registry.h"

namespace sherlock::kb {

/// The capability ontology of every annotator in `registry`, generated from their descriptors
/// (never written by hand), as OWL in Turtle. Each annotator is a class under
/// cap:PerceptionAnnotator (or cap:HypothesisGenerator) with restrictions
///   cap:perceptualInputRequired some cap:<Name>View | cap:<Type>Annotation
///   cap:perceptualOutput        some cap:<Name>View | cap:<Type>Annotation
///   cap:outputDomain            value "<Type>:<value>"     (one per value of a closed domain)
///   cap:dependsOnCapability     value sk:depth | sk:color  (robots.ttl's capabilities)
/// and its doc as rdfs:comment. Loadable with LoadOntology() (OwlLoadOptions::generated_turtle)
/// beside kb/ontologies, and writable as a file for OWL editors.
/// Thread-safety: pure; safe to call concurrently.
std::string CapabilityOntologyTurtle(const Registry& registry);

/// The name under which the generated ontology is loaded and reported.
inline constexpr char kCapabilityOntologyName[] = "capabilities.ttl";

/// The class name of a view (`cloud` -> CloudView) and of an annotation type
/// (`Shape` -> ShapeAnnotation) in the capability ontology.
std::string ViewClassName(const std::string& view);
std::string AnnotationClassName(const std::string& type);

}  // namespace sherlock::kb
