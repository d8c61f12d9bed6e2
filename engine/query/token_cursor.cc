#include "engine/query/token_cursor.h"

#include <string>

#include "engine/query/syntax_error.h"

namespace sherlock::query::internal {

const Token& TokenCursor::Peek(std::size_t ahead) const {
  const std::size_t i = index_ + ahead;
  return i < tokens_.size() ? tokens_[i] : tokens_.back();
}

const Token& TokenCursor::Next() {
  const Token& token = Peek();
  if (index_ + 1 < tokens_.size()) ++index_;
  return token;
}

Status TokenCursor::ErrorHere(std::string_view expected) const { return ErrorAt(Peek(), expected); }

Status TokenCursor::ErrorAt(const Token& token, std::string_view expected) {
  return SyntaxError(token.position, Describe(token), expected);
}

Status TokenCursor::ExpectClose(std::string_view expected) {
  if (!Peek().Is(TokenKind::kRightParen)) return ErrorHere(expected);
  Next();
  return Status::Ok();
}

std::string TokenCursor::CloseOf(const Token& open) {
  return "')' to close the '(' at line " + std::to_string(open.position.line) + ", column " +
         std::to_string(open.position.column);
}

}  // namespace sherlock::query::internal
