// Fuzzes the query parser: no input may crash it, every error must be a SyntaxError with a
// position, and every query it accepts must survive the round trip parse(print(q)) == q, with a
// printer that is idempotent. Any violation aborts, which libFuzzer reports as a crash.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "engine/query/attribute_registry.h"
#include "engine/query/parser.h"
#include "engine/query/printer.h"
#include "engine/query/syntax_error.h"

namespace {

[[noreturn]] void Fail(const char* what, std::string_view input, std::string_view detail) {
  std::fprintf(stderr, "query_fuzz: %s\ninput: %.*s\ndetail: %.*s\n", what,
               static_cast<int>(input.size()), input.data(), static_cast<int>(detail.size()),
               detail.data());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace q = sherlock::query;
  static const q::AttributeRegistry* const kRegistry =
      new q::AttributeRegistry(q::AttributeRegistry::WithBuiltins());

  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const sherlock::Result<q::Query> query = q::Parse(text);
  if (!query.ok()) {
    if (query.status().code() != sherlock::StatusCode::kInvalidArgument ||
        !q::SyntaxErrorPosition(query.status())) {
      Fail("an error that is not a SyntaxError", text, query.status().message());
    }
    return 0;
  }
  const std::string printed = q::Print(*query);
  const sherlock::Result<q::Query> reparsed = q::Parse(printed);
  if (!reparsed.ok()) Fail("the canonical form does not parse", text, reparsed.status().message());
  if (!(*reparsed == *query)) Fail("parse(print(q)) != q", text, printed);
  if (q::Print(*reparsed) != printed) Fail("the printer is not idempotent", text, printed);
  const sherlock::Status checked = q::CheckAttributes(*query, *kRegistry);
  if (!checked.ok() && !q::SyntaxErrorPosition(checked)) {
    Fail("CheckAttributes made an error without a position", text, checked.message());
  }
  return 0;
}
