#pragma once

#include <cstddef>

namespace sherlock::query {

/// Longest query text, in bytes: the `text` field of the wire type `sherlock::wire::Query`
/// (idl/sherlock.idl, `string<8192>`). Longer input is a syntax error, and so is a query whose
/// canonical form (see printer.h) would be longer.
inline constexpr std::size_t kMaxQueryBytes = 8192;

/// Deepest nesting of parentheses, in the text as written and in its canonical form. The paper's
/// deepest query nests 7 levels; the limit bounds the parser's recursion.
inline constexpr int kMaxNestingDepth = 32;

/// Longest atom, in bytes: a symbol, number or :keyword as written, or the decoded text of a
/// quoted string.
inline constexpr std::size_t kMaxAtomBytes = 256;

/// Longest object id after `#`, in bytes: the `id` field of `sherlock::wire::AnswerObject`
/// (`string<64>`), which is where ids come from.
inline constexpr std::size_t kMaxObjectIdBytes = 64;

}  // namespace sherlock::query
