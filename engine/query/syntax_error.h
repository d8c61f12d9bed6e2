#pragma once

#include <optional>
#include <string_view>

#include "engine/base/status.h"
#include "engine/query/ast.h"

namespace sherlock::query {

/// The Status of every error in a query's text: kInvalidArgument with the message
/// "line <L>, column <C>: found <found>, expected <expected>".
Status SyntaxError(SourcePosition at, std::string_view found, std::string_view expected);

/// The line and column of an error made by SyntaxError, read back from its message (so it also
/// works on a Status that crossed a process boundary); nullopt for any other Status.
std::optional<SourcePosition> SyntaxErrorPosition(const Status& status);

}  // namespace sherlock::query
