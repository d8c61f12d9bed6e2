#include "engine/query/lexer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sherlock::query::internal {
namespace {

std::vector<Token> LexOrDie(std::string_view text) {
  Result<LexedQuery> lexed = Lexer::Lex(text);
  EXPECT_TRUE(lexed.ok()) << lexed.status();
  return lexed.ok() ? std::move(lexed).value().tokens : std::vector<Token>{};
}

std::vector<TokenKind> Kinds(const std::vector<Token>& tokens) {
  std::vector<TokenKind> kinds;
  for (const Token& token : tokens) kinds.push_back(token.kind);
  return kinds;
}

TEST(LexerTest, EveryKindOfToken) {
  const auto tokens = LexOrDie("( ) , red 'x' 2l :pose #obj_1 >= <");
  using enum TokenKind;
  EXPECT_EQ(Kinds(tokens),
            (std::vector<TokenKind>{kLeftParen, kRightParen, kComma, kSymbol, kString, kNumber,
                                    kKeyword, kObjectId, kOperator, kOperator, kEnd}));
  EXPECT_EQ(tokens[3].value, "red");
  EXPECT_EQ(tokens[4].value, "x");
  EXPECT_EQ(tokens[4].text, "'x'");
  EXPECT_EQ(tokens[5].number.value, 2);
  EXPECT_EQ(tokens[5].number.unit, "l");
  EXPECT_EQ(tokens[6].value, "pose");
  EXPECT_EQ(tokens[7].value, "obj_1");
  EXPECT_EQ(tokens[8].value, ">=");
  EXPECT_EQ(tokens[9].value, "<");
}

TEST(LexerTest, EmptyTextIsOneEndToken) {
  const auto tokens = LexOrDie("");
  ASSERT_EQ(tokens.size(), 1u);
  EXPECT_EQ(tokens[0].kind, TokenKind::kEnd);
  EXPECT_EQ(tokens[0].position.line, 1);
  EXPECT_EQ(tokens[0].position.column, 1);
}

TEST(LexerTest, PositionsCountLinesAndCodePoints) {
  const auto tokens = LexOrDie("(a\n  'é☕' b\r\n\tc)");
  ASSERT_EQ(tokens.size(), 7u);
  EXPECT_EQ(tokens[1].position.line, 1);  // a
  EXPECT_EQ(tokens[1].position.column, 2);
  EXPECT_EQ(tokens[2].position.line, 2);  // 'é☕'
  EXPECT_EQ(tokens[2].position.column, 3);
  EXPECT_EQ(tokens[3].position.column, 8);  // b: the string is 4 code points wide
  EXPECT_EQ(tokens[4].position.line, 3);    // c after a tab
  EXPECT_EQ(tokens[4].position.column, 2);
}

TEST(LexerTest, SymbolsKeepTheirPunctuation) {
  const auto tokens = LexOrDie("table-top#3 knowrob:Cup a_b.c/d x1");
  EXPECT_EQ(tokens[0].value, "table-top#3");
  EXPECT_EQ(tokens[1].value, "knowrob:Cup");
  EXPECT_EQ(tokens[2].value, "a_b.c/d");
  EXPECT_EQ(tokens[3].value, "x1");
}

TEST(LexerTest, DelimitersEndAtoms) {
  const auto tokens = LexOrDie("object(type'x')5cm,:a,:b");
  using enum TokenKind;
  EXPECT_EQ(Kinds(tokens),
            (std::vector<TokenKind>{kSymbol, kLeftParen, kSymbol, kString, kRightParen, kNumber,
                                    kComma, kKeyword, kComma, kKeyword, kEnd}));
}

TEST(LexerTest, Numbers) {
  const auto tokens = LexOrDie("0 -3 +4 0.05 1e3 1.5E-2 -2e+1cm 500ml 2L 90deg 10ms");
  const std::vector<std::pair<double, std::string>> expected = {
      {0, ""},     {-3, ""},    {4, ""},  {0.05, ""},  {1000, ""}, {0.015, ""},
      {-20, "cm"}, {500, "ml"}, {2, "l"}, {90, "deg"}, {10, "ms"}};
  ASSERT_EQ(tokens.size(), expected.size() + 1);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(tokens[i].kind, TokenKind::kNumber) << i;
    EXPECT_EQ(tokens[i].number.value, expected[i].first) << i;
    EXPECT_EQ(tokens[i].number.unit, expected[i].second) << i;
  }
}

TEST(LexerTest, StringsDecodeEscapesInEveryQuoteStyle) {
  const auto tokens = LexOrDie(R"('a\'b' "c\"d" `e\`f` 'g\\h' "it's" 'say "hi"')");
  EXPECT_EQ(tokens[0].value, "a'b");
  EXPECT_EQ(tokens[1].value, "c\"d");
  EXPECT_EQ(tokens[2].value, "e`f");
  EXPECT_EQ(tokens[3].value, "g\\h");
  EXPECT_EQ(tokens[4].value, "it's");
  EXPECT_EQ(tokens[5].value, "say \"hi\"");
}

TEST(LexerTest, MaxDepthIsTheDeepestNesting) {
  Result<LexedQuery> lexed = Lexer::Lex("(a (b (c)) (d))");
  ASSERT_TRUE(lexed.ok());
  EXPECT_EQ(lexed->max_depth, 3);
}

TEST(LexerTest, Utf8SequenceLength) {
  EXPECT_EQ(Utf8SequenceLength("a", 0), 1u);
  EXPECT_EQ(Utf8SequenceLength("\xc3\xa9", 0), 2u);          // é
  EXPECT_EQ(Utf8SequenceLength("\xe2\x98\x95", 0), 3u);      // ☕
  EXPECT_EQ(Utf8SequenceLength("\xf0\x9f\xa4\x96", 0), 4u);  // 🤖
  EXPECT_EQ(Utf8SequenceLength("\x80", 0), 0u);              // a lone continuation byte
  EXPECT_EQ(Utf8SequenceLength("\xc0\xaf", 0), 0u);          // overlong '/'
  EXPECT_EQ(Utf8SequenceLength("\xe0\x80\xaf", 0), 0u);      // overlong
  EXPECT_EQ(Utf8SequenceLength("\xed\xa0\x80", 0), 0u);      // surrogate U+D800
  EXPECT_EQ(Utf8SequenceLength("\xf4\x90\x80\x80", 0), 0u);  // beyond U+10FFFF
  EXPECT_EQ(Utf8SequenceLength("\xe2\x98", 0), 0u);          // truncated
}

TEST(LexerTest, IsPlainSymbol) {
  EXPECT_TRUE(IsPlainSymbol("Cup"));
  EXPECT_TRUE(IsPlainSymbol("table-top#3"));
  EXPECT_TRUE(IsPlainSymbol("_x"));
  EXPECT_FALSE(IsPlainSymbol(""));
  EXPECT_FALSE(IsPlainSymbol("cereal box"));
  EXPECT_FALSE(IsPlainSymbol("3d"));
  EXPECT_FALSE(IsPlainSymbol("#x"));
  EXPECT_FALSE(IsPlainSymbol(":x"));
  EXPECT_FALSE(IsPlainSymbol("a'b"));
  EXPECT_FALSE(IsPlainSymbol(std::string(257, 'x')));
}

}  // namespace
}  // namespace sherlock::query::internal
