// The limits of limits.h: input at a limit parses, beyond it is an error, never a crash.

#include "engine/query/limits.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "engine/query/parser.h"
#include "engine/query/printer.h"

namespace sherlock::query {
namespace {

std::string Repeat(std::string_view text, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += text;
  return out;
}

TEST(LimitsTest, ConstantsMatchTheWireTypes) {
  EXPECT_EQ(kMaxQueryBytes, 8192u);   // sherlock::wire::Query::text is string<8192>
  EXPECT_EQ(kMaxObjectIdBytes, 64u);  // sherlock::wire::AnswerObject::id is string<64>
  EXPECT_EQ(kMaxNestingDepth, 32);
  EXPECT_EQ(kMaxAtomBytes, 256u);
}

TEST(LimitsTest, QueryOfExactlyMaxBytesParses) {
  std::string text = "(detect (a cup))";
  text += std::string(kMaxQueryBytes - text.size(), ' ');
  ASSERT_EQ(text.size(), kMaxQueryBytes);
  EXPECT_TRUE(Parse(text).ok());
  EXPECT_FALSE(Parse(text + " ").ok());
}

TEST(LimitsTest, NestingOfExactlyMaxDepthParses) {
  // detect, the description, the attribute and 29 lists: 32 levels.
  const std::string text = "(detect (a b (p " + Repeat("(", 29) + "1" + Repeat(")", 29) + ")))";
  const Result<Query> query = Parse(text);
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(Print(*query), text);
  EXPECT_EQ(Parse("(detect (a b (p " + Repeat("(", 30) + "1" + Repeat(")", 30) + ")))")
                .status()
                .message(),
            "line 1, column 46: found '(' at nesting depth 33, expected at most 32 levels of "
            "parentheses");
}

TEST(LimitsTest, AtomsOfExactlyMaxBytesParse) {
  EXPECT_TRUE(Parse("(detect (a " + std::string(kMaxAtomBytes, 'x') + "))").ok());
  EXPECT_TRUE(Parse("(detect (a b (c '" + std::string(kMaxAtomBytes, 'x') + "')))").ok());
  EXPECT_TRUE(Parse("(inspect #" + std::string(kMaxObjectIdBytes, 'x') + " :pose)").ok());
  EXPECT_TRUE(Parse("(inspect #o :" + std::string(kMaxAtomBytes - 1, 'x') + ")").ok());
  EXPECT_FALSE(Parse("(inspect #o :" + std::string(kMaxAtomBytes, 'x') + ")").ok());
}

TEST(LimitsTest, StringLimitCountsDecodedBytesSoTheCanonicalFormFits) {
  // 256 double quotes in a single-quoted string print as 512 bytes of escapes: still one atom.
  const std::string text = "(detect (a b (c '" + std::string(kMaxAtomBytes, '"') + "')))";
  const Result<Query> query = Parse(text);
  ASSERT_TRUE(query.ok()) << query.status();
  const Result<Query> reparsed = Parse(Print(*query));
  ASSERT_TRUE(reparsed.ok()) << reparsed.status();
  EXPECT_EQ(*reparsed, *query);
}

TEST(LimitsTest, QueryNearTheByteLimitWhoseCanonicalFormFitsParses) {
  const std::string text = "(detect (a b" + Repeat(" (c d)", 1300) + "))";
  ASSERT_GT(text.size() * 5, kMaxQueryBytes);  // measured, not waved through
  const Result<Query> query = Parse(text);
  ASSERT_TRUE(query.ok()) << query.status();
  EXPECT_EQ(*Parse(Print(*query)), *query);
}

TEST(LimitsTest, CanonicalFormDeeperThanTheLimitIsAnError) {
  // Bare pairs get parentheses in the canonical form: 18 levels as written, 34 canonical.
  const std::string text = "(detect (a b" + Repeat(" p (a b", 16) + Repeat(")", 16) + "))";
  const Result<Query> query = Parse(text);
  ASSERT_FALSE(query.ok());
  EXPECT_EQ(query.status().message(),
            "line 1, column 119: found parentheses nested 34 deep in the query's canonical form, "
            "expected at most 32 levels");
  // One level less fits.
  EXPECT_TRUE(Parse("(detect (a b" + Repeat(" p (a b", 15) + Repeat(")", 15) + "))").ok());
}

TEST(LimitsTest, ArbitraryBytesNeverCrash) {
  std::mt19937 rng(20240613);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<int> length(0, 300);
  const std::string alphabet = "()(()) ,:#'\"`\\abdetcinposr<>=0123456789.-+elm";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (int i = 0; i < 20000; ++i) {
    std::string text;
    const int n = length(rng);
    const bool structured = i % 2 == 0;
    for (int k = 0; k < n; ++k) {
      text += structured ? alphabet[pick(rng)] : static_cast<char>(byte(rng));
    }
    const Result<Query> query = Parse(text);
    if (!query.ok()) {
      ASSERT_EQ(query.status().code(), StatusCode::kInvalidArgument);
      ASSERT_EQ(query.status().message().rfind("line ", 0), 0u) << query.status();
      continue;
    }
    const Result<Query> reparsed = Parse(Print(*query));
    ASSERT_TRUE(reparsed.ok()) << text;
    ASSERT_EQ(*reparsed, *query) << text;
  }
}

TEST(LimitsTest, EveryByteAloneAndInAStringIsHandled) {
  for (int b = 0; b < 256; ++b) {
    const std::string c(1, static_cast<char>(b));
    EXPECT_FALSE(Parse(c).ok());
    const Result<Query> in_string = Parse("(detect (a b (c '" + c + "')))");
    if (in_string.ok()) {
      EXPECT_EQ(*Parse(Print(*in_string)), *in_string) << b;
    }
  }
}

}  // namespace
}  // namespace sherlock::query
