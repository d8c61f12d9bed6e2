#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/base/status.h"
#include "engine/query/ast.h"

namespace sherlock::query {

/// The attribute names a deployment knows: the paper's, plus those that loaded annotators and the
/// knowledge base declare. The parser accepts any attribute; CheckAttributes() holds a parsed
/// query against a registry once the planner knows what the system can perceive.
/// Thread-safety: a value type; const methods may run concurrently.
class AttributeRegistry {
 public:
  /// An empty registry.
  AttributeRegistry() = default;

  /// The attributes of the paper and of docs/query-language.md: shape, color, size, type, class,
  /// location, pose, cad-model, obj-part, part-of, category, width, volume, capacity, contains,
  /// and grasp-points (inspected in the paper); each declared by "query-language".
  static AttributeRegistry WithBuiltins();

  /// Declares `name` (an attribute, or a :keyword inspect may ask for), as declared by
  /// `declared_by` (an annotator's or the knowledge base's name). Declaring again keeps the first.
  void Declare(std::string_view name, std::string_view declared_by);

  bool Knows(std::string_view name) const;
  /// Who declared `name` first; empty if nobody did.
  std::string_view DeclaredBy(std::string_view name) const;
  /// All names, sorted.
  std::vector<std::string> Names() const;

 private:
  std::map<std::string, std::string, std::less<>> declared_by_;
};

/// Ok if every attribute of `query`, at any depth, and every :keyword of an inspect is known to
/// `registry`; else a SyntaxError at the first unknown one, e.g.
/// "line 1, column 20: found the attribute 'colour', expected an attribute that an annotator or
/// the knowledge base declares".
Status CheckAttributes(const Query& query, const AttributeRegistry& registry);

}  // namespace sherlock::query
