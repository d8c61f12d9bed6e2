#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/status.h"
#include "engine/query/token.h"

namespace sherlock::query::internal {

/// Read position in a token list that ends with kEnd; reading past the end keeps returning the
/// kEnd token. Not thread-safe.
class TokenCursor {
 public:
  /// REQUIRES: `tokens` ends with a kEnd token and outlives the cursor.
  explicit TokenCursor(const std::vector<Token>& tokens) : tokens_(tokens) {}

  /// The token `ahead` positions after the cursor.
  const Token& Peek(std::size_t ahead = 0) const;
  /// Returns the token at the cursor and moves past it.
  const Token& Next();

  /// A SyntaxError at the token at the cursor: "found <it>, expected <expected>".
  Status ErrorHere(std::string_view expected) const;
  /// A SyntaxError at `token`.
  static Status ErrorAt(const Token& token, std::string_view expected);

  /// Consumes a ')' or fails with ErrorHere(expected).
  Status ExpectClose(std::string_view expected);
  /// Consumes a ')' or fails with ErrorHere(make_expected()); the message is built only then.
  template <typename MakeExpected>
  Status ExpectCloseOr(MakeExpected&& make_expected) {
    if (!Peek().Is(TokenKind::kRightParen)) return ErrorHere(make_expected());
    Next();
    return Status::Ok();
  }
  /// "')' to close the '(' at line L, column C".
  static std::string CloseOf(const Token& open);

 private:
  const std::vector<Token>& tokens_;
  std::size_t index_ = 0;
};

}  // namespace sherlock::query::internal
