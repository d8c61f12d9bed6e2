#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "engine/query/ast.h"

namespace sherlock::query {

/// The canonical text of a query: one line, one space between elements; `a` or `an` by the
/// type's first letter; strings in double quotes; numbers in their shortest exact form with the
/// unit attached (2l); relations written in place, (location on (a table)); a track, scan or
/// count as (verb (detect ...) (command start)). For every parsed query q, Parse(Print(q)) == q.
/// REQUIRES: the tree is well formed, as Parse makes it (non-empty names, valid symbols).
std::string Print(const Query& query);
std::string Print(const Description& description);
std::string Print(const Attribute& attribute);
std::string Print(const Value& value);

/// The canonical text, for logs and test failure messages.
std::ostream& operator<<(std::ostream& os, const Query& query);
std::ostream& operator<<(std::ostream& os, const Description& description);
std::ostream& operator<<(std::ostream& os, const Attribute& attribute);
std::ostream& operator<<(std::ostream& os, const Value& value);

namespace internal {

/// The canonical text with what the parser's limits check needs.
struct CanonicalForm {
  std::string text;
  int max_depth = 0;
  /// The node being printed when the nesting first went beyond kMaxNestingDepth.
  std::optional<SourcePosition> over_depth_at;
};
CanonicalForm PrintCanonical(const Query& query);

}  // namespace internal
}  // namespace sherlock::query
