#include "engine/query/keywords.h"

#include <array>
#include <utility>

namespace sherlock::query {
namespace {

template <typename E, std::size_t N>
std::optional<E> Lookup(const std::array<std::pair<std::string_view, E>, N>& table,
                        std::string_view name) {
  for (const auto& [word, value] : table) {
    if (word == name) return value;
  }
  return std::nullopt;
}

template <typename E, std::size_t N>
std::string_view NameOf(const std::array<std::pair<std::string_view, E>, N>& table, E value) {
  for (const auto& [word, v] : table) {
    if (v == value) return word;
  }
  return "?";
}

constexpr std::array<std::pair<std::string_view, Verb>, 5> kVerbs = {{
    {"detect", Verb::kDetect},
    {"inspect", Verb::kInspect},
    {"track", Verb::kTrack},
    {"scan", Verb::kScan},
    {"count", Verb::kCount},
}};

constexpr std::array<std::pair<std::string_view, Determiner>, 3> kDeterminers = {{
    {"a", Determiner::kIndefinite},
    {"an", Determiner::kIndefinite},
    {"the", Determiner::kDefinite},
}};

constexpr std::array<std::pair<std::string_view, RelationKind>, 8> kRelations = {{
    {"in", RelationKind::kIn},
    {"on", RelationKind::kOn},
    {"near", RelationKind::kNear},
    {"in-front-of", RelationKind::kInFrontOf},
    {"behind", RelationKind::kBehind},
    {"left-of", RelationKind::kLeftOf},
    {"right-of", RelationKind::kRightOf},
    {"under", RelationKind::kUnder},
}};

constexpr std::array<std::pair<std::string_view, ComparisonOp>, 4> kComparisons = {{
    {"<", ComparisonOp::kLess},
    {"<=", ComparisonOp::kLessEqual},
    {">", ComparisonOp::kGreater},
    {">=", ComparisonOp::kGreaterEqual},
}};

constexpr std::array<std::pair<std::string_view, TaskCommand>, 2> kCommands = {{
    {"start", TaskCommand::kStart},
    {"stop", TaskCommand::kStop},
}};

}  // namespace

std::string_view VerbName(Verb verb) { return NameOf(kVerbs, verb); }
std::optional<Verb> VerbFromName(std::string_view name) { return Lookup(kVerbs, name); }

std::string_view DeterminerName(Determiner determiner) { return NameOf(kDeterminers, determiner); }
std::optional<Determiner> DeterminerFromName(std::string_view name) {
  return Lookup(kDeterminers, name);
}

std::string_view RelationName(RelationKind kind) { return NameOf(kRelations, kind); }
std::optional<RelationKind> RelationFromName(std::string_view name) {
  return Lookup(kRelations, name);
}

std::string_view ComparisonOpName(ComparisonOp op) { return NameOf(kComparisons, op); }
std::optional<ComparisonOp> ComparisonOpFromName(std::string_view name) {
  return Lookup(kComparisons, name);
}

std::string_view TaskCommandName(TaskCommand command) {
  return command == TaskCommand::kNone ? std::string_view() : NameOf(kCommands, command);
}
std::optional<TaskCommand> TaskCommandFromName(std::string_view name) {
  return Lookup(kCommands, name);
}

bool IsGenericType(std::string_view type) {
  return type.empty() || type == "object" || type == "object-part" || type == "scene" ||
         type == "location";
}

std::string WordOf(const Value& value) {
  if (value.Is<Symbol>()) return value.As<Symbol>().name;
  if (value.Is<String>()) return value.As<String>().text;
  return {};
}

}  // namespace sherlock::query
