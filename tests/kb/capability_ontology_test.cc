#include "kb/capabilities/capability_ontology.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "annotators/register.h"
#include "kb/knowledge_base.h"
#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

// The fillers of `cls`'s own restrictions on `property`: class local names, individuals' local
// names or literals.
std::set<std::string> Fillers(const Ontology& o, ClassId cls, const std::string& property) {
  std::set<std::string> out;
  for (const Restriction& r : o.Class(cls).restrictions) {
    if (o.Property(r.property).local_name != property) continue;
    if (r.filler_class) out.insert(o.Class(*r.filler_class).local_name);
    if (r.filler_individual) out.insert(o.Individual(*r.filler_individual).local_name);
    if (!r.literal.empty()) out.insert(r.literal);
  }
  return out;
}

TEST(CapabilityOntologyTest, LoadsWithTheProjectOntologiesWithoutWarnings) {
  auto kb = KnowledgeBase::Load(&BuiltinRegistry());
  ASSERT_TRUE(kb.ok()) << kb.status();
  EXPECT_THAT(kb->ontology().warnings(), ::testing::IsEmpty());
}

// Every registered annotator, present and future, appears with exactly what its descriptor says.
TEST(CapabilityOntologyTest, MirrorsEveryDescriptor) {
  auto kb = KnowledgeBase::Load(&BuiltinRegistry());
  ASSERT_TRUE(kb.ok()) << kb.status();
  const Ontology& o = kb->ontology();
  const ClassId annotator = *o.FindClass("PerceptionAnnotator");
  ASSERT_FALSE(BuiltinRegistry().Descriptors().empty());
  for (const AnnotatorDescriptor* d : BuiltinRegistry().Descriptors()) {
    SCOPED_TRACE(d->name);
    const auto cls = o.ClassByIri(std::string(iri::kCapabilities) + d->name);
    ASSERT_TRUE(cls.has_value());
    EXPECT_TRUE(o.IsSubClassOf(*cls, annotator));
    EXPECT_EQ(o.Class(*cls).Annotation(iri::kRdfsComment), d->doc);
    std::set<std::string> inputs, outputs, domain, capabilities;
    for (const auto& v : d->input_views) inputs.insert(ViewClassName(v));
    for (const auto& a : d->input_annotations) inputs.insert(AnnotationClassName(a));
    for (const auto& out : d->outputs) {
      outputs.insert(out.is_view ? ViewClassName(out.type) : AnnotationClassName(out.type));
      for (const auto& value : out.domain) domain.insert(out.type + ":" + value);
    }
    capabilities.insert(d->capabilities.begin(), d->capabilities.end());
    EXPECT_EQ(Fillers(o, *cls, "perceptualInputRequired"), inputs);
    EXPECT_EQ(Fillers(o, *cls, "perceptualOutput"), outputs);
    EXPECT_EQ(Fillers(o, *cls, "outputDomain"), domain);
    EXPECT_EQ(Fillers(o, *cls, "dependsOnCapability"), capabilities);
  }
}

TEST(CapabilityOntologyTest, NormalsNeedDepth) {
  auto kb = KnowledgeBase::Load(&BuiltinRegistry());
  ASSERT_TRUE(kb.ok()) << kb.status();
  const auto normals = kb->FindClass("OrganizedNormals");
  ASSERT_TRUE(normals.ok()) << normals.status();
  EXPECT_EQ(Fillers(kb->ontology(), *normals, "dependsOnCapability"),
            std::set<std::string>{"depth"});
  EXPECT_EQ(Fillers(kb->ontology(), *normals, "perceptualOutput"),
            std::set<std::string>{"NormalsView"});
}

TEST(CapabilityOntologyTest, ExportedFileLoadsOnItsOwn) {
  const std::string path = SHERLOCK_BINARY_DIR "/capabilities_export_test.ttl";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    const std::string text = CapabilityOntologyTurtle(BuiltinRegistry());
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  auto o = LoadOntology({path});
  ASSERT_TRUE(o.ok()) << o.status();
  EXPECT_THAT(o->warnings(), ::testing::IsEmpty());
  EXPECT_TRUE(o->FindClass("OrganizedClusters").ok());
}

TEST(CapabilityOntologyTest, NamesOfDataClasses) {
  EXPECT_EQ(ViewClassName("cloud"), "CloudView");
  EXPECT_EQ(ViewClassName("image_space_mask"), "ImageSpaceMaskView");
  EXPECT_EQ(AnnotationClassName("SemanticColor"), "SemanticColorAnnotation");
}

}  // namespace
}  // namespace sherlock::kb
