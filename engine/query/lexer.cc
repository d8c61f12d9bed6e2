#include "engine/query/lexer.h"

#include <charconv>
#include <string>

#include "engine/query/limits.h"
#include "engine/query/syntax_error.h"
#include "engine/query/units.h"

namespace sherlock::query::internal {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool IsSymbolStart(char c) { return IsLetter(c) || c == '_'; }
bool IsKeywordChar(char c) { return IsLetter(c) || IsDigit(c) || c == '_' || c == '-'; }
bool IsIdChar(char c) { return IsKeywordChar(c) || c == '.'; }
bool IsNumberRunChar(char c) { return IsSymbolChar(c) || c == '+'; }
bool IsSign(char c) { return c == '+' || c == '-'; }
bool IsQuote(char c) { return c == '\'' || c == '"' || c == '`'; }
bool IsWhitespace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool IsContinuation(unsigned char b) { return (b & 0xC0) == 0x80; }

std::string Hex(unsigned char byte) {
  constexpr std::string_view kDigits = "0123456789ABCDEF";
  return {'0', 'x', kDigits[byte >> 4], kDigits[byte & 0xF]};
}

std::string Bytes(std::size_t n) { return std::to_string(n) + " bytes"; }

}  // namespace

bool IsSymbolChar(char c) {
  return IsLetter(c) || IsDigit(c) || c == '_' || c == '-' || c == '#' || c == '.' || c == ':' ||
         c == '/';
}

bool IsPlainSymbol(std::string_view text) {
  if (text.empty() || text.size() > kMaxAtomBytes || !IsSymbolStart(text.front())) return false;
  for (char c : text) {
    if (!IsSymbolChar(c)) return false;
  }
  return true;
}

std::size_t Utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char b0 = byte(0);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
  } else {
    return 0;  // a continuation byte, an overlong lead byte, or beyond U+10FFFF
  }
  if (i + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (!IsContinuation(byte(k))) return 0;
  }
  const unsigned char b1 = byte(1);
  if (b0 == 0xE0 && b1 < 0xA0) return 0;   // overlong
  if (b0 == 0xED && b1 >= 0xA0) return 0;  // UTF-16 surrogate
  if (b0 == 0xF0 && b1 < 0x90) return 0;   // overlong
  if (b0 == 0xF4 && b1 >= 0x90) return 0;  // beyond U+10FFFF
  return n;
}

Result<LexedQuery> Lexer::Lex(std::string_view text) {
  Lexer lexer(text);
  LexedQuery out;
  SHERLOCK_RETURN_IF_ERROR(lexer.Run(out));
  return out;
}

bool Lexer::NextIs(bool (*predicate)(char), std::size_t ahead) const {
  return pos_ + ahead < text_.size() && predicate(text_[pos_ + ahead]);
}

void Lexer::Advance() {
  const char c = text_[pos_++];
  if (c == '\n') {
    ++at_.line;
    at_.column = 1;
  } else if (!IsContinuation(static_cast<unsigned char>(c))) {
    ++at_.column;
  }
}

void Lexer::AdvanceBy(std::size_t bytes) {
  for (std::size_t i = 0; i < bytes && !AtEnd(); ++i) Advance();
}

void Lexer::SkipWhitespace() {
  while (!AtEnd() && IsWhitespace(Current())) Advance();
}

std::string Lexer::DescribeCurrent() const {
  const auto byte = static_cast<unsigned char>(Current());
  if (byte < 0x20 || byte == 0x7F) return "control character " + Hex(byte);
  const std::size_t n = Utf8SequenceLength(text_, pos_);
  if (n == 0) return "byte " + Hex(byte);
  return QuoteForError(text_.substr(pos_, n));
}

Status Lexer::Run(LexedQuery& out) {
  if (text_.size() > kMaxQueryBytes) {
    AdvanceBy(kMaxQueryBytes);
    return SyntaxError(at_, "more than " + Bytes(kMaxQueryBytes),
                       "at most " + Bytes(kMaxQueryBytes) + " in a query");
  }
  out.tokens.reserve(text_.size() / 3 + 2);
  int depth = 0;
  while (true) {
    SkipWhitespace();
    Token& token = out.tokens.emplace_back();
    token.position = at_;
    if (AtEnd()) return Status::Ok();
    const std::size_t start = pos_;
    SHERLOCK_RETURN_IF_ERROR(LexToken(token, depth, out.max_depth));
    token.text = text_.substr(start, pos_ - start);
    const bool is_atom = token.kind == TokenKind::kSymbol || token.kind == TokenKind::kNumber ||
                         token.kind == TokenKind::kKeyword;
    if (is_atom && token.text.size() > kMaxAtomBytes) {
      return SyntaxError(token.position, "an atom of " + Bytes(token.text.size()),
                         "at most " + Bytes(kMaxAtomBytes));
    }
    if (token.kind == TokenKind::kSymbol || token.kind == TokenKind::kOperator) {
      token.value = token.text;
    }
  }
}

