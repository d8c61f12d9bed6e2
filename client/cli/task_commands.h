#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace sherlock::cli {

struct TrackCommandOptions {
  std::string verb = "track";  // or "scan"
  std::string target;          // track: "obj-3", "#obj-3" or a description; scan: a description
  bool json = false;
  int count = 0;                            // stop after this many pose updates; 0: no limit
  double duration_s = 0.0;                  // stop after this long; 0: until Ctrl-C
  std::chrono::milliseconds timeout{5000};  // to find a daemon, and for the stop to finish
  std::optional<uint32_t> domain;
};

/// `sherlock track` / `sherlock scan`: one line per pose update (per object found) (JSON lines with
/// --json) until Ctrl-C, --count or
/// --duration, then (command stop) and the task's final status. Exit codes as `sherlock query`.
int RunTrackCommand(const TrackCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace sherlock::cli
