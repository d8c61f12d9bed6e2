// sherlock-kb (`sherlock kb [FILE...] <question>`): inspects ontologies. Without files it reads
// kb/ontologies and the capability ontology generated from the registered annotators.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "annotators/register.h"
#include "kb/capabilities/capability_ontology.h"
#include "kb/knowledge_base.h"
#include "kb/ontology/owl_loader.h"
#include "kb/ontology/vocabulary.h"

namespace {

using namespace sherlock;
using namespace sherlock::kb;

constexpr char kQuestions[] =
    "questions:\n"
    "  classes                     every class\n"
    "  subclasses CLASS [--direct] the classes below CLASS\n"
    "  superclasses CLASS          the classes above CLASS\n"
    "  properties CLASS            its restrictions (own and inherited) and annotations\n"
    "  individuals                 every individual with its types\n"
    "  instance INDIVIDUAL CLASS   whether the individual is of the class\n"
    "  warnings                    what loading skipped\n"
    "  export-capabilities         the capability ontology of the annotators, as Turtle";

bool LooksLikeFile(const std::string& arg) {
  const std::string ext = std::filesystem::path(arg).extension().string();
  return ext == ".owl" || ext == ".ttl" || ext == ".rdf" || ext == ".xml";
}

std::string Describe(const Ontology& o, const Restriction& r) {
  std::string filler;
  if (r.filler_class) filler = o.Class(*r.filler_class).local_name;
  if (r.filler_individual) filler = o.Individual(*r.filler_individual).local_name;
  if (!r.literal.empty()) filler = "\"" + r.literal + "\"";
  return o.Property(r.property).local_name +
         (r.kind == Restriction::Kind::kSome ? " some " : " value ") + filler;
}

int Fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "sherlock kb: %s\n", message.c_str());
  return code;
}

int Answer(const Ontology& o, const std::vector<std::string>& q, bool direct) {
  const std::string& what = q[0];
  const auto need = [&](size_t n) { return q.size() == n + 1; };
  const auto print_classes = [&](const std::vector<ClassId>& ids) {
    for (ClassId id : ids) std::printf("%s\n", o.Class(id).local_name.c_str());
  };
  if (what == "classes" && need(0)) {
    for (ClassId c = 1; c < o.class_count(); ++c) {
      std::printf("%s  <%s>\n", o.Class(c).local_name.c_str(), o.Class(c).iri.c_str());
    }
    return 0;
  }
  if ((what == "subclasses" || what == "superclasses" || what == "properties") && need(1)) {
    auto cls = o.FindClass(q[1]);
    if (!cls.ok()) return Fail(cls.status().message());
    if (what == "subclasses") print_classes(o.SubClasses(*cls, direct));
    if (what == "superclasses") print_classes(o.SuperClasses(*cls, direct));
    if (what == "properties") {
      const ClassInfo& info = o.Class(*cls);
      std::printf("%s  <%s>\n", info.local_name.c_str(), info.iri.c_str());
      for (const auto& [property, value] : info.annotations) {
        const size_t cut = property.find_last_of("#/");
        std::printf("  %s: %s\n", property.substr(cut + 1).c_str(), value.c_str());
      }
      for (const Restriction& r : o.InheritedRestrictions(*cls)) {
        const bool own = r.declared_on == *cls;
        std::printf("  %s%s\n", Describe(o, r).c_str(),
                    own ? "" : ("  (from " + o.Class(r.declared_on).local_name + ")").c_str());
      }
    }
    return 0;
  }
  if (what == "individuals" && need(0)) {
    for (IndividualId i = 0; i < o.individual_count(); ++i) {
      std::string types;
      for (ClassId t : o.Individual(i).types) types += " " + o.Class(t).local_name;
      std::printf("%s:%s\n", o.Individual(i).local_name.c_str(), types.c_str());
    }
    return 0;
  }
  if (what == "instance" && need(2)) {
    auto individual = o.FindIndividual(q[1]);
    if (!individual.ok()) return Fail(individual.status().message());
    auto cls = o.FindClass(q[2]);
    if (!cls.ok()) return Fail(cls.status().message());
    const bool yes = o.IsInstanceOf(*individual, *cls);
    std::printf("%s: %s is %sa %s\n", yes ? "yes" : "no", q[1].c_str(), yes ? "" : "not ",
                o.Class(*cls).local_name.c_str());
    return yes ? 0 : 3;
  }
  if (what == "warnings" && need(0)) {
    for (const auto& w : o.warnings()) std::printf("%s\n", w.c_str());
    return 0;
  }
  return Fail("cannot answer '" + what + "' with " + std::to_string(q.size() - 1) +
                  " argument(s)\n" + kQuestions,
              2);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{std::string("Inspect ontologies: classes, hierarchy, restrictions, instances\n") +
               kQuestions};
  app.name("sherlock kb");
  std::vector<std::string> args;
  bool direct = false;
  app.add_option("args", args, "[FILE...] question [arguments]")->required();
  app.add_flag("--direct", direct, "only direct sub- or superclasses");
  CLI11_PARSE(app, argc, argv);

  std::vector<std::string> files, question;
  for (const auto& a : args) (question.empty() && LooksLikeFile(a) ? files : question).push_back(a);
  if (question.empty()) return Fail(std::string("no question\n") + kQuestions, 2);
  if (question[0] == "export-capabilities") {
    std::fputs(CapabilityOntologyTurtle(BuiltinRegistry()).c_str(), stdout);
    return 0;
  }
  Result<Ontology> ontology = Status(StatusCode::kInternal, "not loaded");
  if (files.empty()) {
    auto kb = KnowledgeBase::Load(&BuiltinRegistry());
    if (!kb.ok()) return Fail(kb.status().message());
    ontology = kb->ontology();
  } else {
    ontology = LoadOntology(files);
  }
  if (!ontology.ok()) return Fail(ontology.status().message());
  if (question[0] != "warnings") {
    for (const auto& w : ontology->warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
  }
  return Answer(*ontology, question, direct);
}
