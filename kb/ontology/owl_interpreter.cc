#include "kb/ontology/owl_interpreter.h"

#include <filesystem>
#include <map>
#include <set>
#include <string_view>
#include <unordered_map>

#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

bool IsReserved(std::string_view iri) {
  return StartsWith(iri, iri::kRdf) || StartsWith(iri, iri::kRdfs) || StartsWith(iri, iri::kOwl) ||
         StartsWith(iri, iri::kXsd);
}

std::string Short(std::string_view iri) {
  for (auto [ns, prefix] : {std::pair{iri::kRdf, "rdf:"}, std::pair{iri::kRdfs, "rdfs:"},
                            std::pair{iri::kOwl, "owl:"}, std::pair{iri::kXsd, "xsd:"}}) {
    if (StartsWith(iri, ns)) return prefix + std::string(iri.substr(std::string_view(ns).size()));
  }
  return std::string(iri);
}

std::string Key(const RdfTerm& term) { return (term.is_blank() ? "_:" : "") + term.value; }

// Reads the triples of all documents, remembering where each construct outside the subset was
// first seen so that it is reported once with a count.
class Interpreter {
 public:
  Interpreter(const std::vector<RdfDocument>& documents, Ontology& ontology)
      : documents_(documents), ontology_(ontology) {
    for (size_t d = 0; d < documents.size(); ++d) {
      for (const RdfTriple& t : documents[d].triples) {
        by_subject_[Key(t.subject)].push_back(&t);
        file_of_[&t] = d;
      }
      for (const auto& [prefix, ns] : documents[d].prefixes) ontology_.AddPrefix(prefix, ns);
    }
  }

  void Run() {
    ForEachTriple([&](const RdfTriple& t) { Declare(t); });
    ForEachTriple([&](const RdfTriple& t) { Type(t); });
    ForEachTriple([&](const RdfTriple& t) { Axiom(t); });
    for (const auto& [construct, seen] : skipped_) {
      ontology_.AddWarning(
          construct + " is outside the supported OWL subset: " + std::to_string(seen.count) +
          (seen.count == 1 ? " use" : " uses") + " skipped (first in " + seen.file + ")");
    }
  }

 private:
  struct Seen {
    int count = 0;
    std::string file;
  };

  template <typename F>
  void ForEachTriple(F&& f) {
    for (const RdfDocument& d : documents_) {
      for (const RdfTriple& t : d.triples) f(t);
    }
  }

  void Skip(const std::string& construct, const RdfTriple& t) {
    Seen& seen = skipped_[construct];
    if (seen.count++ == 0) {
      seen.file = std::filesystem::path(documents_[file_of_[&t]].path).filename().string();
    }
  }

  const RdfTriple* Find(const RdfTerm& subject, std::string_view predicate) const {
    const auto it = by_subject_.find(Key(subject));
    if (it == by_subject_.end()) return nullptr;
    for (const RdfTriple* t : it->second) {
      if (t->predicate == predicate) return t;
    }
    return nullptr;
  }

  bool IsIndividual(const RdfTerm& term) const {
    return term.is_iri() && individuals_.count(term.value) != 0;
  }

  // Pass 1: named classes, properties and declared individuals.
  void Declare(const RdfTriple& t) {
    const std::string& p = t.predicate;
    if (p == iri::kRdfType && t.subject.is_iri() && t.object.is_iri()) {
      const std::string& type = t.object.value;
      const std::string& s = t.subject.value;
      if (type == iri::kOwlClass || type == iri::kRdfsClass) {
        ontology_.AddClass(s);
      } else if (type == iri::kOwlObjectProperty || type == iri::kOwlTransitiveProperty) {
        ontology_.AddProperty(s, PropertyKind::kObject);
      } else if (type == iri::kOwlDatatypeProperty) {
        ontology_.AddProperty(s, PropertyKind::kData);
      } else if (type == iri::kOwlAnnotationProperty) {
        ontology_.AddProperty(s, PropertyKind::kAnnotation);
        annotation_properties_.insert(s);
      } else if (type == iri::kRdfProperty || type == iri::kOwlFunctionalProperty) {
        ontology_.AddProperty(s, PropertyKind::kUnknown);
      } else if (type == iri::kOwlNamedIndividual) {
        ontology_.AddIndividual(s);
        individuals_.insert(s);
      }
    } else if (p == iri::kRdfsSubClassOf || p == iri::kOwlEquivalentClass) {
      if (t.subject.is_iri()) ontology_.AddClass(t.subject.value);
      if (t.object.is_iri()) ontology_.AddClass(t.object.value);
    } else if (p == iri::kRdfsSubPropertyOf && t.subject.is_iri() && t.object.is_iri()) {
      ontology_.AddProperty(t.subject.value, PropertyKind::kUnknown);
      ontology_.AddProperty(t.object.value, PropertyKind::kUnknown);
    }
  }

