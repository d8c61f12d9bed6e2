#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "sherlock/client.h"

namespace sherlock::cli {

/// Exit codes of `sherlock query` (and `status`).
inline constexpr int kExitAnswered = 0;     // at least one object, or the command succeeded
inline constexpr int kExitNoMatch = 1;      // served, but nothing matched (the reason is printed)
inline constexpr int kExitQueryError = 2;   // the daemon refused the query (bad text, busy, ...)
inline constexpr int kExitUnreachable = 3;  // no daemon, or no answer before the timeout

struct QueryCommandOptions {
  std::string text;
  bool json = false;
  std::chrono::milliseconds timeout{5000};
  std::optional<uint32_t> domain;
};

/// Prints a query's answers as a table (or JSON) to `out`, errors to `err`; returns the exit code.
int RunQueryCommand(const QueryCommandOptions& options, std::ostream& out, std::ostream& err);

/// Formats a result as the table `sherlock query` prints.
std::string FormatTable(const client::QueryResult& result);
/// Formats a result as JSON: {"status": {...}, "objects": [...]}.
std::string FormatJson(const client::QueryResult& result);

/// Prints the daemon's health; returns the exit code.
int RunStatusCommand(std::optional<uint32_t> domain, bool json, std::ostream& out,
                     std::ostream& err);

}  // namespace sherlock::cli