Status Lexer::LexToken(Token& token, int& depth, int& max_depth) {
  const char c = Current();
  if (c == '(') {
    if (++depth > kMaxNestingDepth) {
      return SyntaxError(at_, "'(' at nesting depth " + std::to_string(depth),
                         "at most " + std::to_string(kMaxNestingDepth) + " levels of parentheses");
    }
    if (depth > max_depth) max_depth = depth;
    token.kind = TokenKind::kLeftParen;
    Advance();
  } else if (c == ')') {
    if (depth > 0) --depth;
    token.kind = TokenKind::kRightParen;
    Advance();
  } else if (c == ',') {
    token.kind = TokenKind::kComma;
    Advance();
  } else if (IsQuote(c)) {
    return LexString(token);
  } else if (c == ':') {
    return LexName(token, TokenKind::kKeyword, "a keyword name after ':', such as :pose");
  } else if (c == '#') {
    return LexName(token, TokenKind::kObjectId, "an object id after '#', such as #obj_id");
  } else if (c == '<' || c == '>') {
    token.kind = TokenKind::kOperator;
    Advance();
    if (!AtEnd() && Current() == '=') Advance();
  } else if (IsDigit(c) || (IsSign(c) && NextIs(IsDigit, 1))) {
    return LexNumber(token);
  } else if (IsSymbolStart(c)) {
    token.kind = TokenKind::kSymbol;
    while (!AtEnd() && IsSymbolChar(Current())) Advance();
  } else {
    return SyntaxError(at_, DescribeCurrent(),
                       "a symbol, a number, a string, a :keyword, an #id or a parenthesis");
  }
  return Status::Ok();
}

Status Lexer::LexName(Token& token, TokenKind kind, std::string_view what) {
  token.kind = kind;
  const char sigil = Current();
  Advance();
  const std::size_t start = pos_;
  const auto is_name_char = kind == TokenKind::kKeyword ? IsKeywordChar : IsIdChar;
  while (!AtEnd() && is_name_char(Current())) Advance();
  if (pos_ == start) return SyntaxError(token.position, QuoteForError({&sigil, 1}), what);
  token.value = text_.substr(start, pos_ - start);
  if (kind == TokenKind::kObjectId && token.value.size() > kMaxObjectIdBytes) {
    return SyntaxError(token.position, "an object id of " + Bytes(token.value.size()),
                       "at most " + Bytes(kMaxObjectIdBytes));
  }
  return Status::Ok();
}

Status Lexer::LexString(Token& token) {
  token.kind = TokenKind::kString;
  const char quote = Current();
  const std::string closing =
      std::string("the closing ") + quote + " of the string that starts at line " +
      std::to_string(token.position.line) + ", column " + std::to_string(token.position.column);
  Advance();
  while (true) {
    if (AtEnd()) return SyntaxError(at_, "end of query", closing);
    const char c = Current();
    if (c == quote) break;
    if (c == '\n') return SyntaxError(at_, "end of line", closing);
    if (c == '\\') {
      const SourcePosition backslash = at_;
      Advance();
      if (AtEnd()) return SyntaxError(at_, "end of query", closing);
      if (Current() != '\\' && !IsQuote(Current())) {
        return SyntaxError(backslash, R"('\' before )" + DescribeCurrent(),
                           R"(one of \\ \' \" \` (a backslash escapes only these))");
      }
      token.value += Current();
      Advance();
      continue;
    }
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\t') || byte == 0x7F) {
      return SyntaxError(at_, DescribeCurrent(), "printable text or " + closing);
    }
    const std::size_t n = Utf8SequenceLength(text_, pos_);
    if (n == 0) return SyntaxError(at_, DescribeCurrent(), "UTF-8 text");
    token.value.append(text_.substr(pos_, n));
    AdvanceBy(n);
  }
  Advance();  // the closing quote
  if (token.value.empty()) {
    return SyntaxError(token.position, "an empty string", "text between the quotes");
  }
  if (token.value.size() > kMaxAtomBytes) {
    return SyntaxError(token.position, "a string of " + Bytes(token.value.size()),
                       "at most " + Bytes(kMaxAtomBytes));
  }
  return Status::Ok();
}

Status Lexer::LexNumber(Token& token) {
  token.kind = TokenKind::kNumber;
  std::size_t end = pos_;
  while (end < text_.size() && IsNumberRunChar(text_[end])) ++end;
  const std::string_view run = text_.substr(pos_, end - pos_);
  const auto malformed = [&] {
    return SyntaxError(token.position, QuoteForError(run), "a number such as 0.05, 2l or 5cm");
  };
  const auto digits = [&](std::size_t& i) {
    const std::size_t from = i;
    while (i < run.size() && IsDigit(run[i])) ++i;
    return i > from;
  };
  std::size_t i = IsSign(run[0]) ? 1 : 0;
  if (!digits(i)) return malformed();
  if (i < run.size() && run[i] == '.') {
    ++i;
    if (!digits(i)) return malformed();
  }
  if (i < run.size() && (run[i] == 'e' || run[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < run.size() && IsSign(run[j])) ++j;
    if (j < run.size() && IsDigit(run[j])) {
      digits(j);
      i = j;
    }
  }
  const std::size_t numeric_end = i;
  while (i < run.size() && IsLetter(run[i])) ++i;
  if (i != run.size()) return malformed();
  const std::size_t skip = run[0] == '+' ? 1 : 0;  // from_chars takes '-' but not '+'
  const auto [ptr, ec] =
      std::from_chars(run.data() + skip, run.data() + numeric_end, token.number.value);
  if (ec != std::errc() || ptr != run.data() + numeric_end) {
    return SyntaxError(token.position, QuoteForError(run), "a number that fits in a double");
  }
  const std::string_view unit = run.substr(numeric_end);
  if (!unit.empty()) {
    const UnitInfo* info = FindUnit(unit);
    if (info == nullptr) {
      return SyntaxError(token.position, QuoteForError(run),
                         "a number with a known unit (" + std::string(KnownUnits()) + ")");
    }
    token.number.unit = info->symbol;
  }
  AdvanceBy(run.size());
  return Status::Ok();
}

}  // namespace sherlock::query::internal
