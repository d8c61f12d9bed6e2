// sherlock: the command-line interface. Subcommands that need the engine are helper executables
// (sherlock-<name>), run git-style, so that this binary stays small and starts in milliseconds.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "client/cli/dispatch.h"
#include "client/cli/helper_progress.h"
#include "client/cli/info_commands.h"
#include "client/cli/progress.h"
#include "client/cli/query_command.h"
#include "client/cli/task_commands.h"
#include "client/cli/world_commands.h"
#include "sherlock/version.h"

#ifdef SHERLOCK_HAS_PARSE_COMMAND
#include "client/cli/parse_command.h"
#endif

namespace {

// Helpers that print their own progress (record, replay) take --progress themselves; the others
// run as a child with progress shown by RunHelperWithProgress when it is wanted, else in place of
// this process.
int RunHelper(const std::string& name, int argc, char** argv) {
  const auto path = sherlock::cli::FindHelper(name);
  if (!path) {
    std::fprintf(stderr, "sherlock: helper 'sherlock-%s' not found beside sherlock or on PATH\n",
                 name.c_str());
    return 127;
  }
  const bool own_progress = name == "record" || name == "replay";
  bool progress_flag = false;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--progress" && !own_progress) {
      progress_flag = true;
      continue;
    }
    args.push_back(a);
  }
  if (!own_progress && sherlock::cli::ProgressWanted(progress_flag)) {
    return sherlock::cli::RunHelperWithProgress(*path, args);
  }
  return sherlock::cli::ExecHelper(*path, args);
}

// `sherlock annotators --offline`: the built-in registry without a daemon, from the helper
// sherlock-annotators (it links the engine).
bool WantsOfflineAnnotators(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) != "annotators") return false;
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--offline") return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  // Helper subcommands are dispatched before parsing: their own parser handles their flags.
  if (argc >= 2) {
    for (const auto& helper : sherlock::cli::HelperCommands()) {
      if (helper.name == argv[1]) return RunHelper(helper.name, argc, argv);
    }
  }
  if (WantsOfflineAnnotators(argc, argv)) {
    std::vector<char*> rest;
    for (int i = 0; i < argc; ++i) {
      if (std::string(argv[i]) != "--offline") rest.push_back(argv[i]);
    }
    rest.push_back(nullptr);
    return RunHelper("annotators", static_cast<int>(rest.size()) - 1, rest.data());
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

  sherlock::cli::InfoCommandOptions info;
  int info_timeout_ms = 5000;
  CLI::App* annotators_cmd = app.add_subcommand(
      "annotators",
      "list the running sherlockd's annotators and their descriptors: inputs, outputs with "
      "their value domains, continuous or on demand (--offline: the built-in registry, no daemon)");
  annotators_cmd->add_option("name", info.name, "show only this annotator, with its parameters");
  annotators_cmd->add_flag("--json", info.json, "print JSON instead of a table");
  bool offline = false;  // handled before parsing (WantsOfflineAnnotators); listed for --help
  annotators_cmd->add_flag("--offline", offline,
                           "read the built-in registry in-process (sherlock-annotators)");
  annotators_cmd->add_option("--timeout-ms", info_timeout_ms, "how long to wait for the registry")
      ->capture_default_str();
  annotators_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");
  CLI::App* snapshot_cmd = app.add_subcommand(
      "snapshot",
      "write the latest analysed frame with its hypotheses and their labels drawn as PNG "
      "(exit 1: no frame analysed yet)");
  snapshot_cmd->add_option("-o,--output", info.output, "the PNG file to write")->required();
  snapshot_cmd->add_option("--timeout-ms", info_timeout_ms, "how long to wait for the snapshot")
      ->capture_default_str();
  snapshot_cmd->add_option("--domain", domain, "DDS domain (default: $SHERLOCK_DDS_DOMAIN or 0)");

  // Every command that talks to a daemon shows what it waits for once it takes over a second.
  bool progress_flag = false;
  for (CLI::App* sub : {query_cmd, status_cmd, objects_cmd, watch_cmd, count_cmd, track_cmd,
                        scan_cmd, annotators_cmd, snapshot_cmd}) {
    sub->add_flag("--progress", progress_flag,
                  "show progress on stderr after a second even when it is not a terminal");
  }

  CLI11_PARSE(app, argc, argv);

  // What each command waits for, as its progress line says it.
  const std::pair<CLI::App*, const char*> phases[] = {
      {query_cmd, "waiting for the answer"},
      {count_cmd, "waiting for the answer"},
      {status_cmd, "waiting for the health report"},
      {objects_cmd, "waiting for the world state"},
      {watch_cmd, "waiting for the world state"},
      {track_cmd, "waiting for the first update"},
      {scan_cmd, "waiting for the first object"},
      {annotators_cmd, "waiting for the annotator registry"},
      {snapshot_cmd, "waiting for the snapshot"}};
  const char* phase = "";
  std::string command = "sherlock";
  for (const auto& [sub, text] : phases) {
    if (sub->parsed()) phase = text, command += " " + sub->get_name();
  }
  sherlock::cli::Progress progress(command,
                                   *phase != '\0' && sherlock::cli::ProgressWanted(progress_flag));
  progress.Set(phase);
  sherlock::cli::OutputAfterProgress out(std::cout, progress);
  sherlock::cli::OutputAfterProgress err(std::cerr, progress);

  std::optional<uint32_t> domain_id;
  if (domain >= 0) domain_id = static_cast<uint32_t>(domain);
  if (query_cmd->parsed()) {
    query.timeout = std::chrono::milliseconds(timeout_ms);
    query.domain = domain_id;
    return sherlock::cli::RunQueryCommand(query, out, err);
  }
  world.timeout = std::chrono::milliseconds(world_timeout_ms);
  world.domain = domain_id;
  if (count_cmd->parsed()) {
    query.text = "(count (detect " + count_text + "))";
    query.timeout = std::chrono::milliseconds(timeout_ms);
    query.domain = domain_id;
    return sherlock::cli::RunQueryCommand(query, out, err);
  }
  if (track_cmd->parsed()) {
    track.timeout = std::chrono::milliseconds(timeout_ms);
    track.domain = domain_id;
    return sherlock::cli::RunTrackCommand(track, out, err);
  }
  if (scan_cmd->parsed()) {
    scan.timeout = std::chrono::milliseconds(timeout_ms);
    scan.domain = domain_id;
    return sherlock::cli::RunTrackCommand(scan, out, err);
  }
  if (objects_cmd->parsed()) return sherlock::cli::RunObjectsCommand(world, out, err);
  if (watch_cmd->parsed()) return sherlock::cli::RunWatchCommand(world, out, err);
  if (annotators_cmd->parsed() || snapshot_cmd->parsed()) {
    info.timeout = std::chrono::milliseconds(info_timeout_ms);
    info.domain = domain_id;
    return annotators_cmd->parsed() ? sherlock::cli::RunAnnotatorsCommand(info, out, err)
                                    : sherlock::cli::RunSnapshotCommand(info, out, err);
  }
  if (status_cmd->parsed()) {
    return sherlock::cli::RunStatusCommand(domain_id, status_json, out, err);
  }

#ifdef SHERLOCK_HAS_PARSE_COMMAND
  if (parse->parsed()) return sherlock::cli::RunParseCommand(parse_text, parse_json, out, err);
#endif
  return 0;
}
