#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "engine/base/result.h"
#include "engine/base/status.h"
#include "engine/query/token.h"

namespace sherlock::query::internal {

/// The tokens of a query text, ending with one kEnd token.
struct LexedQuery {
  std::vector<Token> tokens;
  int max_depth = 0;  // deepest nesting of parentheses
};

/// Splits query text into tokens, enforcing the byte, atom and nesting limits of limits.h.
/// Thread-safety: stateless for the caller; each Lex() call uses its own Lexer.
class Lexer {
 public:
  /// The tokens of `text`, or the first lexical error as a SyntaxError. The tokens point into
  /// `text`, which must outlive them.
  static Result<LexedQuery> Lex(std::string_view text);

 private:
  explicit Lexer(std::string_view text) : text_(text) {}

  Status Run(LexedQuery& out);
  Status LexToken(Token& token, int& depth, int& max_depth);
  Status LexString(Token& token);
  Status LexNumber(Token& token);
  Status LexName(Token& token, TokenKind kind, std::string_view what);

  bool AtEnd() const { return pos_ >= text_.size(); }
  char Current() const { return text_[pos_]; }
  bool NextIs(bool (*predicate)(char), std::size_t ahead) const;
  void Advance();
  void AdvanceBy(std::size_t bytes);
  void SkipWhitespace();
  /// How an error names the character at the cursor: '@', control character 0x01, byte 0xFF.
  std::string DescribeCurrent() const;

  std::string_view text_;
  std::size_t pos_ = 0;
  SourcePosition at_{1, 1};
};

/// Length of the valid UTF-8 sequence starting at `text[i]` (1 for ASCII), or 0 if invalid.
std::size_t Utf8SequenceLength(std::string_view text, std::size_t i);

/// True if `c` may continue a symbol: letters, digits and _ - # . : /
bool IsSymbolChar(char c);

/// True if `text` is spelled like one symbol token (so the printer may write it unquoted).
bool IsPlainSymbol(std::string_view text);

}  // namespace sherlock::query::internal
