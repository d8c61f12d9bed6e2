#pragma once

#include <chrono>
#include <string_view>

#include "engine/base/status.h"
#include "server/service/query_handler.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {

/// What the service does with a received Query sample.
enum class QuerySampleVerdict {
  kServe,   // queue it for the handler
  kRefuse,  // answer `why` at once, without the handler
  kDrop,    // nobody can be answered safely: count it and go on
};

struct QuerySample {
  QuerySampleVerdict verdict = QuerySampleVerdict::kDrop;
  IncomingQuery query;
  Status why;  // for kRefuse and kDrop
};

/// Whether a client id may name an answer partition: 1-63 characters of [A-Za-z0-9._-]. DDS
/// partition names are patterns ('*', '?', '[...]'), so a client id "*" would have its answers
/// written into every client's partition; anything else is refused before a writer is made.
bool IsValidClientId(std::string_view id);

/// Turns a Query sample DDS delivered (bounded, NUL-terminated strings: Cyclone checks them)
/// into work: the query with its deadline (`default_deadline_ms` when it gives none), refused
/// for an unknown protocol version, dropped when its client id cannot be answered.
QuerySample QueryFromWire(const sherlock_wire_Query& wire, uint32_t default_deadline_ms,
                          std::chrono::steady_clock::time_point now);

}  // namespace sherlock
