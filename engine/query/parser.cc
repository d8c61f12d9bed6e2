#include "engine/query/parser.h"

#include <charconv>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "engine/query/description_parser.h"
#include "engine/query/keywords.h"
#include "engine/query/lexer.h"
#include "engine/query/limits.h"
#include "engine/query/printer.h"
#include "engine/query/syntax_error.h"
#include "engine/query/token_cursor.h"

namespace sherlock::query {
namespace {

using internal::CommandRule;
using internal::CommandSlot;
using internal::Token;
using internal::TokenCursor;
using internal::TokenKind;

constexpr CommandRule kDetectRule{nullptr,
                                  "an attribute: command is only valid in track, scan and count"};

// Parses the query level of the grammar: the verb and what each verb takes.
class QueryParser {
 public:
  explicit QueryParser(TokenCursor& cursor) : cursor_(cursor), descriptions_(cursor) {}

  Result<Query> ParseQuery();

 private:
  Result<Query> ParseDetect(const Token& open);
  Result<Query> ParseInspect(const Token& open);
  Result<Query> ParseTask(Verb verb, const Token& open);
  Result<Description> ParseTarget(const CommandRule& rule);
  Result<Description> ParseWrapped(const CommandRule& rule);
  Result<Description> ParseNestedDetect(const CommandRule& rule);
  Status ParseQueryId(TaskQuery& task);
  std::optional<std::size_t> WrapperWords(std::size_t ahead) const;

  TokenCursor& cursor_;
  internal::DescriptionParser descriptions_;
};

Result<Query> QueryParser::ParseQuery() {
  if (!cursor_.Peek().Is(TokenKind::kLeftParen)) return cursor_.ErrorHere("'(' to start a query");
  const Token& open = cursor_.Next();
  const Token& word = cursor_.Peek();
  const std::optional<Verb> verb =
      word.Is(TokenKind::kSymbol) ? VerbFromName(word.value) : std::nullopt;
  if (!verb) return cursor_.ErrorHere("a verb: detect, inspect, track, scan or count");
  cursor_.Next();
  Result<Query> query = *verb == Verb::kDetect    ? ParseDetect(open)
                        : *verb == Verb::kInspect ? ParseInspect(open)
                                                  : ParseTask(*verb, open);
  if (query.ok() && !cursor_.Peek().Is(TokenKind::kEnd)) {
    return cursor_.ErrorHere("end of query after its closing ')'");
  }
  return query;
}

Result<Query> QueryParser::ParseDetect(const Token& open) {
  SHERLOCK_ASSIGN_OR_RETURN(Description description, descriptions_.ParseDescription(kDetectRule));
  SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); }));
  return Query{DetectQuery{std::move(description)}};
}

Result<Query> QueryParser::ParseInspect(const Token& open) {
  InspectQuery inspect;
  const Token* group = nullptr;  // the paper also writes (inspect (#uid :pose,:obj-part))
  if (cursor_.Peek().Is(TokenKind::kLeftParen)) group = &cursor_.Next();
  if (!cursor_.Peek().Is(TokenKind::kObjectId)) {
    return cursor_.ErrorHere("an object id such as #obj_id");
  }
  inspect.object_id = cursor_.Next().value;
  while (true) {
    const Token& token = cursor_.Peek();
    if (token.Is(TokenKind::kKeyword)) {
      for (const Keyword& keyword : inspect.keywords) {
        if (keyword.name == token.value) return cursor_.ErrorHere("each :keyword once");
      }
      inspect.keywords.push_back({token.value, token.position});
      cursor_.Next();
    } else if (token.Is(TokenKind::kComma) && !inspect.keywords.empty()) {
      cursor_.Next();
      if (!cursor_.Peek().Is(TokenKind::kKeyword)) return cursor_.ErrorHere("a :keyword after ','");
    } else {
      break;
    }
  }
  if (inspect.keywords.empty()) return cursor_.ErrorHere("a :keyword such as :pose");
  const auto more_or_close = [](const Token& paren) {
    return [p = &paren] { return "a :keyword, or " + TokenCursor::CloseOf(*p); };
  };
  if (group != nullptr) {
    SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr(more_or_close(*group)));
    SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); }));
  } else {
    SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr(more_or_close(open)));
  }
  return Query{std::move(inspect)};
}