  // Pass 2: the types of individuals (rdf:type of a class that is not OWL vocabulary).
  void Type(const RdfTriple& t) {
    if (t.predicate != iri::kRdfType || !t.object.is_iri()) return;
    const std::string& type = t.object.value;
    if (IsReserved(type)) {
      static const std::set<std::string, std::less<>> kUnderstood = {
          iri::kOwlClass,
          iri::kRdfsClass,
          iri::kOwlObjectProperty,
          iri::kOwlTransitiveProperty,
          iri::kOwlDatatypeProperty,
          iri::kOwlAnnotationProperty,
          iri::kRdfProperty,
          iri::kOwlFunctionalProperty,
          iri::kOwlNamedIndividual,
          iri::kOwlOntology,
          iri::kOwlRestriction,
          std::string(iri::kRdf) + "List"};
      if (kUnderstood.count(type) == 0) Skip(Short(type), t);
      return;
    }
    if (!t.subject.is_iri()) return;
    const IndividualId individual = ontology_.AddIndividual(t.subject.value);
    individuals_.insert(t.subject.value);
    ontology_.AddType(individual, ontology_.AddClass(type));
  }

  // Pass 3: everything else.
  void Axiom(const RdfTriple& t) {
    const std::string& p = t.predicate;
    if (p == iri::kRdfType) return;
    if (t.subject.is_blank()) return;  // parts of class expressions, read through Expression()
    if (p == iri::kRdfsSubClassOf || p == iri::kOwlEquivalentClass) {
      const ClassId sub = ontology_.AddClass(t.subject.value);
      if (t.object.is_iri()) {
        const ClassId super = ontology_.AddClass(t.object.value);
        ontology_.AddSubClassOf(sub, super);
        if (p == iri::kOwlEquivalentClass) ontology_.AddSubClassOf(super, sub);
      } else if (t.object.is_blank()) {
        if (p == iri::kOwlEquivalentClass) {
          Skip("owl:equivalentClass to a class expression (its sufficient direction)", t);
        }
        Expression(sub, t.object, t);
      }
      return;
    }
    if (p == iri::kRdfsSubPropertyOf) {
      if (t.object.is_iri()) {
        ontology_.AddSubPropertyOf(ontology_.AddProperty(t.subject.value, PropertyKind::kUnknown),
                                   ontology_.AddProperty(t.object.value, PropertyKind::kUnknown));
      }
      return;
    }
    static const std::set<std::string, std::less<>> kIgnored = {
        iri::kRdfsDomain,
        iri::kRdfsRange,
        iri::kOwlInverseOf,
        iri::kOwlImports,
        iri::kOwlVersionInfo,
        std::string(iri::kRdfs) + "seeAlso",
        std::string(iri::kRdfs) + "isDefinedBy",
        std::string(iri::kOwl) + "versionIRI"};
    if (kIgnored.count(p) != 0) return;
    if (t.object.is_literal() &&
        (annotation_properties_.count(p) != 0 || IsReserved(p) || !IsIndividual(t.subject))) {
      ontology_.AddAnnotation(t.subject.value, p, t.object.value);
      return;
    }
    if (IsReserved(p)) {
      Skip(Short(p), t);
      return;
    }
    if (IsIndividual(t.subject)) {
      Assertion assertion;
      assertion.property = ontology_.AddProperty(
          p, t.object.is_literal() ? PropertyKind::kData : PropertyKind::kObject);
      if (t.object.is_literal()) {
        assertion.literal = t.object.value;
        assertion.datatype = t.object.datatype;
      } else if (t.object.is_iri()) {
        assertion.object = ontology_.AddIndividual(t.object.value);
      } else {
        Skip("an assertion whose object is a blank node", t);
        return;
      }
      ontology_.AddAssertion(ontology_.FindIndividual(t.subject.value).value(), assertion);
      return;
    }
    if (annotation_properties_.count(p) != 0) return;  // IRI-valued annotations: not needed
    Skip("a property assertion on a class or property (punning)", t);
  }

