#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "engine/query/ast.h"

// Every query the tests use, in one place: the tests iterate these tables, and the fuzzer's seed
// corpus (tests/fuzz/corpus/query/, one file per example, named after it) is made from them.

namespace sherlock::query::testing {

/// A query that parses: its text, the tree it must parse to, and its canonical form.
struct ValidExample {
  std::string name;
  std::string text;
  Query expected;
  std::string canonical;
};

/// A text that must not parse, and the exact error message.
struct ErrorExample {
  std::string name;
  std::string text;
  std::string message;
};

/// Every query of the paper's sections 3 and 5, as typeset (balanced where the paper drops a
/// closing parenthesis; the typeset forms are in ErrorExamples()).
const std::vector<ValidExample>& PaperExamples();

/// The rest of the grammar: quotes, numbers and units, lists, comparisons, negation, relations,
/// inspect and task forms.
const std::vector<ValidExample>& GrammarExamples();

/// Texts that are errors, with their messages.
const std::vector<ErrorExample>& ErrorExamples();

/// Where the seed corpus lives in the source tree.
std::string CorpusDirectory();

/// gtest prints a parameter by its name.
inline void PrintTo(const ValidExample& example, std::ostream* os) { *os << example.name; }
inline void PrintTo(const ErrorExample& example, std::ostream* os) { *os << example.name; }

}  // namespace sherlock::query::testing
