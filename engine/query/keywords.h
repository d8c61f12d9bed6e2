#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/query/ast.h"

// The reserved words of the query language and their spellings. All are lower case and
// case-sensitive.

namespace sherlock::query {

/// "detect", "inspect", "track", "scan" or "count".
std::string_view VerbName(Verb verb);
std::optional<Verb> VerbFromName(std::string_view name);

/// "a" for kIndefinite (the printer writes "an" before a vowel), "the" for kDefinite.
std::string_view DeterminerName(Determiner determiner);
/// Accepts "a", "an" and "the".
std::optional<Determiner> DeterminerFromName(std::string_view name);

/// "in", "on", "near", "in-front-of", "behind", "left-of", "right-of" or "under".
std::string_view RelationName(RelationKind kind);
std::optional<RelationKind> RelationFromName(std::string_view name);

/// "<", "<=", ">" or ">=".
std::string_view ComparisonOpName(ComparisonOp op);
std::optional<ComparisonOp> ComparisonOpFromName(std::string_view name);

/// "start" or "stop" ("" for kNone).
std::string_view TaskCommandName(TaskCommand command);
/// Accepts "start" and "stop".
std::optional<TaskCommand> TaskCommandFromName(std::string_view name);

/// Words with a fixed role in a description or a task.
inline constexpr std::string_view kNotWord = "not";
inline constexpr std::string_view kNothingWord = "nothing";
inline constexpr std::string_view kBetweenWord = "between";
inline constexpr std::string_view kCategoryWord = "category";
inline constexpr std::string_view kCommandWord = "command";
inline constexpr std::string_view kForWord = "for";
inline constexpr std::string_view kQueryIdWord = "query-id";
/// The attribute a relation written directly in a description constrains: (on X) is
/// (location on X).
inline constexpr std::string_view kLocationAttribute = "location";

/// True for the description types that name no class: object, object-part, scene, location (and
/// the empty type).
bool IsGenericType(std::string_view type);

/// The word a value stands for: a symbol's name or a string's text; empty for any other value.
/// (color red) and (color 'red') ask for the same word.
std::string WordOf(const Value& value);

}  // namespace sherlock::query