Result<Query> QueryParser::ParseTask(Verb verb, const Token& open) {
  TaskQuery task;
  task.verb = verb;
  CommandSlot slot;
  const CommandRule target_rule{&slot, ""};
  const Token* id_word = nullptr;
  while (!cursor_.Peek().Is(TokenKind::kRightParen)) {
    const Token& token = cursor_.Peek();
    const Token& next = cursor_.Peek(1);
    if (token.IsWord(kCommandWord)) {  // command start, at task level
      SHERLOCK_RETURN_IF_ERROR(descriptions_.ParseCommand(slot));
    } else if (token.Is(TokenKind::kLeftParen) && next.IsWord(kCommandWord)) {
      cursor_.Next();
      SHERLOCK_RETURN_IF_ERROR(descriptions_.ParseCommand(slot));
      SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectClose("')' after the command"));
    } else if (token.Is(TokenKind::kLeftParen) && next.IsWord(kQueryIdWord)) {
      if (id_word != nullptr) return TokenCursor::ErrorAt(next, "one query id per task");
      id_word = &next;
      SHERLOCK_RETURN_IF_ERROR(ParseQueryId(task));
    } else if (token.Is(TokenKind::kEnd) && (task.target || task.query_id)) {
      return cursor_.ErrorHere(TokenCursor::CloseOf(open));
    } else if (task.target) {
      return cursor_.ErrorHere(TokenCursor::CloseOf(open) + " (a task has one target)");
    } else {
      SHERLOCK_ASSIGN_OR_RETURN(task.target, ParseTarget(target_rule));
    }
  }
  const Token& close = cursor_.Next();
  task.command = slot.command;
  if (!task.target && !task.query_id) {
    return TokenCursor::ErrorAt(close,
                                "the task's target: a description such as (an object (type Cup)), "
                                "or (detect ...)");
  }
  if (task.target && task.query_id) {
    return TokenCursor::ErrorAt(*id_word,
                                "no query id with a target: a task is named by one or the other");
  }
  if (task.query_id && task.command != TaskCommand::kStop) {
    return TokenCursor::ErrorAt(*id_word,
                                "a query id only with (command stop): a running task is stopped "
                                "by its query id");
  }
  return Query{std::move(task)};
}

Status QueryParser::ParseQueryId(TaskQuery& task) {
  const Token& open = cursor_.Next();
  cursor_.Next();  // the word query-id
  const Token& token = cursor_.Peek();
  std::uint64_t id = 0;
  const char* end = token.text.data() + token.text.size();
  const bool is_id = token.Is(TokenKind::kNumber) && [&] {
    const auto [ptr, ec] = std::from_chars(token.text.data(), end, id);
    return ec == std::errc() && ptr == end;
  }();
  if (!is_id) {
    return cursor_.ErrorHere(
        "a query id: the query_id of the query that started the task, such "
        "as 17");
  }
  cursor_.Next();
  task.query_id = id;
  return cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); });
}

// The paper writes a task's target in several ways: (an object ...), (detect (an object ...)),
// (for object (detect ...)), (object (detect ...)), and bare: a object (detect ...).
Result<Description> QueryParser::ParseTarget(const CommandRule& rule) {
  const Token& token = cursor_.Peek();
  if (token.Is(TokenKind::kLeftParen)) {
    if (cursor_.Peek(1).IsWord("detect")) return ParseNestedDetect(rule);
    if (descriptions_.AtDeterminer(1) && !WrapperWords(1)) {
      return descriptions_.ParseDescription(rule);
    }
    if (cursor_.Peek(1).Is(TokenKind::kSymbol) || WrapperWords(1)) {
      const Token& open = cursor_.Next();
      SHERLOCK_ASSIGN_OR_RETURN(Description target, ParseWrapped(rule));
      while (
          !cursor_.Peek().Is(TokenKind::kRightParen)) {  // (for object (detect ...) command start)
        const bool bracketed = cursor_.Peek().Is(TokenKind::kLeftParen);
        if (!cursor_.Peek(bracketed ? 1 : 0).IsWord(kCommandWord)) {
          return cursor_.ErrorHere(TokenCursor::CloseOf(open));
        }
        if (bracketed) cursor_.Next();
        SHERLOCK_RETURN_IF_ERROR(descriptions_.ParseCommand(*rule.slot));
        if (bracketed) SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectClose("')' after the command"));
      }
      cursor_.Next();
      return target;
    }
  } else if (token.Is(TokenKind::kSymbol)) {
    return ParseWrapped(rule);
  }
  return cursor_.ErrorHere(
      "the task's target: a description such as (an object (type Cup)), or (detect ...)");
}

