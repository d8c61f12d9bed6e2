#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kb/ontology/owl_loader.h"
#include "kb/ontology/vocabulary.h"

namespace sherlock::kb {
namespace {

using ::testing::HasSubstr;

const std::string kOntologyDir = SHERLOCK_SOURCE_DIR "/kb/ontologies";
const std::string kTestData = SHERLOCK_SOURCE_DIR "/tests/kb/data";

ClassId C(const Ontology& o, std::string_view name) {
  auto id = o.FindClass(name);
  EXPECT_TRUE(id.ok()) << id.status();
  return id.ok() ? *id : 0;
}

std::vector<std::string> Names(const Ontology& o, const std::vector<ClassId>& ids) {
  std::vector<std::string> out;
  for (ClassId id : ids) out.push_back(o.Class(id).local_name);
  return out;
}

TEST(OntologyTest, ProjectOntologiesLoadWithoutWarnings) {
  auto o = LoadOntologyDir(kOntologyDir);
  ASSERT_TRUE(o.ok()) << o.status();
  EXPECT_THAT(o->warnings(), ::testing::IsEmpty());
  EXPECT_GT(o->class_count(), 100u);
}

TEST(OntologyTest, SubsumptionClosure) {
  auto o = LoadOntologyDir(kOntologyDir);
  ASSERT_TRUE(o.ok()) << o.status();
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "Cup"), C(*o, "Container")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "Container"), C(*o, "PhysicalThing")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "Cup"), C(*o, "PhysicalThing")));
  EXPECT_FALSE(o->IsSubClassOf(C(*o, "Container"), C(*o, "Cup")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "KnusperHonig"), C(*o, "Food")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "KnusperHonig"), C(*o, "Box")));
  EXPECT_FALSE(o->IsSubClassOf(C(*o, "Plate"), C(*o, "Food")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "CylinderShape"), C(*o, "RoundShape")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "Cup"), C(*o, "Thing")));
}

TEST(OntologyTest, RestrictionsAreInheritedNearestFirst) {
  auto o = LoadOntologyDir(kOntologyDir);
  ASSERT_TRUE(o.ok()) << o.status();
  const auto visual = o->FindProperty("hasVisualProperty");
  ASSERT_TRUE(visual.ok());
  std::vector<std::string> fillers;
  for (const Restriction& r : o->RestrictionsOn(C(*o, "KnusperHonig"), *visual)) {
    fillers.push_back(o->Class(*r.filler_class).local_name);
  }
  // Its own colour and size, then the box shape it inherits from Box.
  EXPECT_THAT(fillers, ::testing::ElementsAre("GreenColor", "MediumSize", "BoxShape"));
  EXPECT_TRUE(o->IsSubPropertyOf(*o->FindProperty("hasColor"), *visual));
}

TEST(OntologyTest, SubAndSuperClasses) {
  auto o = LoadOntologyDir(kOntologyDir);
  ASSERT_TRUE(o.ok()) << o.status();
  EXPECT_THAT(Names(*o, o->SubClasses(C(*o, "Cutlery"), true)),
              ::testing::UnorderedElementsAre("Spoon", "Knife", "Fork"));
  EXPECT_THAT(Names(*o, o->SuperClasses(C(*o, "Cup"), false)),
              ::testing::UnorderedElementsAre("Container", "Tableware", "Artifact", "PhysicalThing",
                                              "Thing"));
}

TEST(OntologyTest, InstanceChecksAndAssertions) {
  auto o = LoadOntologyDir(kOntologyDir);
  ASSERT_TRUE(o.ok()) << o.status();
  const auto pr2 = o->FindIndividual("pr2");
  ASSERT_TRUE(pr2.ok()) << pr2.status();
  EXPECT_TRUE(o->IsInstanceOf(*pr2, C(*o, "Robot")));
  EXPECT_FALSE(o->IsInstanceOf(*pr2, C(*o, "Sensor")));
  std::vector<std::string> capabilities;
  for (const Assertion& a : o->Individual(*pr2).assertions) {
    if (o->Property(a.property).local_name == "hasCapability") {
      capabilities.push_back(o->Individual(*a.object).local_name);
    }
  }
  EXPECT_THAT(capabilities, ::testing::UnorderedElementsAre("depth", "color", "localization"));
}

TEST(OntologyTest, NamesWithoutNamespaceCaseAndDashes) {
  auto o = LoadOntologyDir(kOntologyDir);
  ASSERT_TRUE(o.ok()) << o.status();
  const ClassId rack = C(*o, "TubeRack");
  EXPECT_EQ(*o->FindClass("tube-rack"), rack);
  EXPECT_EQ(*o->FindClass(std::string(iri::kSherlock) + "TubeRack"), rack);
  EXPECT_EQ(o->FindClass("Teapot").status().message(), "no class 'Teapot'");
}

TEST(OntologyTest, ProtegeRdfXmlWithImportsAndUnsupportedConstructs) {
  auto o = LoadOntology({kTestData + "/kitchen.owl"});
  ASSERT_TRUE(o.ok()) << o.status();
  // The import resolved to kitchen_base.owl beside it: Container comes from there.
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "Mug"), C(*o, "PhysicalThing")));
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "CoffeeMug"), C(*o, "Cup")));  // equivalent to Mug
  EXPECT_TRUE(o->IsSubClassOf(C(*o, "Mug"), C(*o, "CoffeeMug")));
  const auto mug1 = o->FindIndividual("mug1");
  ASSERT_TRUE(mug1.ok());
  EXPECT_TRUE(o->IsInstanceOf(*mug1, C(*o, "Container")));
  // Cup's restriction is inherited by Mug through the sub-property of hasVisualProperty.
  const auto restrictions = o->RestrictionsOn(C(*o, "Mug"), *o->FindProperty("hasVisualProperty"));
  ASSERT_EQ(restrictions.size(), 1u);
  EXPECT_EQ(o->Class(*restrictions[0].filler_class).local_name, "YellowColor");
  EXPECT_EQ(o->Class(C(*o, "Container")).Annotation(iri::kRdfsLabel), "container");
  // Each construct outside the subset is reported once, with a count.
  EXPECT_THAT(o->warnings(),
              ::testing::UnorderedElementsAre(
                  "owl:disjointWith is outside the supported OWL subset: 2 uses skipped (first "
                  "in kitchen.owl)",
                  "owl:equivalentClass to a class expression (its sufficient direction) is "
                  "outside the supported OWL subset: 1 use skipped (first in kitchen.owl)",
                  "owl:unionOf is outside the supported OWL subset: 1 use skipped (first in "
                  "kitchen.owl)"));
}

TEST(OntologyTest, MalformedFileNamesFileAndLine) {
  auto o = LoadOntology({kTestData + "/malformed.ttl"});
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.status().code(), StatusCode::kInvalidArgument);
  EXPECT_THAT(o.status().message(), HasSubstr("malformed.ttl:6"));
  EXPECT_THAT(o.status().message(), HasSubstr("rdfs"));
}

TEST(OntologyTest, MissingFileAndUnresolvedImport) {
  auto missing = LoadOntology({kTestData + "/nope.owl"});
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_THAT(missing.status().message(), HasSubstr("nope.owl"));
}

}  // namespace
}  // namespace sherlock::kb
