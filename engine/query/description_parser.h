#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "engine/base/result.h"
#include "engine/base/status.h"
#include "engine/query/ast.h"
#include "engine/query/token_cursor.h"

namespace sherlock::query::internal {

/// The task command met while parsing a task: at task level or in its target's description.
struct CommandSlot {
  TaskCommand command = TaskCommand::kNone;
  const Token* first = nullptr;  // the 'command' word of the first one
};

/// Where a description may hold the task's (command ...): only the top-level description of a
/// track, scan or count target has a slot; elsewhere `not_allowed` is the error's "expected".
struct CommandRule {
  CommandSlot* slot = nullptr;
  std::string_view not_allowed;
};

/// Parses descriptions, attributes and values (the grammar's `description` and `value`; see
/// docs/query-language.md). Recursion happens only after consuming a '(', so the lexer's nesting
/// limit bounds it. Not thread-safe; use one per parse.
class DescriptionParser {
 public:
  explicit DescriptionParser(TokenCursor& cursor) : cursor_(cursor) {}

  /// Parses "(det type item...)" with the cursor at its '('.
  Result<Description> ParseDescription(const CommandRule& rule);
  /// Parses the rest of a description whose '(' was `open`, already consumed.
  Result<Description> ParseDescriptionAfterOpen(const Token& open, const CommandRule& rule);
  /// Parses "command start|stop" with the cursor at the word `command`.
  Status ParseCommand(CommandSlot& slot);
  /// True if the token `ahead` of the cursor is a determiner.
  bool AtDeterminer(std::size_t ahead) const;

 private:
  struct ValueContext {
    const Token* attribute = nullptr;  // the value of this attribute, or
    const Token* list_open = nullptr;  // an element of the list opened here
  };

  Status ParseItems(Description& description, const Token& open, const CommandRule& rule);
  Status ParseItem(Description& description, const CommandRule& rule);
  Status ParseAttribute(Description& description, const Token& name, bool bracketed, bool negated,
                        const CommandRule& rule);
  Status ParseCommandValue(CommandSlot& slot, const Token& word);
  Result<Value> ParseAttributeValue(const Token& name);
  Result<Value> ParseValue(const ValueContext& context);
  Result<Value> ParseParenthesized();
  Result<Value> ParseList(const Token& open);
  Result<Value> ParseRelationTarget(const Token& relation);
  Result<Value> ParseCategory(const Token& open);
  Result<Value> ParseComparison(const Token& open);
  Result<Value> ParseRange(const Token& open);
  Result<Number> ParseBound(std::string_view expected);

  bool AtUnit(std::size_t ahead) const;
  bool AtRelationTarget(std::size_t ahead) const;
  static std::string ExpectedValue(const ValueContext& context);

  TokenCursor& cursor_;
};

}  // namespace sherlock::query::internal