// [for] [determiner] [type] followed by (detect: the number of words before the '(', or nullopt.
std::optional<std::size_t> QueryParser::WrapperWords(std::size_t ahead) const {
  std::size_t words = 0;
  if (cursor_.Peek(ahead + words).IsWord(kForWord)) ++words;
  if (descriptions_.AtDeterminer(ahead + words)) ++words;
  const Token& type = cursor_.Peek(ahead + words);
  if ((type.Is(TokenKind::kSymbol) && type.value != "detect") || type.Is(TokenKind::kString)) {
    ++words;
  }
  if (cursor_.Peek(ahead + words).Is(TokenKind::kLeftParen) &&
      cursor_.Peek(ahead + words + 1).IsWord("detect")) {
    return words;
  }
  return std::nullopt;
}

Result<Description> QueryParser::ParseWrapped(const CommandRule& rule) {
  const std::optional<std::size_t> words = WrapperWords(0);
  if (!words) {
    // Say what is missing after the words that could introduce the nested detect.
    while (cursor_.Peek().Is(TokenKind::kSymbol) || cursor_.Peek().Is(TokenKind::kString)) {
      const Token& word = cursor_.Next();
      if (!cursor_.Peek().Is(TokenKind::kSymbol)) {
        return cursor_.ErrorHere("(detect ...) after " + internal::QuoteForError(word.text));
      }
    }
    return cursor_.ErrorHere("(detect ...)");
  }
  for (std::size_t i = 0; i < *words; ++i) cursor_.Next();
  return ParseNestedDetect(rule);
}

Result<Description> QueryParser::ParseNestedDetect(const CommandRule& rule) {
  const Token& open = cursor_.Next();
  cursor_.Next();  // the word detect
  SHERLOCK_ASSIGN_OR_RETURN(Description description, descriptions_.ParseDescription(rule));
  SHERLOCK_RETURN_IF_ERROR(cursor_.ExpectCloseOr([&] { return TokenCursor::CloseOf(open); }));
  return description;
}

// A query's canonical form is at most 5 times longer and 2 * depth + 1 deep (see
// docs/query-language.md, "Limits"); only a query near the limits needs its canonical form
// measured.
bool NearLimits(std::size_t bytes, int depth) {
  return bytes * 5 > kMaxQueryBytes || depth * 2 + 1 > kMaxNestingDepth;
}

Status CheckCanonicalLimits(const Query& query) {
  const internal::CanonicalForm canonical = internal::PrintCanonical(query);
  if (canonical.over_depth_at) {
    return SyntaxError(*canonical.over_depth_at,
                       "parentheses nested " + std::to_string(canonical.max_depth) +
                           " deep in the query's canonical form",
                       "at most " + std::to_string(kMaxNestingDepth) + " levels");
  }
  if (canonical.text.size() > kMaxQueryBytes) {
    return SyntaxError(
        {1, 1},
        "a query whose canonical form has " + std::to_string(canonical.text.size()) + " bytes",
        "at most " + std::to_string(kMaxQueryBytes) + " bytes");
  }
  return Status::Ok();
}

}  // namespace

Result<Query> Parse(std::string_view text) {
  SHERLOCK_ASSIGN_OR_RETURN(internal::LexedQuery lexed, internal::Lexer::Lex(text));
  TokenCursor cursor(lexed.tokens);
  QueryParser parser(cursor);
  SHERLOCK_ASSIGN_OR_RETURN(Query query, parser.ParseQuery());
  if (NearLimits(text.size(), lexed.max_depth)) {
    SHERLOCK_RETURN_IF_ERROR(CheckCanonicalLimits(query));
  }
  return query;
}

}  // namespace sherlock::query
