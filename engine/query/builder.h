#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/query/ast.h"

// Short constructors for building queries in code:
//   using namespace sherlock::query::build;
//   Query q = Detect(An("object", {Attr("shape", Sym("round")), Attr("color", Sym("black"))}));
// What they build equals what Parse makes of the same query's text.

namespace sherlock::query::build {

inline Value Sym(std::string name) { return Symbol{std::move(name)}; }
inline Value Str(std::string text) { return String{std::move(text)}; }
inline Value Num(double value, std::string unit = "") { return Number{value, std::move(unit)}; }
inline Value Id(std::string id) { return ObjectId{std::move(id)}; }
inline Value None() { return Nothing{}; }
inline Value Cat(std::string name) { return Category{std::move(name)}; }
inline Value ListOf(std::vector<Value> items) { return List{std::move(items)}; }
inline Value Compare(ComparisonOp op, double value, std::string unit = "") {
  return Comparison{op, Number{value, std::move(unit)}};
}
inline Value Between(Number low, Number high) { return Range{std::move(low), std::move(high)}; }
inline Value Rel(RelationKind kind, Value target) { return Relation{kind, std::move(target)}; }

inline Attribute Attr(std::string name, Value value) {
  return Attribute{.name = std::move(name), .value = std::move(value)};
}
/// (not <attribute>).
inline Attribute Not(Attribute attribute) {
  attribute.negated = true;
  return attribute;
}
/// (location <relation> <target>), which (on <target>) also means.
inline Attribute Located(RelationKind kind, Value target) {
  return Attr("location", Rel(kind, std::move(target)));
}

/// (a|an <type> <attributes>...).
inline Description An(std::string type, std::vector<Attribute> attributes = {}) {
  return Description{.determiner = Determiner::kIndefinite,
                     .type = std::move(type),
                     .attributes = std::move(attributes)};
}
inline Description A(std::string type, std::vector<Attribute> attributes = {}) {
  return An(std::move(type), std::move(attributes));
}
/// (the <type> <attributes>...).
inline Description The(std::string type, std::vector<Attribute> attributes = {}) {
  return Description{.determiner = Determiner::kDefinite,
                     .type = std::move(type),
                     .attributes = std::move(attributes)};
}

inline Query Detect(Description description) { return Query{DetectQuery{std::move(description)}}; }

inline Query Inspect(std::string object_id, const std::vector<std::string>& keywords) {
  InspectQuery inspect{.object_id = std::move(object_id), .keywords = {}};
  for (const std::string& name : keywords) inspect.keywords.push_back(Keyword{.name = name});
  return Query{std::move(inspect)};
}

/// (track|scan|count (detect <target>) [(command start|stop)]).
inline Query Task(Verb verb, Description target, TaskCommand command = TaskCommand::kNone) {
  return Query{TaskQuery{
      .verb = verb, .target = std::move(target), .command = command, .query_id = std::nullopt}};
}
/// (track|scan|count (query-id <id>) (command stop)).
inline Query StopTask(Verb verb, std::uint64_t query_id) {
  return Query{TaskQuery{
      .verb = verb, .target = std::nullopt, .command = TaskCommand::kStop, .query_id = query_id}};
}

}  // namespace sherlock::query::build
