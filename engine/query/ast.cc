#include "engine/query/ast.h"

namespace sherlock::query {

bool operator==(const List& a, const List& b) { return a.items == b.items; }

bool operator==(const Relation& a, const Relation& b) {
  return a.kind == b.kind && a.target == b.target;
}

Value::Value(Description v) : node(Box<Description>(std::move(v))) {}

const Description* Value::description() const {
  const auto* boxed = std::get_if<Box<Description>>(&node);
  return boxed == nullptr ? nullptr : &**boxed;
}

bool operator==(const Value& a, const Value& b) { return a.node == b.node; }

bool operator==(const Attribute& a, const Attribute& b) {
  return a.name == b.name && a.negated == b.negated && a.value == b.value;
}

const Attribute* Description::Find(std::string_view name) const {
  for (const Attribute& attribute : attributes) {
    if (attribute.name == name && !attribute.negated) return &attribute;
  }
  return nullptr;
}

bool operator==(const Description& a, const Description& b) {
  return a.determiner == b.determiner && a.type == b.type && a.attributes == b.attributes;
}

bool operator==(const Keyword& a, const Keyword& b) { return a.name == b.name; }

Verb Query::verb() const {
  if (std::holds_alternative<DetectQuery>(body)) return Verb::kDetect;
  if (std::holds_alternative<InspectQuery>(body)) return Verb::kInspect;
  return std::get<TaskQuery>(body).verb;
}

}  // namespace sherlock::query
