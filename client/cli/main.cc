// sherlock: the command-line interface. Subcommands that need the engine are helper executables
// (sherlock-<name>), run git-style, so that this binary stays small and starts in milliseconds.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "client/cli/dispatch.h"
#include "client/cli/query_command.h"
#include "client/cli/task_commands.h"
#include "client/cli/world_commands.h"
#include "sherlock/version.h"

#ifdef SHERLOCK_HAS_PARSE_COMMAND
#include "client/cli/parse_command.h"
#endif

namespace {

int RunHelper(const std::string& name, int argc, char** argv) {
  const auto path = sherlock::cli::FindHelper(name);
  if (!path) {
    std::fprintf(stderr, "sherlock: helper 'sherlock-%s' not found beside sherlock or on PATH\n",
                 name.c_str());
    return 127;
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  return sherlock::cli::ExecHelper(*path, args);
}

}  // namespace

int main(int argc, char** argv) {
  // Helper subcommands are dispatched before parsing: their own parser handles their flags.
  if (argc >= 2) {
    for (const auto& helper : sherlock::cli::HelperCommands()) {
      if (helper.name == argv[1]) return RunHelper(helper.name, argc, argv);
    }
  }

  CLI::App app{"sherlock: ask Sherlock, the robot perception service, and inspect its parts"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(sherlock::client::Version()) + " (protocol " +
                                        std::to_string(sherlock::client::ProtocolVersion()) + ")");
  for (const auto& helper : sherlock::cli::HelperCommands()) {
    app.add_subcommand(helper.name, helper.summary + " [sherlock-" + helper.name + "]")
        ->allow_extras();
  }

#ifdef SHERLOCK_HAS_PARSE_COMMAND
  std::string parse_text;
  bool parse_json = false;
  CLI::App* parse = app.add_subcommand("parse", "parse a query and print its canonical form");
  parse->add_option("query", parse_text, "the query, e.g. \"(detect (an object (color red)))\"")
      ->required();
  parse->add_flag("--json", parse_json, "print the parsed structure as JSON");
#endif

  sherlock::cli::QueryCommandOptions query;
  int timeout_ms = 5000;
  int domain = -1;
  CLI::App* query_cmd = app.add_subcommand(
      "query",
      "ask sherlockd a query and print the answers (exit 0: answered, 1: nothing "
      "matched, 2: query refused, 3: no daemon or no answer in time)");
  query_cmd->add_option("query", query.text, "e.g. \"(detect (an object (color green)))\"")
      ->required();
  query_cmd->add_flag("--json", query.json, "print JSON instead of a table");
  query_cmd->add_option("--timeout-ms", timeout_ms, "how long to wait for the final answer")
      ->capture_default_str();
  query_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");
  bool status_json = false;
  CLI::App* status_cmd = app.add_subcommand("status", "print sherlockd's health");
  status_cmd->add_flag("--json", status_json, "print JSON");
  status_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");

  sherlock::cli::WorldCommandOptions world;
  int world_timeout_ms = 5000;
  CLI::App* objects_cmd = app.add_subcommand(
      "objects", "print the objects sherlockd believes in now (exit 0: printed, 3: no daemon)");
  objects_cmd->add_flag("--json", world.json, "print JSON instead of a table");
  objects_cmd->add_option("--timeout-ms", world_timeout_ms, "how long to wait for the world state")
      ->capture_default_str();
  objects_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");
  CLI::App* watch_cmd = app.add_subcommand(
      "watch", "print every change of the world state as it happens, until Ctrl-C");
  watch_cmd->add_flag("--json", world.json, "print one JSON object per line");
  watch_cmd->add_option("--count", world.count, "stop after this many changes (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  watch_cmd->add_option("--duration", world.duration_s, "stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  watch_cmd->add_option("--timeout-ms", world_timeout_ms, "how long to wait for a daemon")
      ->capture_default_str();
  watch_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");

  std::string count_text;
  CLI::App* count_cmd = app.add_subcommand(
      "count", "count the objects that match a description now (exit codes as query)");
  count_cmd->add_option("description", count_text, "e.g. \"(an object (type 'Cup'))\"")->required();
  count_cmd->add_flag("--json", query.json, "print JSON instead of a table");
  count_cmd->add_option("--timeout-ms", timeout_ms, "how long to wait for the final answer")
      ->capture_default_str();
  count_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");
  sherlock::cli::TrackCommandOptions track;
  CLI::App* track_cmd = app.add_subcommand(
      "track", "print the pose of one object after every frame until Ctrl-C (exit codes as query)");
  track_cmd->add_option("target", track.target, "an object id (obj-3) or a description")
      ->required();
  track_cmd->add_flag("--json", track.json, "print one JSON object per line");
  track_cmd->add_option("--count", track.count, "stop after this many updates (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  track_cmd->add_option("--duration", track.duration_s, "stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  track_cmd->add_option("--timeout-ms", timeout_ms, "how long to wait for a daemon and the stop")
      ->capture_default_str();
  track_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");

  sherlock::cli::TrackCommandOptions scan;
  scan.verb = "scan";
  CLI::App* scan_cmd = app.add_subcommand(
      "scan",
      "run the pipeline a description needs as the continuous loop and print each object found, "
      "until Ctrl-C (one scan at a time)");
  scan_cmd->add_option("description", scan.target, "e.g. \"(an object (shape flat))\"")->required();
  scan_cmd->add_flag("--json", scan.json, "print one JSON object per line");
  scan_cmd->add_option("--count", scan.count, "stop after this many objects (0: no limit)")
      ->check(CLI::NonNegativeNumber);
  scan_cmd->add_option("--duration", scan.duration_s, "stop after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  scan_cmd->add_option("--timeout-ms", timeout_ms, "how long to wait for a daemon and the stop")
      ->capture_default_str();
  scan_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");

  CLI11_PARSE(app, argc, argv);

  std::optional<uint32_t> domain_id;
  if (domain >= 0) domain_id = static_cast<uint32_t>(domain);
  if (query_cmd->parsed()) {
    query.timeout = std::chrono::milliseconds(timeout_ms);
    query.domain = domain_id;
    return sherlock::cli::RunQueryCommand(query, std::cout, std::cerr);
  }
  world.timeout = std::chrono::milliseconds(world_timeout_ms);
  world.domain = domain_id;
  if (count_cmd->parsed()) {
    query.text = "(count (detect " + count_text + "))";
    query.timeout = std::chrono::milliseconds(timeout_ms);
    query.domain = domain_id;
    return sherlock::cli::RunQueryCommand(query, std::cout, std::cerr);
  }
  if (track_cmd->parsed()) {
    track.timeout = std::chrono::milliseconds(timeout_ms);
    track.domain = domain_id;
    return sherlock::cli::RunTrackCommand(track, std::cout, std::cerr);
  }
  if (scan_cmd->parsed()) {
    scan.timeout = std::chrono::milliseconds(timeout_ms);
    scan.domain = domain_id;
    return sherlock::cli::RunTrackCommand(scan, std::cout, std::cerr);
  }
  if (objects_cmd->parsed()) return sherlock::cli::RunObjectsCommand(world, std::cout, std::cerr);
  if (watch_cmd->parsed()) return sherlock::cli::RunWatchCommand(world, std::cout, std::cerr);
  if (status_cmd->parsed()) {
    return sherlock::cli::RunStatusCommand(domain_id, status_json, std::cout, std::cerr);
  }

#ifdef SHERLOCK_HAS_PARSE_COMMAND
  if (parse->parsed())
    return sherlock::cli::RunParseCommand(parse_text, parse_json, std::cout, std::cerr);
#endif
  return 0;
}