  // Adds to `on` the necessary conditions of the class expression `node`.
  void Expression(ClassId on, const RdfTerm& node, const RdfTriple& origin) {
    if (const RdfTriple* list = Find(node, iri::kOwlIntersectionOf)) {
      RdfTerm cell = list->object;
      for (int guard = 0; cell.is_blank() && guard < 10000; ++guard) {
        const RdfTriple* first = Find(cell, iri::kRdfFirst);
        const RdfTriple* rest = Find(cell, iri::kRdfRest);
        if (first == nullptr) break;
        if (first->object.is_iri()) {
          ontology_.AddSubClassOf(on, ontology_.AddClass(first->object.value));
        } else if (first->object.is_blank()) {
          Expression(on, first->object, origin);
        }
        if (rest == nullptr) break;
        cell = rest->object;
      }
      return;
    }
    const RdfTriple* on_property = Find(node, iri::kOwlOnProperty);
    if (on_property == nullptr || !on_property->object.is_iri()) {
      for (const char* kind : {"unionOf", "complementOf", "oneOf"}) {
        if (Find(node, std::string(iri::kOwl) + kind) != nullptr) {
          Skip(std::string("owl:") + kind, origin);
          return;
        }
      }
      Skip("a class expression without owl:onProperty", origin);
      return;
    }
    Restriction r;
    if (const RdfTriple* some = Find(node, iri::kOwlSomeValuesFrom)) {
      if (!some->object.is_iri()) {
        Skip("owl:someValuesFrom a class expression", origin);
        return;
      }
      r.kind = Restriction::Kind::kSome;
      r.property = ontology_.AddProperty(on_property->object.value, PropertyKind::kUnknown);
      r.filler_class = ontology_.AddClass(some->object.value);
    } else if (const RdfTriple* value = Find(node, iri::kOwlHasValue)) {
      r.kind = Restriction::Kind::kValue;
      r.property = ontology_.AddProperty(on_property->object.value, PropertyKind::kUnknown);
      if (value->object.is_iri()) {
        r.filler_individual = ontology_.AddIndividual(value->object.value);
        individuals_.insert(value->object.value);
      } else {
        r.literal = value->object.value;
      }
    } else {
      const auto it = by_subject_.find(Key(node));
      std::string kind = "a restriction";
      for (const RdfTriple* t : it->second) {
        if (t->predicate != iri::kOwlOnProperty && t->predicate != iri::kRdfType) {
          kind = "a restriction with " + Short(t->predicate);
        }
      }
      Skip(kind, origin);
      return;
    }
    ontology_.AddRestriction(on, r);
  }

  const std::vector<RdfDocument>& documents_;
  Ontology& ontology_;
  std::unordered_map<std::string, std::vector<const RdfTriple*>> by_subject_;
  std::unordered_map<const RdfTriple*, size_t> file_of_;
  std::set<std::string> individuals_;
  std::set<std::string> annotation_properties_;
  std::map<std::string, Seen> skipped_;
};

}  // namespace

void InterpretOwl(const std::vector<RdfDocument>& documents, Ontology& ontology) {
  Interpreter(documents, ontology).Run();
}

}  // namespace sherlock::kb
