#include "engine/query/token.h"

namespace sherlock::query::internal {
namespace {

constexpr std::size_t kShownBytes = 40;

bool IsContinuationByte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

std::string QuoteForError(std::string_view text) {
  std::string out = "'";
  if (text.size() <= kShownBytes) {
    out += text;
  } else {
    std::size_t cut = kShownBytes;
    while (cut > 0 && IsContinuationByte(text[cut])) --cut;
    out += text.substr(0, cut);
    out += "...";
  }
  out += "'";
  return out;
}

std::string Describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kEnd:
      return "end of query";
    case TokenKind::kString:
      return "the string " + QuoteForError(token.text.substr(1, token.text.size() - 2));
    default:
      return QuoteForError(token.text);
  }
}

}  // namespace sherlock::query::internal
