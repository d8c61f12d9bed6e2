#pragma once

// IRIs of the RDF, RDFS, OWL and XSD vocabularies, and of Sherlock's own ontologies.

namespace sherlock::kb::iri {

inline constexpr char kRdf[] = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
inline constexpr char kRdfs[] = "http://www.w3.org/2000/01/rdf-schema#";
inline constexpr char kOwl[] = "http://www.w3.org/2002/07/owl#";
inline constexpr char kXsd[] = "http://www.w3.org/2001/XMLSchema#";

inline constexpr char kRdfType[] = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
inline constexpr char kRdfFirst[] = "http://www.w3.org/1999/02/22-rdf-syntax-ns#first";
inline constexpr char kRdfRest[] = "http://www.w3.org/1999/02/22-rdf-syntax-ns#rest";
inline constexpr char kRdfNil[] = "http://www.w3.org/1999/02/22-rdf-syntax-ns#nil";
inline constexpr char kRdfProperty[] = "http://www.w3.org/1999/02/22-rdf-syntax-ns#Property";
inline constexpr char kRdfsClass[] = "http://www.w3.org/2000/01/rdf-schema#Class";
inline constexpr char kRdfsSubClassOf[] = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
inline constexpr char kRdfsSubPropertyOf[] = "http://www.w3.org/2000/01/rdf-schema#subPropertyOf";
inline constexpr char kRdfsLabel[] = "http://www.w3.org/2000/01/rdf-schema#label";
inline constexpr char kRdfsComment[] = "http://www.w3.org/2000/01/rdf-schema#comment";
inline constexpr char kRdfsDomain[] = "http://www.w3.org/2000/01/rdf-schema#domain";
inline constexpr char kRdfsRange[] = "http://www.w3.org/2000/01/rdf-schema#range";
inline constexpr char kOwlClass[] = "http://www.w3.org/2002/07/owl#Class";
inline constexpr char kOwlThing[] = "http://www.w3.org/2002/07/owl#Thing";
inline constexpr char kOwlOntology[] = "http://www.w3.org/2002/07/owl#Ontology";
inline constexpr char kOwlImports[] = "http://www.w3.org/2002/07/owl#imports";
inline constexpr char kOwlEquivalentClass[] = "http://www.w3.org/2002/07/owl#equivalentClass";
inline constexpr char kOwlRestriction[] = "http://www.w3.org/2002/07/owl#Restriction";
inline constexpr char kOwlOnProperty[] = "http://www.w3.org/2002/07/owl#onProperty";
inline constexpr char kOwlSomeValuesFrom[] = "http://www.w3.org/2002/07/owl#someValuesFrom";
inline constexpr char kOwlHasValue[] = "http://www.w3.org/2002/07/owl#hasValue";
inline constexpr char kOwlIntersectionOf[] = "http://www.w3.org/2002/07/owl#intersectionOf";
inline constexpr char kOwlObjectProperty[] = "http://www.w3.org/2002/07/owl#ObjectProperty";
inline constexpr char kOwlDatatypeProperty[] = "http://www.w3.org/2002/07/owl#DatatypeProperty";
inline constexpr char kOwlAnnotationProperty[] = "http://www.w3.org/2002/07/owl#AnnotationProperty";
inline constexpr char kOwlTransitiveProperty[] = "http://www.w3.org/2002/07/owl#TransitiveProperty";
inline constexpr char kOwlFunctionalProperty[] = "http://www.w3.org/2002/07/owl#FunctionalProperty";
inline constexpr char kOwlInverseOf[] = "http://www.w3.org/2002/07/owl#inverseOf";
inline constexpr char kOwlNamedIndividual[] = "http://www.w3.org/2002/07/owl#NamedIndividual";
inline constexpr char kOwlVersionInfo[] = "http://www.w3.org/2002/07/owl#versionInfo";

/// Sherlock's namespaces. `kSherlock` holds the properties the planner and matcher read.
inline constexpr char kSherlock[] = "http://sherlock-perception.org/kb/sherlock.owl#";
inline constexpr char kCapabilities[] = "http://sherlock-perception.org/kb/capabilities.owl#";

}  // namespace sherlock::kb::iri
