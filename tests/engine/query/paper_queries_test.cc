// Every query of the paper parses, as typeset, to the meaning a robot programmer intends.

#include <gtest/gtest.h>

#include "engine/query/builder.h"
#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "tests/engine/query/examples.h"

namespace sherlock::query {
namespace {

using testing::PaperExamples;
using testing::ValidExample;

class PaperQueryTest : public ::testing::TestWithParam<ValidExample> {};

TEST_P(PaperQueryTest, ParsesToItsMeaning) {
  const Result<Query> query = Parse(GetParam().text);
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(*query, GetParam().expected);
}

TEST_P(PaperQueryTest, PrintsItsCanonicalForm) {
  const Result<Query> query = Parse(GetParam().text);
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(Print(*query), GetParam().canonical);
}

TEST_P(PaperQueryTest, CanonicalFormParsesBackToTheSameQuery) {
  const Result<Query> reparsed = Parse(GetParam().canonical);
  ASSERT_TRUE(reparsed.ok()) << reparsed.status();
  EXPECT_EQ(*reparsed, GetParam().expected);
  EXPECT_EQ(Print(*reparsed), GetParam().canonical);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperQueryTest, ::testing::ValuesIn(PaperExamples()),
                         [](const auto& test) { return test.param.name; });

// The same structure, read field by field, for the query with the most nesting and stray
// parentheses.
TEST(PaperQueryStructureTest, DrawerHandleReadsFieldByField) {
  const Result<Query> query =
      Parse("(detect ( an object ( (type 'Handle') (part-of (an object ( type 'Drawer')) ))))");
  ASSERT_TRUE(query.ok()) << query.status();
  ASSERT_EQ(query->verb(), Verb::kDetect);
  const Description& handle = std::get<DetectQuery>(query->body).description;
  EXPECT_EQ(handle.determiner, Determiner::kIndefinite);
  EXPECT_EQ(handle.type, "object");
  ASSERT_EQ(handle.attributes.size(), 2u);
  EXPECT_EQ(handle.attributes[0].name, "type");
  EXPECT_EQ(handle.attributes[0].value.As<String>().text, "Handle");
  EXPECT_EQ(handle.attributes[1].name, "part-of");
  const Description* drawer = handle.attributes[1].value.description();
  ASSERT_NE(drawer, nullptr);
  EXPECT_EQ(drawer->type, "object");
  ASSERT_NE(drawer->Find("type"), nullptr);
  EXPECT_EQ(drawer->Find("type")->value, build::Str("Drawer"));
}

TEST(PaperQueryStructureTest, TableTopLocationIsARelationInsideALocation) {
  const Result<Query> query = Parse(
      "(detect (an object (shape round) (color black) (location (a location ( on (a table "
      "(category table-top#3)))))))");
  ASSERT_TRUE(query.ok()) << query.status();
  const Description& object = std::get<DetectQuery>(query->body).description;
  const Description* location = object.Find("location")->value.description();
  ASSERT_NE(location, nullptr);
  EXPECT_EQ(location->type, "location");
  const auto& on = location->Find("location")->value.As<Relation>();
  EXPECT_EQ(on.kind, RelationKind::kOn);
  const Description* table = on.target->description();
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->type, "table");
  EXPECT_EQ(table->Find("category")->value, build::Sym("table-top#3"));
}

TEST(PaperQueryStructureTest, InspectWithStrayParenthesesAndCommas) {
  const Result<Query> query = Parse("(inspect (#uid :pose,:obj-part))");
  ASSERT_TRUE(query.ok()) << query.status();
  const auto& inspect = std::get<InspectQuery>(query->body);
  EXPECT_EQ(inspect.object_id, "uid");
  ASSERT_EQ(inspect.keywords.size(), 2u);
  EXPECT_EQ(inspect.keywords[0].name, "pose");
  EXPECT_EQ(inspect.keywords[1].name, "obj-part");
}

TEST(PaperQueryStructureTest, ScanCommandBelongsToTheTaskNotTheDescription) {
  const Result<Query> query =
      Parse("(scan (for object (detect ( an object ( (type 'Shelf') (command 'start') )))))");
  ASSERT_TRUE(query.ok()) << query.status();
  const auto& scan = std::get<TaskQuery>(query->body);
  EXPECT_EQ(scan.verb, Verb::kScan);
  EXPECT_EQ(scan.command, TaskCommand::kStart);
  ASSERT_TRUE(scan.target.has_value());
  EXPECT_EQ(scan.target->attributes.size(), 1u);
  EXPECT_EQ(scan.target->Find("command"), nullptr);
}

TEST(PaperQueryStructureTest, StopNamesTheTaskByTheSameDescription) {
  const Result<Query> start = Parse("(track (an object (type `Spatula`) command `start`))");
  const Result<Query> stop = Parse("(track (detect (an object (type 'Spatula'))) (command stop))");
  ASSERT_TRUE(start.ok() && stop.ok());
  const auto& started = std::get<TaskQuery>(start->body);
  const auto& stopped = std::get<TaskQuery>(stop->body);
  EXPECT_EQ(started.command, TaskCommand::kStart);
  EXPECT_EQ(stopped.command, TaskCommand::kStop);
  EXPECT_EQ(started.target, stopped.target);
}

TEST(PaperQueryStructureTest, CountPoseIsAListOfSymbols) {
  const Result<Query> query = Parse(
      "(count (object (detect ( an object ( (type 'ANXXXX') (pose (x y z qx qy qz qw)) "
      "(width 0.05) )))))");
  ASSERT_TRUE(query.ok()) << query.status();
  const auto& count = std::get<TaskQuery>(query->body);
  EXPECT_EQ(count.verb, Verb::kCount);
  EXPECT_EQ(count.command, TaskCommand::kNone);
  const List& pose = count.target->Find("pose")->value.As<List>();
  ASSERT_EQ(pose.items.size(), 7u);
  EXPECT_EQ(pose.items[6], build::Sym("qw"));
  const Number& width = count.target->Find("width")->value.As<Number>();
  EXPECT_EQ(width.value, 0.05);
  EXPECT_EQ(width.unit, "");
}

}  // namespace
}  // namespace sherlock::query
