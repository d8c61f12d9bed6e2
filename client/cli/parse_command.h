#pragma once

#include <ostream>
#include <string>

namespace sherlock::cli {

/// The body of `sherlock parse '<query>' [--json]`.
///
/// On success writes the query's canonical form to `out` (or, with `json`, its parsed structure
/// as JSON; see docs/query-language.md, "JSON form") followed by a newline, and returns 0. On a
/// syntax error writes "sherlock parse: line L, column C: found ..., expected ..." to `err`,
/// followed by the offending line and a caret under the column, and returns 1.
int RunParseCommand(const std::string& text, bool json, std::ostream& out, std::ostream& err);

}  // namespace sherlock::cli
