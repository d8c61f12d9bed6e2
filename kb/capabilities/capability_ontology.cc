#include "kb/capabilities/capability_ontology.h"

#include <cctype>
#include <set>
#include <sstream>

#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

// A Turtle string literal with quotes, backslashes and line breaks escaped.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A local name safe in Turtle's prefixed names: letters, digits and underscores.
std::string Safe(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

std::string DataClass(const OutputSpec& output) {
  return output.is_view ? ViewClassName(output.type) : AnnotationClassName(output.type);
}

void Restriction(std::ostringstream& out, const std::string& property, const std::string& kind,
                 const std::string& filler) {
  out << " ;\n    rdfs:subClassOf [ a owl:Restriction ; owl:onProperty cap:" << property
      << " ; owl:" << kind << " " << filler << " ]";
}

}  // namespace

std::string ViewClassName(const std::string& view) {
  std::string out;
  bool upper = true;
  for (char c : view) {
    if (!std::isalnum(static_cast<unsigned char>(c))) {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out + "View";
}

std::string AnnotationClassName(const std::string& type) { return Safe(type) + "Annotation"; }

std::string CapabilityOntologyTurtle(const Registry& registry) {
  std::ostringstream out;
  out << "# Generated from the annotator descriptors by Sherlock (kb/capabilities); do not edit.\n"
      << "@prefix cap:  <" << iri::kCapabilities << "> .\n"
      << "@prefix sk:   <" << iri::kSherlock << "> .\n"
      << "@prefix owl:  <" << iri::kOwl << "> .\n"
      << "@prefix rdfs: <" << iri::kRdfs << "> .\n\n"
      << "<http://sherlock-perception.org/kb/capabilities.owl> a owl:Ontology .\n\n"
      << "cap:perceptualInputRequired a owl:ObjectProperty .\n"
      << "cap:perceptualOutput a owl:ObjectProperty .\n"
      << "cap:outputDomain a owl:DatatypeProperty .\n"
      << "cap:dependsOnCapability a owl:ObjectProperty .\n"
      << "cap:estimatedCostMs a owl:AnnotationProperty .\n"
      << "cap:PerceptionAnnotator a owl:Class .\n"
      << "cap:HypothesisGenerator a owl:Class ; rdfs:subClassOf cap:PerceptionAnnotator .\n"
      << "cap:PerceptualData a owl:Class .\n"
      << "cap:View a owl:Class ; rdfs:subClassOf cap:PerceptualData .\n"
      << "cap:Annotation a owl:Class ; rdfs:subClassOf cap:PerceptualData .\n";
  if (registry.Descriptors().empty()) return out.str();

  std::set<std::string> views, annotations;
  for (const AnnotatorDescriptor* d : registry.Descriptors()) {
    for (const auto& v : d->input_views) views.insert(v);
    for (const auto& a : d->input_annotations) annotations.insert(a);
    for (const auto& o : d->outputs) (o.is_view ? views : annotations).insert(o.type);
  }
  out << "\n";
  for (const auto& v : views) {
    out << "cap:" << ViewClassName(v) << " a owl:Class ; rdfs:subClassOf cap:View ; rdfs:label "
        << Quoted(v) << " .\n";
  }
  for (const auto& a : annotations) {
    out << "cap:" << AnnotationClassName(a)
        << " a owl:Class ; rdfs:subClassOf cap:Annotation ; rdfs:label " << Quoted(a) << " .\n";
  }
  for (const AnnotatorDescriptor* d : registry.Descriptors()) {
    const bool generator = d->kind != AnnotatorKind::kAnnotator;
    out << "\ncap:" << Safe(d->name) << " a owl:Class ;\n    rdfs:subClassOf cap:"
        << (generator ? "HypothesisGenerator" : "PerceptionAnnotator") << " ;\n    rdfs:label "
        << Quoted(d->name) << " ;\n    rdfs:comment " << Quoted(d->doc)
        << " ;\n    cap:estimatedCostMs " << Quoted(std::to_string(d->cost_ms));
    for (const auto& v : d->input_views) {
      Restriction(out, "perceptualInputRequired", "someValuesFrom", "cap:" + ViewClassName(v));
    }
    for (const auto& a : d->input_annotations) {
      Restriction(out, "perceptualInputRequired", "someValuesFrom",
                  "cap:" + AnnotationClassName(a));
    }
    for (const auto& o : d->outputs) {
      Restriction(out, "perceptualOutput", "someValuesFrom", "cap:" + DataClass(o));
      for (const auto& value : o.domain) {
        Restriction(out, "outputDomain", "hasValue", Quoted(o.type + ":" + value));
      }
    }
    for (const auto& c : d->capabilities) {
      Restriction(out, "dependsOnCapability", "hasValue", "sk:" + Safe(c));
    }
    out << " .\n";
  }
  return out.str();
}

}  // namespace sherlock::kb
