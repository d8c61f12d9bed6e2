// The grammar of docs/query-language.md beyond the paper's queries.

#include <gtest/gtest.h>

#include "engine/query/builder.h"
#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "tests/engine/query/examples.h"

namespace sherlock::query {
namespace {

using testing::GrammarExamples;
using testing::ValidExample;

class GrammarTest : public ::testing::TestWithParam<ValidExample> {};

TEST_P(GrammarTest, ParsesToItsMeaning) {
  const Result<Query> query = Parse(GetParam().text);
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(*query, GetParam().expected);
}

TEST_P(GrammarTest, PrintsItsCanonicalForm) {
  const Result<Query> query = Parse(GetParam().text);
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(Print(*query), GetParam().canonical);
}

TEST_P(GrammarTest, CanonicalFormParsesBackToTheSameQuery) {
  const Result<Query> reparsed = Parse(GetParam().canonical);
  ASSERT_TRUE(reparsed.ok()) << reparsed.status();
  EXPECT_EQ(*reparsed, GetParam().expected);
  EXPECT_EQ(Print(*reparsed), GetParam().canonical);
}

INSTANTIATE_TEST_SUITE_P(Grammar, GrammarTest, ::testing::ValuesIn(GrammarExamples()),
                         [](const auto& test) { return test.param.name; });

TEST(GrammarPositionTest, AttributesAndDescriptionsKnowWhereTheyStart) {
  // Columns count code points: 'ü' is two bytes and one column.
  const Result<Query> query = Parse("(detect (a cup (label 'Müsli')\n  (part-of (a tray))))");
  ASSERT_TRUE(query.ok()) << query.status();
  const Description& cup = std::get<DetectQuery>(query->body).description;
  EXPECT_EQ(cup.position.line, 1);
  EXPECT_EQ(cup.position.column, 9);
  EXPECT_EQ(cup.attributes[0].position.line, 1);
  EXPECT_EQ(cup.attributes[0].position.column, 17);
  EXPECT_EQ(cup.attributes[1].position.line, 2);
  EXPECT_EQ(cup.attributes[1].position.column, 4);
  const Description* tray = cup.attributes[1].value.description();
  ASSERT_NE(tray, nullptr);
  EXPECT_EQ(tray->position.line, 2);
  EXPECT_EQ(tray->position.column, 12);
}

TEST(GrammarPositionTest, InspectKeywordsKnowWhereTheyStart) {
  const Result<Query> query = Parse("(inspect #o :pose,:shape)");
  ASSERT_TRUE(query.ok()) << query.status();
  const auto& keywords = std::get<InspectQuery>(query->body).keywords;
  EXPECT_EQ(keywords[0].position.column, 13);
  EXPECT_EQ(keywords[1].position.column, 19);
}

TEST(GrammarPositionTest, EqualityIgnoresPositions) {
  const Result<Query> a = Parse("(detect (a cup (color red)))");
  const Result<Query> b = Parse("(detect\n\n     (a cup\n (color red)))");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(*a, *b);
}

TEST(GrammarTest, DifferentQueriesAreNotEqual) {
  const auto parse = [](std::string_view text) { return std::move(Parse(text)).value(); };
  const Query base = parse("(detect (a cup (color red)))");
  EXPECT_NE(base, parse("(detect (the cup (color red)))"));
  EXPECT_NE(base, parse("(detect (a mug (color red)))"));
  EXPECT_NE(base, parse("(detect (a cup (colour red)))"));
  EXPECT_NE(base, parse("(detect (a cup (color 'red')))"));  // a string is not a symbol
  EXPECT_NE(base, parse("(detect (a cup (not (color red))))"));
  EXPECT_NE(base, parse("(detect (a cup (color red) (color red)))"));
  EXPECT_NE(base, parse("(track (a cup (color red)))"));
  EXPECT_NE(parse("(detect (a cup (width 5cm)))"), parse("(detect (a cup (width 5mm)))"));
  EXPECT_NE(parse("(detect (a cup (width 5cm)))"), parse("(detect (a cup (width 0.05m)))"));
  EXPECT_NE(parse("(scan (a cup) (command start))"), parse("(scan (a cup) (command stop))"));
}

TEST(GrammarTest, ValueAccessors) {
  const Value description = build::A("cup");
  EXPECT_TRUE(description.Is<Box<Description>>());
  ASSERT_NE(description.description(), nullptr);
  EXPECT_EQ(description.description()->type, "cup");
  const Value symbol = build::Sym("red");
  EXPECT_TRUE(symbol.Is<Symbol>());
  EXPECT_FALSE(symbol.Is<String>());
  EXPECT_EQ(symbol.description(), nullptr);
  EXPECT_EQ(symbol.As<Symbol>().name, "red");
}

TEST(GrammarTest, FindSkipsNegatedAttributes) {
  const Description cup = build::A("cup", {build::Not(build::Attr("color", build::Sym("red"))),
                                           build::Attr("color", build::Sym("blue"))});
  ASSERT_NE(cup.Find("color"), nullptr);
  EXPECT_EQ(cup.Find("color")->value, build::Sym("blue"));
  EXPECT_EQ(cup.Find("shape"), nullptr);
}

TEST(GrammarTest, BoxCopiesDeeply) {
  Value original = build::A("cup", {build::Attr("color", build::Sym("red"))});
  Value copy = original;
  EXPECT_EQ(copy, original);
  std::get<Box<Description>>(copy.node)->type = "mug";
  EXPECT_NE(copy, original);
  EXPECT_EQ(original.description()->type, "cup");
}

TEST(GrammarTest, VerbOfEachQuery) {
  EXPECT_EQ(Parse("(detect (a cup))")->verb(), Verb::kDetect);
  EXPECT_EQ(Parse("(inspect #c :pose)")->verb(), Verb::kInspect);
  EXPECT_EQ(Parse("(track (a cup))")->verb(), Verb::kTrack);
  EXPECT_EQ(Parse("(scan (a cup))")->verb(), Verb::kScan);
  EXPECT_EQ(Parse("(count (a cup))")->verb(), Verb::kCount);
}

}  // namespace
}  // namespace sherlock::query
