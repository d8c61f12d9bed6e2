#include "engine/query/syntax_error.h"

#include <charconv>
#include <string>

namespace sherlock::query {
namespace {

// Reads a positive int at the front of `text` and drops it; nullopt if there is none.
std::optional<int> TakeInt(std::string_view& text) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || value <= 0) return std::nullopt;
  text.remove_prefix(static_cast<std::size_t>(end - text.data()));
  return value;
}

bool TakePrefix(std::string_view& text, std::string_view prefix) {
  if (!text.starts_with(prefix)) return false;
  text.remove_prefix(prefix.size());
  return true;
}

}  // namespace

Status SyntaxError(SourcePosition at, std::string_view found, std::string_view expected) {
  std::string message =
      "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) + ": found ";
  message += found;
  message += ", expected ";
  message += expected;
  return InvalidArgument(std::move(message));
}

std::optional<SourcePosition> SyntaxErrorPosition(const Status& status) {
  if (status.code() != StatusCode::kInvalidArgument) return std::nullopt;
  std::string_view text = status.message();
  if (!TakePrefix(text, "line ")) return std::nullopt;
  const std::optional<int> line = TakeInt(text);
  if (!line || !TakePrefix(text, ", column ")) return std::nullopt;
  const std::optional<int> column = TakeInt(text);
  if (!column || !TakePrefix(text, ": found ")) return std::nullopt;
  return SourcePosition{*line, *column};
}

}  // namespace sherlock::query
