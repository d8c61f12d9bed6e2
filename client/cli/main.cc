// sherlock: the command-line interface. Subcommands that need the engine are helper executables
// (sherlock-<name>), run git-style, so that this binary stays small and starts in milliseconds.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "client/cli/dispatch.h"
#include "client/cli/query_command.h"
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

  CLI11_PARSE(app, argc, argv);

  std::optional<uint32_t> domain_id;
  if (domain >= 0) domain_id = static_cast<uint32_t>(domain);
  if (query_cmd->parsed()) {
    query.timeout = std::chrono::milliseconds(timeout_ms);
    query.domain = domain_id;
    return sherlock::cli::RunQueryCommand(query, std::cout, std::cerr);
  }
  if (status_cmd->parsed()) {
    return sherlock::cli::RunStatusCommand(domain_id, status_json, std::cout, std::cerr);
  }

#ifdef SHERLOCK_HAS_PARSE_COMMAND
  if (parse->parsed())
    return sherlock::cli::RunParseCommand(parse_text, parse_json, std::cout, std::cerr);
#endif
  return 0;
}
