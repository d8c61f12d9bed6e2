#include "engine/query/attribute_registry.h"

#include <gtest/gtest.h>

#include "engine/query/parser.h"

namespace sherlock::query {
namespace {

TEST(AttributeRegistryTest, BuiltinsAreThePapersAttributes) {
  const AttributeRegistry registry = AttributeRegistry::WithBuiltins();
  for (std::string_view name :
       {"shape", "color", "size", "type", "class", "location", "pose", "cad-model", "obj-part",
        "part-of", "category", "width", "volume", "capacity", "contains", "grasp-points"}) {
    EXPECT_TRUE(registry.Knows(name)) << name;
    EXPECT_EQ(registry.DeclaredBy(name), "query-language");
  }
  EXPECT_EQ(registry.Names().size(), 16u);
  EXPECT_FALSE(registry.Knows("colour"));
  EXPECT_EQ(registry.DeclaredBy("colour"), "");
}

TEST(AttributeRegistryTest, AnnotatorsAndTheKnowledgeBaseDeclareMore) {
  AttributeRegistry registry;
  EXPECT_FALSE(registry.Knows("temperature"));
  registry.Declare("temperature", "ThermalAnnotator");
  registry.Declare("temperature", "KnowledgeBase");
  EXPECT_TRUE(registry.Knows("temperature"));
  EXPECT_EQ(registry.DeclaredBy("temperature"), "ThermalAnnotator");
  registry.Declare("graspable", "KnowledgeBase");
  EXPECT_EQ(registry.Names(), (std::vector<std::string>{"graspable", "temperature"}));
}

TEST(AttributeRegistryTest, PaperQueriesUseOnlyKnownAttributes) {
  const AttributeRegistry registry = AttributeRegistry::WithBuiltins();
  for (std::string_view text : {
           "(detect (an object (shape round) (color black) (location (a location ( on (a table "
           "(category table-top#3)))))))",
           "(detect ( an object ( (type 'Handle') (part-of (an object ( type 'Drawer')) ))))",
           "(inspect #obj_id :pose :grasp-points)",
           "(count (object (detect ( an object ( (type 'ANXXXX') (pose (x y z qx qy qz qw)) "
           "(width 0.05) )))))",
           "(track (query-id 3) (command stop))",
       }) {
    const Result<Query> query = Parse(text);
    ASSERT_TRUE(query.ok()) << query.status();
    EXPECT_TRUE(CheckAttributes(*query, registry).ok()) << text;
  }
}

TEST(AttributeRegistryTest, UnknownAttributeIsAnErrorAtItsPosition) {
  const AttributeRegistry registry = AttributeRegistry::WithBuiltins();
  const Result<Query> query =
      Parse("(detect (a cup (color red)\n (location on (a tray (colour blue)))))");
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(CheckAttributes(*query, registry).message(),
            "line 2, column 24: found the attribute 'colour', expected an attribute that an "
            "annotator or the knowledge base declares");
}

TEST(AttributeRegistryTest, UnknownAttributeInAListOrTaskTarget) {
  const AttributeRegistry registry = AttributeRegistry::WithBuiltins();
  const Result<Query> listed = Parse("(detect (a tray (contains ((a cup) (a fork (tines 4))))))");
  ASSERT_TRUE(listed.ok());
  EXPECT_EQ(CheckAttributes(*listed, registry).message(),
            "line 1, column 45: found the attribute 'tines', expected an attribute that an "
            "annotator or the knowledge base declares");
  const Result<Query> task = Parse("(track (a cup (handle left)) (command start))");
  ASSERT_TRUE(task.ok());
  EXPECT_EQ(CheckAttributes(*task, registry).message(),
            "line 1, column 16: found the attribute 'handle', expected an attribute that an "
            "annotator or the knowledge base declares");
}

TEST(AttributeRegistryTest, UnknownInspectKeywordIsAnError) {
  const AttributeRegistry registry = AttributeRegistry::WithBuiltins();
  const Result<Query> query = Parse("(inspect #o :pose :dirtiness)");
  ASSERT_TRUE(query.ok());
  EXPECT_EQ(CheckAttributes(*query, registry).message(),
            "line 1, column 19: found the keyword ':dirtiness', expected an attribute that an "
            "annotator or the knowledge base declares");
}

}  // namespace
}  // namespace sherlock::query
