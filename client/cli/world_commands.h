#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sherlock/client.h"

namespace sherlock::cli {

struct WorldCommandOptions {
  bool json = false;
  std::chrono::milliseconds timeout{5000};  // discovery and, for objects, the world's arrival
  std::optional<uint32_t> domain;
  int count = 0;            // watch: stop after this many changes; 0: no limit
  double duration_s = 0.0;  // watch: stop after this long; 0: until Ctrl-C
};

/// `sherlock objects`: the believed objects as a table, or JSON {"objects": [...]}.
int RunObjectsCommand(const WorldCommandOptions& options, std::ostream& out, std::ostream& err);

/// `sherlock watch`: one line per change of the world (JSON lines with --json) until Ctrl-C,
/// --count changes or --duration seconds.
int RunWatchCommand(const WorldCommandOptions& options, std::ostream& out, std::ostream& err);

std::string FormatWorldTable(const std::vector<client::WorldObject>& objects);
std::string FormatWorldObjectJson(const client::WorldObject& object);

}  // namespace sherlock::cli
