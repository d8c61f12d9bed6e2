#include "engine/query/attribute_registry.h"

#include <array>
#include <variant>

#include "engine/query/syntax_error.h"

namespace sherlock::query {
namespace {

constexpr std::array<std::string_view, 16> kBuiltins = {
    "shape",    "color",   "size",     "type",  "class",  "location", "pose",     "cad-model",
    "obj-part", "part-of", "category", "width", "volume", "capacity", "contains", "grasp-points",
};

constexpr std::string_view kExpected =
    "an attribute that an annotator or the knowledge base declares";

Status CheckValue(const Value& value, const AttributeRegistry& registry);

Status CheckDescription(const Description& description, const AttributeRegistry& registry) {
  for (const Attribute& attribute : description.attributes) {
    if (!registry.Knows(attribute.name)) {
      return SyntaxError(attribute.position, "the attribute '" + attribute.name + "'", kExpected);
    }
    SHERLOCK_RETURN_IF_ERROR(CheckValue(attribute.value, registry));
  }
  return Status::Ok();
}

Status CheckValue(const Value& value, const AttributeRegistry& registry) {
  if (const Description* description = value.description()) {
    return CheckDescription(*description, registry);
  }
  if (const auto* relation = std::get_if<Relation>(&value.node)) {
    return CheckValue(*relation->target, registry);
  }
  if (const auto* list = std::get_if<List>(&value.node)) {
    for (const Value& item : list->items) SHERLOCK_RETURN_IF_ERROR(CheckValue(item, registry));
  }
  return Status::Ok();
}

}  // namespace

AttributeRegistry AttributeRegistry::WithBuiltins() {
  AttributeRegistry registry;
  for (std::string_view name : kBuiltins) registry.Declare(name, "query-language");
  return registry;
}

void AttributeRegistry::Declare(std::string_view name, std::string_view declared_by) {
  declared_by_.try_emplace(std::string(name), declared_by);
}

bool AttributeRegistry::Knows(std::string_view name) const {
  return declared_by_.find(name) != declared_by_.end();
}

std::string_view AttributeRegistry::DeclaredBy(std::string_view name) const {
  const auto it = declared_by_.find(name);
  return it == declared_by_.end() ? std::string_view() : std::string_view(it->second);
}

std::vector<std::string> AttributeRegistry::Names() const {
  std::vector<std::string> names;
  names.reserve(declared_by_.size());
  for (const auto& [name, unused] : declared_by_) names.push_back(name);
  return names;
}

Status CheckAttributes(const Query& query, const AttributeRegistry& registry) {
  if (const auto* detect = std::get_if<DetectQuery>(&query.body)) {
    return CheckDescription(detect->description, registry);
  }
  if (const auto* inspect = std::get_if<InspectQuery>(&query.body)) {
    for (const Keyword& keyword : inspect->keywords) {
      if (!registry.Knows(keyword.name)) {
        return SyntaxError(keyword.position, "the keyword ':" + keyword.name + "'", kExpected);
      }
    }
    return Status::Ok();
  }
  const auto& task = std::get<TaskQuery>(query.body);
  return task.target ? CheckDescription(*task.target, registry) : Status::Ok();
}

}  // namespace sherlock::query
