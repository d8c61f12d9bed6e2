// Every error names line, column, what was found and what was expected, in these exact words.

#include <gtest/gtest.h>

#include "engine/query/parser.h"
#include "engine/query/syntax_error.h"
#include "tests/engine/query/examples.h"

namespace sherlock::query {
namespace {

using testing::ErrorExample;
using testing::ErrorExamples;

class ParseErrorTest : public ::testing::TestWithParam<ErrorExample> {};

TEST_P(ParseErrorTest, FailsWithTheExactMessage) {
  const Result<Query> query = Parse(GetParam().text);
  ASSERT_FALSE(query.ok()) << "parsed: " << GetParam().text;
  EXPECT_EQ(query.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(query.status().message(), GetParam().message);
}

TEST_P(ParseErrorTest, ErrorPositionReadsBackFromTheMessage) {
  const Result<Query> query = Parse(GetParam().text);
  ASSERT_FALSE(query.ok());
  const std::optional<SourcePosition> at = SyntaxErrorPosition(query.status());
  ASSERT_TRUE(at.has_value()) << query.status();
  const std::string prefix =
      "line " + std::to_string(at->line) + ", column " + std::to_string(at->column) + ": found ";
  EXPECT_EQ(query.status().message().substr(0, prefix.size()), prefix);
}

INSTANTIATE_TEST_SUITE_P(Errors, ParseErrorTest, ::testing::ValuesIn(ErrorExamples()),
                         [](const auto& test) { return test.param.name; });

TEST(SyntaxErrorTest, FormatsLineColumnFoundExpected) {
  const Status status = SyntaxError({3, 14}, "'x'", "a value");
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "line 3, column 14: found 'x', expected a value");
  const auto at = SyntaxErrorPosition(status);
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(at->line, 3);
  EXPECT_EQ(at->column, 14);
}

TEST(SyntaxErrorTest, OtherStatusesHaveNoPosition) {
  EXPECT_FALSE(SyntaxErrorPosition(Status::Ok()).has_value());
  EXPECT_FALSE(SyntaxErrorPosition(InvalidArgument("bad config")).has_value());
  EXPECT_FALSE(SyntaxErrorPosition(NotFound("line 1, column 2: found x")).has_value());
  EXPECT_FALSE(SyntaxErrorPosition(InvalidArgument("line 0, column 2: found x")).has_value());
  EXPECT_FALSE(SyntaxErrorPosition(InvalidArgument("line 1, column 2 found x")).has_value());
}

TEST(SyntaxErrorTest, FoundTextIsCutAfterFortyBytes) {
  const Result<Query> query = Parse("(detect (a cup (type red " + std::string(60, 'y') + ")))");
  ASSERT_FALSE(query.ok());
  EXPECT_EQ(query.status().message(),
            "line 1, column 26: found 'yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy...', expected ')' "
            "after the value of 'type'");
}

TEST(SyntaxErrorTest, FoundTextIsCutAtACharacterBoundary) {
  const Result<Query> query =
      Parse("(detect (a cup (type red '" + std::string(39, 'y') + "\u00fc\u00fc')))");
  ASSERT_FALSE(query.ok());
  EXPECT_EQ(query.status().message(),
            "line 1, column 26: found the string 'yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy...', "
            "expected ')' after the value of 'type'");
}

}  // namespace
}  // namespace sherlock::query
