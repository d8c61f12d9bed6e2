#include "server/service/query_wire.h"

#include <algorithm>
#include <string>

namespace sherlock {

bool IsValidClientId(std::string_view id) {
  return !id.empty() && id.size() < 64 && std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
           c == '_' || c == '-';
  });
}

QuerySample QueryFromWire(const sherlock_wire_Query& wire, uint32_t default_deadline_ms,
                          std::chrono::steady_clock::time_point now) {
  QuerySample s;
  s.query.client_id = wire.client_id;
  s.query.query_id = wire.query_id;
  s.query.text = wire.text;
  const uint32_t ms = wire.deadline_ms ? wire.deadline_ms : default_deadline_ms;
  s.query.deadline = now + std::chrono::milliseconds(ms);
  if (!IsValidClientId(s.query.client_id)) {
    s.why = InvalidArgument("query " + std::to_string(wire.query_id) +
                            ": client id is empty or not of [A-Za-z0-9._-]");
    return s;
  }
  if (wire.protocol_version != sherlock_wire_kProtocolVersion) {
    s.verdict = QuerySampleVerdict::kRefuse;
    s.why = FailedPrecondition("protocol version " + std::to_string(wire.protocol_version) +
                               " is not supported; this sherlockd speaks " +
                               std::to_string(sherlock_wire_kProtocolVersion));
    return s;
  }
  s.verdict = QuerySampleVerdict::kServe;
  return s;
}

}  // namespace sherlock
