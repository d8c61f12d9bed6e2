#pragma once

#include <string_view>

#include "engine/base/result.h"
#include "engine/query/ast.h"

namespace sherlock::query {

/// Parses one query of Sherlock's query language (docs/query-language.md), e.g.
/// `(detect (an object (shape round) (color black)))`.
///
/// Every failure is a SyntaxError (syntax_error.h): kInvalidArgument with the message
/// "line L, column C: found <what>, expected <what>". Input beyond the limits of limits.h (bytes,
/// nesting, atom length), and input whose canonical form would exceed them, is an error too; so
/// parse(print(q)) == q holds for every query this accepts. Never throws; memory and stack use are
/// bounded by the limits.
/// Thread-safety: safe to call concurrently.
Result<Query> Parse(std::string_view text);

}  // namespace sherlock::query
