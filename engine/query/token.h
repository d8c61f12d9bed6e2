#pragma once

#include <string>
#include <string_view>

#include "engine/query/ast.h"

namespace sherlock::query::internal {

enum class TokenKind {
  kLeftParen,
  kRightParen,
  kComma,
  kSymbol,    // round, drawer#3, knowrob:Cup
  kString,    // 'x', `x`, "x"
  kNumber,    // 0.05, -3, 2l, 1e-3m
  kKeyword,   // :pose
  kObjectId,  // #obj_id
  kOperator,  // < <= > >=
  kEnd,       // after the last token
};

/// One lexeme of a query. `text` points into the query text, which must outlive the token.
struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;  // as written; empty for kEnd
  /// kSymbol, kOperator: the lexeme; kString: the decoded text; kKeyword, kObjectId: the name
  /// without its ':' or '#'.
  std::string value;
  Number number;  // kNumber only
  SourcePosition position;

  bool Is(TokenKind k) const { return kind == k; }
  /// True for a symbol spelled `word`.
  bool IsWord(std::string_view word) const { return kind == TokenKind::kSymbol && value == word; }
};

/// How an error message names the token it found: 'detekt', the string 'Handle', end of query.
std::string Describe(const Token& token);

/// `text` quoted for an error message, cut at a character boundary after 40 bytes.
std::string QuoteForError(std::string_view text);

}  // namespace sherlock::query::internal
