// Fuzzes what sherlockd does with a received Query sample before any worker sees it
// (QueryFromWire, then the parse every handler starts with), without DDS: the sample is built
// from the input as Cyclone delivers one (strings within their bounds, NUL-terminated). No
// sample may crash it; a served one has an answerable client id and the current protocol, a
// refused one says why, a dropped one has a client id that cannot name a partition.
//
// Input: 2 bytes protocol version, 4 deadline_ms, 8 query_id, 1 client id length, the client id,
// then the query text.

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engine/query/parser.h"
#include "server/service/query_wire.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using sherlock::fuzz::Take;

void Fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "query_sample_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

// Copies at most N-1 bytes (the IDL bound) and terminates, as Cyclone's deserializer leaves it.
template <std::size_t N>
void TakeText(char (&dst)[N], const std::uint8_t*& data, std::size_t& size, std::size_t want) {
  const std::size_t n = std::min({want, size, N - 1});
  std::memcpy(dst, data, n);
  dst[n] = '\0';
  data += n;
  size -= n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static sherlock_wire_Query wire;  // 8 KiB of text: not on the stack
  std::memset(&wire, 0, sizeof(wire));
  wire.protocol_version = Take<std::uint16_t>(data, size);
  wire.deadline_ms = Take<std::uint32_t>(data, size);
  wire.query_id = Take<std::uint64_t>(data, size);
  const std::size_t id_length = Take<std::uint8_t>(data, size);
  TakeText(wire.client_id, data, size, id_length);
  TakeText(wire.text, data, size, size);

  const auto now = std::chrono::steady_clock::now();
  const sherlock::QuerySample s = sherlock::QueryFromWire(wire, 5000, now);
  if (s.query.client_id != wire.client_id || s.query.text != wire.text ||
      s.query.query_id != wire.query_id) {
    Fail("the query is not the sample's", s.query.client_id);
  }
  if (s.query.deadline < now) Fail("deadline in the past", std::to_string(wire.deadline_ms));
  switch (s.verdict) {
    case sherlock::QuerySampleVerdict::kServe:
      if (!sherlock::IsValidClientId(s.query.client_id)) Fail("served bad id", s.query.client_id);
      if (wire.protocol_version != sherlock_wire_kProtocolVersion) Fail("served version", "");
      break;
    case sherlock::QuerySampleVerdict::kRefuse:
      if (s.why.ok() || s.why.message().empty()) Fail("refused without a reason", "");
      if (!sherlock::IsValidClientId(s.query.client_id)) Fail("answers bad id", s.query.client_id);
      return 0;
    case sherlock::QuerySampleVerdict::kDrop:
      if (sherlock::IsValidClientId(s.query.client_id)) Fail("dropped good id", s.query.client_id);
      if (s.why.message().empty()) Fail("dropped without a reason", "");
      return 0;
  }
  // The work every handler starts with: a parse that errs with a message, never crashes.
  const auto parsed = sherlock::query::Parse(s.query.text);
  if (!parsed.ok() && parsed.status().message().empty()) Fail("parse error without text", "");
  return 0;
}
